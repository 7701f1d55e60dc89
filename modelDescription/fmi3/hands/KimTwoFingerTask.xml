<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="KimTwoFingerTask" instantiationToken="{ea4e2a33-cac2-5b40-b5cb-e2593bc4480f}" description="Task planner of hand kim_two_finger: the desired motion of the object coordinates x" version="0.1.0" generationTool="softfinger-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="KimTwoFingerTask" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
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
    <Float64 name="time" valueReference="3" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="desired.x" valueReference="0" description="Desired value u_o^d of object coordinate x" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="desired_velocity.x" valueReference="1" description="Desired rate of object coordinate x" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="desired_acceleration.x" valueReference="2" description="Desired acceleration of object coordinate x" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <InitialUnknown valueReference="0" dependencies=""/>
    <InitialUnknown valueReference="1" dependencies=""/>
    <InitialUnknown valueReference="2" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
