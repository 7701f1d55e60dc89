<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SpatialThreeFingerTask" guid="{3f81d255-e4b4-5def-b7d6-0e4d07ba7cf5}" description="Task planner of hand spatial_three_finger: the desired motion of the object coordinates x, y, z, rx, ry, rz" version="0.1.0" generationTool="softfinger-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SpatialThreeFingerTask" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0" stopTime="1.5" stepSize="0.002"/>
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
    <ScalarVariable name="desired.z" valueReference="2" description="Desired value u_o^d of object coordinate z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="desired.rx" valueReference="3" description="Desired value u_o^d of object coordinate rx" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="desired.ry" valueReference="4" description="Desired value u_o^d of object coordinate ry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="desired.rz" valueReference="5" description="Desired value u_o^d of object coordinate rz" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="desired_velocity.x" valueReference="6" description="Desired rate of object coordinate x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="desired_velocity.y" valueReference="7" description="Desired rate of object coordinate y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="desired_velocity.z" valueReference="8" description="Desired rate of object coordinate z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="desired_velocity.rx" valueReference="9" description="Desired rate of object coordinate rx" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="desired_velocity.ry" valueReference="10" description="Desired rate of object coordinate ry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="desired_velocity.rz" valueReference="11" description="Desired rate of object coordinate rz" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="desired_acceleration.x" valueReference="12" description="Desired acceleration of object coordinate x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="desired_acceleration.y" valueReference="13" description="Desired acceleration of object coordinate y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="desired_acceleration.z" valueReference="14" description="Desired acceleration of object coordinate z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="desired_acceleration.rx" valueReference="15" description="Desired acceleration of object coordinate rx" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="desired_acceleration.ry" valueReference="16" description="Desired acceleration of object coordinate ry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="desired_acceleration.rz" valueReference="17" description="Desired acceleration of object coordinate rz" causality="output" variability="continuous" initial="calculated">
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
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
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
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
