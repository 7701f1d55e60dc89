<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PlanarThreeFingerHand" guid="{b77dc7ff-0bce-5460-bb49-b036bc9b0788}" description="Plant of hand planar_three_finger: 3 fingers with motors, 4-DOF soft fingertips (unilateral spring-damper contact) and a rigid object" version="0.1.0" generationTool="softfinger-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PlanarThreeFingerHand" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <ScalarVariable name="object.mass" valueReference="0" description="Mass of the grasped object" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.3"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="finger[1].stiffness_normal" valueReference="1" description="Normal stiffness K_f[1,1], eq. (2), of fingertip 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="800"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="finger[2].stiffness_normal" valueReference="2" description="Normal stiffness K_f[1,1], eq. (2), of fingertip 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="800"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="finger[3].stiffness_normal" valueReference="3" description="Normal stiffness K_f[1,1], eq. (2), of fingertip 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="800"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="finger[1].damping_normal" valueReference="4" description="Normal damping B_f[1,1], eq. (2), of fingertip 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="finger[2].damping_normal" valueReference="5" description="Normal damping B_f[1,1], eq. (2), of fingertip 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="finger[3].damping_normal" valueReference="6" description="Normal damping B_f[1,1], eq. (2), of fingertip 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="finger[1].joint[1].tau" valueReference="7" description="Generalised force of finger[1].joint[1] (motor torque / D), held over each step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="finger[1].joint[2].tau" valueReference="8" description="Generalised force of finger[1].joint[2] (motor torque / D), held over each step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="finger[2].joint[1].tau" valueReference="9" description="Generalised force of finger[2].joint[1] (motor torque / D), held over each step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="finger[2].joint[2].tau" valueReference="10" description="Generalised force of finger[2].joint[2] (motor torque / D), held over each step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="finger[3].joint[1].tau" valueReference="11" description="Generalised force of finger[3].joint[1] (motor torque / D), held over each step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="finger[3].joint[2].tau" valueReference="12" description="Generalised force of finger[3].joint[2] (motor torque / D), held over each step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="finger[1].joint[1].phi" valueReference="13" description="Position of finger[1].joint[1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="finger[1].joint[2].phi" valueReference="14" description="Position of finger[1].joint[2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="finger[2].joint[1].phi" valueReference="15" description="Position of finger[2].joint[1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="finger[2].joint[2].phi" valueReference="16" description="Position of finger[2].joint[2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="finger[3].joint[1].phi" valueReference="17" description="Position of finger[3].joint[1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="finger[3].joint[2].phi" valueReference="18" description="Position of finger[3].joint[2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="finger[1].joint[1].phi_dot" valueReference="19" description="Velocity of finger[1].joint[1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="finger[1].joint[2].phi_dot" valueReference="20" description="Velocity of finger[1].joint[2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="finger[2].joint[1].phi_dot" valueReference="21" description="Velocity of finger[2].joint[1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="finger[2].joint[2].phi_dot" valueReference="22" description="Velocity of finger[2].joint[2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="finger[3].joint[1].phi_dot" valueReference="23" description="Velocity of finger[3].joint[1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="finger[3].joint[2].phi_dot" valueReference="24" description="Velocity of finger[3].joint[2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="object.position[1]" valueReference="25" description="Object centre of mass, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="object.position[2]" valueReference="26" description="Object centre of mass, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="object.position[3]" valueReference="27" description="Object centre of mass, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="object.orientation[1]" valueReference="28" description="Object orientation quaternion (object to world), component w" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="object.orientation[2]" valueReference="29" description="Object orientation quaternion (object to world), component x" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="object.orientation[3]" valueReference="30" description="Object orientation quaternion (object to world), component y" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="object.orientation[4]" valueReference="31" description="Object orientation quaternion (object to world), component z" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="object.velocity[1]" valueReference="32" description="Object linear velocity, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="object.velocity[2]" valueReference="33" description="Object linear velocity, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="object.velocity[3]" valueReference="34" description="Object linear velocity, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="object.angular_velocity[1]" valueReference="35" description="Object angular velocity about world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="object.angular_velocity[2]" valueReference="36" description="Object angular velocity about world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="object.angular_velocity[3]" valueReference="37" description="Object angular velocity about world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="object.x" valueReference="38" description="Object coordinate x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="object.y" valueReference="39" description="Object coordinate y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="object.rz" valueReference="40" description="Object coordinate rz" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="finger[1].contact_force[1]" valueReference="41" description="Contact force on the object (contact frame, eq. 2; 0 when open) of fingertip 1, normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="finger[1].contact_force[2]" valueReference="42" description="Contact force on the object (contact frame, eq. 2; 0 when open) of fingertip 1, tangent 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="finger[1].contact_force[3]" valueReference="43" description="Contact force on the object (contact frame, eq. 2; 0 when open) of fingertip 1, tangent 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="finger[1].contact_force[4]" valueReference="44" description="Contact force on the object (contact frame, eq. 2; 0 when open) of fingertip 1, about the normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="finger[2].contact_force[1]" valueReference="45" description="Contact force on the object (contact frame, eq. 2; 0 when open) of fingertip 2, normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="finger[2].contact_force[2]" valueReference="46" description="Contact force on the object (contact frame, eq. 2; 0 when open) of fingertip 2, tangent 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="finger[2].contact_force[3]" valueReference="47" description="Contact force on the object (contact frame, eq. 2; 0 when open) of fingertip 2, tangent 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="finger[2].contact_force[4]" valueReference="48" description="Contact force on the object (contact frame, eq. 2; 0 when open) of fingertip 2, about the normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="finger[3].contact_force[1]" valueReference="49" description="Contact force on the object (contact frame, eq. 2; 0 when open) of fingertip 3, normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="finger[3].contact_force[2]" valueReference="50" description="Contact force on the object (contact frame, eq. 2; 0 when open) of fingertip 3, tangent 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="finger[3].contact_force[3]" valueReference="51" description="Contact force on the object (contact frame, eq. 2; 0 when open) of fingertip 3, tangent 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="finger[3].contact_force[4]" valueReference="52" description="Contact force on the object (contact frame, eq. 2; 0 when open) of fingertip 3, about the normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="finger[1].deformation[1]" valueReference="53" description="Deformation d_f (contact frame, eq. 3) of fingertip 1, normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="finger[1].deformation[2]" valueReference="54" description="Deformation d_f (contact frame, eq. 3) of fingertip 1, tangent 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="finger[1].deformation[3]" valueReference="55" description="Deformation d_f (contact frame, eq. 3) of fingertip 1, tangent 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="finger[1].deformation[4]" valueReference="56" description="Deformation d_f (contact frame, eq. 3) of fingertip 1, about the normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="finger[2].deformation[1]" valueReference="57" description="Deformation d_f (contact frame, eq. 3) of fingertip 2, normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="finger[2].deformation[2]" valueReference="58" description="Deformation d_f (contact frame, eq. 3) of fingertip 2, tangent 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="finger[2].deformation[3]" valueReference="59" description="Deformation d_f (contact frame, eq. 3) of fingertip 2, tangent 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="finger[2].deformation[4]" valueReference="60" description="Deformation d_f (contact frame, eq. 3) of fingertip 2, about the normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="finger[3].deformation[1]" valueReference="61" description="Deformation d_f (contact frame, eq. 3) of fingertip 3, normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="finger[3].deformation[2]" valueReference="62" description="Deformation d_f (contact frame, eq. 3) of fingertip 3, tangent 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="finger[3].deformation[3]" valueReference="63" description="Deformation d_f (contact frame, eq. 3) of fingertip 3, tangent 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="finger[3].deformation[4]" valueReference="64" description="Deformation d_f (contact frame, eq. 3) of fingertip 3, about the normal" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="finger[1].contact" valueReference="65" description="Whether fingertip 1 touches the object (unilateral contact)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="finger[2].contact" valueReference="66" description="Whether fingertip 2 touches the object (unilateral contact)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="finger[3].contact" valueReference="67" description="Whether fingertip 3 touches the object (unilateral contact)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
