<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TrapezoidalTrajectory" instantiationToken="{141f2668-4b4f-5b30-8d7c-864dd9049721}" description="Task planner: desired object motion with a trapezoidal velocity profile" version="0.1.0" generationTool="softfinger-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TrapezoidalTrajectory" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="1" unit="1"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Problems that do not stop the unit, e.g. an unusable resource location (always logged)"/>
    <Category name="logStatusError" description="Calls that return fmi3Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal, with the panic text (always logged)"/>
    <Category name="logCalls" description="Every FMI call and its arguments (with debug logging on)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1.6" stepSize="0.002"/>
  <ModelVariables>
    <Float64 name="time" valueReference="8" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="x_travel" valueReference="0" description="Distance of the desired object move (negative towards -x)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.032"/>
    <Float64 name="t_move" valueReference="1" description="Duration of the desired object move" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="1.6"/>
    <Float64 name="accel_fraction" valueReference="2" description="Share of t_move spent accelerating (and the same share braking), in (0, 0.5]" causality="parameter" variability="fixed" initial="exact" declaredType="1" start="0.25"/>
    <Float64 name="t_start" valueReference="3" description="Time at which the desired move starts, from the experiment&apos;s start time" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="0"/>
    <Float64 name="x_start" valueReference="4" description="Desired object position before the move" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0"/>
    <Float64 name="x_d" valueReference="5" description="Desired object position" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="v_d" valueReference="6" description="Desired object velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="a_d" valueReference="7" description="Desired object acceleration (right-continuous at the profile&apos;s corners)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <InitialUnknown valueReference="5" dependencies="0 1 2 3 4"/>
    <InitialUnknown valueReference="6" dependencies="0 1 2 3 4"/>
    <InitialUnknown valueReference="7" dependencies="0 1 2 3 4"/>
  </ModelStructure>
</fmiModelDescription>
