<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SoftFingerManipulation" guid="{1717ebf7-5fa3-550a-a667-83de1c8a77d3}" description="Closed loop of soft-fingertip manipulation: trapezoidal task planner, sampled dynamic manipulation controller, two-finger hand with soft fingertips and object" version="0.1.0" generationTool="softfinger-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SoftFingerManipulation" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m/rad">
      <BaseUnit m="1" rad="-1"/>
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
  <LogCategories>
    <Category name="logStatusWarning" description="Problems that do not stop the unit, e.g. an unusable resource location (always logged)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal, with the panic text (always logged)"/>
    <Category name="logCalls" description="Every FMI call and its arguments (with debug logging on)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1.6" stepSize="0.002"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="K[1]" valueReference="0" description="Normal stiffness of fingertip 1, eq. (2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="500"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="K[2]" valueReference="1" description="Normal stiffness of fingertip 2, eq. (2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="500"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="B[1]" valueReference="2" description="Normal damping of fingertip 1, eq. (2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="B[2]" valueReference="3" description="Normal damping of fingertip 2, eq. (2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="m_o" valueReference="4" description="Mass of the grasped object, eq. (35)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2.2"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="m_f[1]" valueReference="5" description="Moving mass of finger 1, eq. (38)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.1025"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="m_f[2]" valueReference="6" description="Moving mass of finger 2, eq. (38)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.1025"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="I_m[1]" valueReference="7" description="Rotor inertia of the motor of finger 1, eq. (38)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.000000783"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="I_m[2]" valueReference="8" description="Rotor inertia of the motor of finger 2, eq. (38)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.000000783"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="D[1]" valueReference="9" description="Transmission of finger 1: fingertip travel per motor angle, x = D phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/rad" start="0.000159"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="D[2]" valueReference="10" description="Transmission of finger 2: fingertip travel per motor angle, x = D phi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/rad" start="0.000159"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="l[1]" valueReference="11" description="Distance from the object&apos;s origin to its surface at contact 1, eq. (3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.03"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="l[2]" valueReference="12" description="Distance from the object&apos;s origin to its surface at contact 2, eq. (3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.03"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="r_tip" valueReference="13" description="Radius of the hemispherical soft fingertips, eq. (3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="d0[1]" valueReference="14" description="Deformation of fingertip 1 at t = 0 (&gt; 0 on the left, &lt; 0 on the right), eq. (34)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="d0[2]" valueReference="15" description="Deformation of fingertip 2 at t = 0 (&gt; 0 on the left, &lt; 0 on the right), eq. (34)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.0025"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="Kp" valueReference="16" description="Position gain of the object-space controller, eq. (33)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" start="50"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="Kv" valueReference="17" description="Velocity gain of the object-space controller, eq. (33)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.012"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="gamma_mode" valueReference="18" description="Treatment of the deformation effect gamma: 0 none, 1 model (index reduction of the contact constraint), 2 planned (feed-forward), 3 delayed (previous sample; unstable)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="3"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="T_c" valueReference="19" description="Control period: the controller samples at k T_c and holds tau in between" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="x_travel" valueReference="20" description="Distance of the desired object move (negative towards -x)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.032"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="t_move" valueReference="21" description="Duration of the desired object move" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.6"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="accel_fraction" valueReference="22" description="Share of t_move spent accelerating (and the same share braking), in (0, 0.5]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="t_start" valueReference="23" description="Time at which the desired move starts, from the experiment&apos;s start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="x_start" valueReference="24" description="Desired object position before the move" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="x_o" valueReference="25" description="Object position along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="v_o" valueReference="26" description="Object velocity along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="a_o" valueReference="27" description="Object acceleration, sum of the contact forces over m_o, eq. (35)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="x_f[1]" valueReference="28" description="Fingertip joint position of finger 1, x = D phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="x_f[2]" valueReference="29" description="Fingertip joint position of finger 2, x = D phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="phi[1]" valueReference="30" description="Motor angle of finger 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="phi[2]" valueReference="31" description="Motor angle of finger 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="phi_dot[1]" valueReference="32" description="Motor angular velocity of finger 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="phi_dot[2]" valueReference="33" description="Motor angular velocity of finger 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="d[1]" valueReference="34" description="Deformation of fingertip 1, d = x_f - x_o - Delta, eq. (3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="d[2]" valueReference="35" description="Deformation of fingertip 2, d = x_f - x_o - Delta, eq. (3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="f_c[1]" valueReference="36" description="Force of fingertip 1 on the object along +x, eq. (2); 0 when open" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="f_c[2]" valueReference="37" description="Force of fingertip 2 on the object along +x, eq. (2); 0 when open" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="contact[1]" valueReference="38" description="Whether fingertip 1 touches the object (unilateral contact)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="contact[2]" valueReference="39" description="Whether fingertip 2 touches the object (unilateral contact)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="x_d" valueReference="40" description="Desired object position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="v_d" valueReference="41" description="Desired object velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="a_d" valueReference="42" description="Desired object acceleration (right-continuous at the profile&apos;s corners)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="e_o" valueReference="43" description="Tracking error x_d - x_o" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="tau[1]" valueReference="44" description="Joint torque of finger 1, eq. (33), held since the latest sample" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="tau[2]" valueReference="45" description="Joint torque of finger 2, eq. (33), held since the latest sample" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="gamma[1]" valueReference="46" description="Fundamental gamma of finger 1, (I*/D) d&apos;&apos; from the actual deformation, eq. (28)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="gamma[2]" valueReference="47" description="Fundamental gamma of finger 2, (I*/D) d&apos;&apos; from the actual deformation, eq. (28)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="tau_gamma[1]" valueReference="48" description="Gamma compensation the controller applied in tau[1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="tau_gamma[2]" valueReference="49" description="Gamma compensation the controller applied in tau[2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
