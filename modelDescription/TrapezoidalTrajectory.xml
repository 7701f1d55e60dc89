<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TrapezoidalTrajectory" guid="{141f2668-4b4f-5b30-8d7c-864dd9049721}" description="Task planner: desired object motion with a trapezoidal velocity profile" version="0.1.0" generationTool="softfinger-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TrapezoidalTrajectory" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <LogCategories>
    <Category name="logStatusWarning" description="Problems that do not stop the unit, e.g. an unusable resource location (always logged)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal, with the panic text (always logged)"/>
    <Category name="logCalls" description="Every FMI call and its arguments (with debug logging on)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1.6" stepSize="0.002"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="x_travel" valueReference="0" description="Distance of the desired object move (negative towards -x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.032"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="t_move" valueReference="1" description="Duration of the desired object move" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.6"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="accel_fraction" valueReference="2" description="Share of t_move spent accelerating (and the same share braking), in (0, 0.5]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="t_start" valueReference="3" description="Time at which the desired move starts, from the experiment&apos;s start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="x_start" valueReference="4" description="Desired object position before the move" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="x_d" valueReference="5" description="Desired object position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="v_d" valueReference="6" description="Desired object velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="a_d" valueReference="7" description="Desired object acceleration (right-continuous at the profile&apos;s corners)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6" dependencies="1 2 3 4 5"/>
      <Unknown index="7" dependencies="1 2 3 4 5"/>
      <Unknown index="8" dependencies="1 2 3 4 5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
