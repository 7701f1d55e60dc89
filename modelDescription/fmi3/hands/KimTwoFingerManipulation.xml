<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="KimTwoFingerManipulation" instantiationToken="{097cfcb7-86d5-5979-a6e7-54e21558bbbc}" description="Closed loop of hand kim_two_finger (task planner, eq. 33 controller, plant) moving the object coordinates x; communication steps are whole control periods of 0.002 s" version="0.1.0" generationTool="softfinger-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="KimTwoFingerManipulation" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="1" unit="1"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="1/s2" unit="1/s2"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Problems that do not stop the unit, e.g. an unusable resource location (always logged)"/>
    <Category name="logStatusError" description="Calls that return fmi3Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal, with the panic text (always logged)"/>
    <Category name="logCalls" description="Every FMI call and its arguments (with debug logging on)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1.6" stepSize="0.002"/>
  <ModelVariables>
    <Float64 name="time" valueReference="20" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="object.mass" valueReference="0" description="Mass of the grasped object" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="2.2"/>
    <Float64 name="finger[1].stiffness_normal" valueReference="1" description="Normal stiffness K_f[1,1], eq. (2), of fingertip 1" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="500"/>
    <Float64 name="finger[2].stiffness_normal" valueReference="2" description="Normal stiffness K_f[1,1], eq. (2), of fingertip 2" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="500"/>
    <Float64 name="finger[1].damping_normal" valueReference="3" description="Normal damping B_f[1,1], eq. (2), of fingertip 1" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="0"/>
    <Float64 name="finger[2].damping_normal" valueReference="4" description="Normal damping B_f[1,1], eq. (2), of fingertip 2" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="0"/>
    <Float64 name="Kp.x" valueReference="5" description="Kp of object coordinate x, eq. (33)" causality="parameter" variability="fixed" initial="exact" declaredType="1/s2" start="50"/>
    <Float64 name="Kv.x" valueReference="6" description="Kv of object coordinate x, eq. (33)" causality="parameter" variability="fixed" initial="exact" declaredType="1/s" start="0.012"/>
    <Int32 name="gamma_mode" valueReference="7" description="Treatment of the deformation effect gamma: 0 none, 1 model, 2 planned, 3 delayed" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="1"/>
    <Float64 name="finger[1].friction" valueReference="8" description="Coulomb friction coefficient mu (for the friction margin) of fingertip 1" causality="parameter" variability="fixed" initial="exact" declaredType="1" start="1"/>
    <Float64 name="finger[2].friction" valueReference="9" description="Coulomb friction coefficient mu (for the friction margin) of fingertip 2" causality="parameter" variability="fixed" initial="exact" declaredType="1" start="1"/>
    <Float64 name="object.x" valueReference="10" description="Object coordinate x" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="desired.x" valueReference="11" description="Desired object coordinate x" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="finger[1].joint[1].tau" valueReference="12" description="Generalised force of finger[1].joint[1] (motor torque / D), held over each step" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="finger[2].joint[1].tau" valueReference="13" description="Generalised force of finger[2].joint[1] (motor torque / D), held over each step" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="finger[1].normal_force" valueReference="14" description="Normal contact force of fingertip 1 on the object; 0 when open" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="finger[2].normal_force" valueReference="15" description="Normal contact force of fingertip 2 on the object; 0 when open" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="finger[1].friction_margin" valueReference="16" description="Friction margin of fingertip 1: 1 - (used / available) of the tangential force and torsional moment limits; &lt; 0 means slipping" causality="output" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="finger[2].friction_margin" valueReference="17" description="Friction margin of fingertip 2: 1 - (used / available) of the tangential force and torsional moment limits; &lt; 0 means slipping" causality="output" variability="continuous" initial="calculated" declaredType="1"/>
    <Boolean name="finger[1].slip_risk" valueReference="18" description="Whether fingertip 1&apos;s friction margin is below the slip threshold" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="finger[2].slip_risk" valueReference="19" description="Whether fingertip 2&apos;s friction margin is below the slip threshold" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <InitialUnknown valueReference="10" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="11" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="12" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="13" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="14" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="15" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="16" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="17" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="18" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="19" dependencies="0 1 2 3 4 5 6 7 8 9"/>
  </ModelStructure>
</fmiModelDescription>
