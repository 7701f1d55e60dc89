<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PlanarThreeFingerTask" guid="{6eadea14-baf8-58cc-8fab-033910331f80}" description="Task planner of hand planar_three_finger: the desired motion of the object coordinates x, y, rz" version="0.1.0" generationTool="softfinger-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PlanarThreeFingerTask" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Problems that do not stop the unit, e.g. an unusable resource location (always logged)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal, with the panic text (always logged)"/>
    <Category name="logCalls" description="Every FMI call and its arguments (with debug logging on)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1.2" stepSize="0.002"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="desired.x" valueReference="0" description="Desired value u_o^d of object coordinate x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="desired.y" valueReference="1" description="Desired value u_o^d of object coordinate y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="desired.rz" valueReference="2" description="Desired value u_o^d of object coordinate rz" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="desired_velocity.x" valueReference="3" description="Desired rate of object coordinate x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="desired_velocity.y" valueReference="4" description="Desired rate of object coordinate y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="desired_velocity.rz" valueReference="5" description="Desired rate of object coordinate rz" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="desired_acceleration.x" valueReference="6" description="Desired acceleration of object coordinate x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="desired_acceleration.y" valueReference="7" description="Desired acceleration of object coordinate y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="desired_acceleration.rz" valueReference="8" description="Desired acceleration of object coordinate rz" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
