<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SpatialThreeFingerTask" instantiationToken="{3f81d255-e4b4-5def-b7d6-0e4d07ba7cf5}" description="Task planner of hand spatial_three_finger: the desired motion of the object coordinates x, y, z, rx, ry, rz" version="0.1.0" generationTool="softfinger-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="SpatialThreeFingerTask" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Problems that do not stop the unit, e.g. an unusable resource location (always logged)"/>
    <Category name="logStatusError" description="Calls that return fmi3Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal, with the panic text (always logged)"/>
    <Category name="logCalls" description="Every FMI call and its arguments (with debug logging on)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1.5" stepSize="0.002"/>
  <ModelVariables>
    <Float64 name="time" valueReference="18" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="desired.x" valueReference="0" description="Desired value u_o^d of object coordinate x" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="desired.y" valueReference="1" description="Desired value u_o^d of object coordinate y" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="desired.z" valueReference="2" description="Desired value u_o^d of object coordinate z" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="desired.rx" valueReference="3" description="Desired value u_o^d of object coordinate rx" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="desired.ry" valueReference="4" description="Desired value u_o^d of object coordinate ry" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="desired.rz" valueReference="5" description="Desired value u_o^d of object coordinate rz" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="desired_velocity.x" valueReference="6" description="Desired rate of object coordinate x" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="desired_velocity.y" valueReference="7" description="Desired rate of object coordinate y" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="desired_velocity.z" valueReference="8" description="Desired rate of object coordinate z" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="desired_velocity.rx" valueReference="9" description="Desired rate of object coordinate rx" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="desired_velocity.ry" valueReference="10" description="Desired rate of object coordinate ry" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="desired_velocity.rz" valueReference="11" description="Desired rate of object coordinate rz" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="desired_acceleration.x" valueReference="12" description="Desired acceleration of object coordinate x" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="desired_acceleration.y" valueReference="13" description="Desired acceleration of object coordinate y" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="desired_acceleration.z" valueReference="14" description="Desired acceleration of object coordinate z" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="desired_acceleration.rx" valueReference="15" description="Desired acceleration of object coordinate rx" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="desired_acceleration.ry" valueReference="16" description="Desired acceleration of object coordinate ry" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
    <Float64 name="desired_acceleration.rz" valueReference="17" description="Desired acceleration of object coordinate rz" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="0" dependencies=""/>
    <InitialUnknown valueReference="1" dependencies=""/>
    <InitialUnknown valueReference="2" dependencies=""/>
    <InitialUnknown valueReference="3" dependencies=""/>
    <InitialUnknown valueReference="4" dependencies=""/>
    <InitialUnknown valueReference="5" dependencies=""/>
    <InitialUnknown valueReference="6" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies=""/>
    <InitialUnknown valueReference="8" dependencies=""/>
    <InitialUnknown valueReference="9" dependencies=""/>
    <InitialUnknown valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="11" dependencies=""/>
    <InitialUnknown valueReference="12" dependencies=""/>
    <InitialUnknown valueReference="13" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies=""/>
    <InitialUnknown valueReference="16" dependencies=""/>
    <InitialUnknown valueReference="17" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
