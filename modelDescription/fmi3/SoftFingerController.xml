<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SoftFingerController" instantiationToken="{ae1d93ed-986f-5063-9a85-776158a0032e}" description="Dynamic manipulation controller of eq. (33), sampled every T_c with zero-order hold on tau, with the gamma compensation selected by gamma_mode" version="0.1.0" generationTool="softfinger-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="SoftFingerController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
  <TypeDefinitions>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m/rad" unit="m/rad"/>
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
    <Float64 name="time" valueReference="31" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="K[1]" valueReference="0" description="Normal stiffness of fingertip 1, eq. (2)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="500"/>
    <Float64 name="K[2]" valueReference="1" description="Normal stiffness of fingertip 2, eq. (2)" causality="parameter" variability="fixed" initial="exact" declaredType="N/m" start="500"/>
    <Float64 name="B[1]" valueReference="2" description="Normal damping of fingertip 1, eq. (2)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="0"/>
    <Float64 name="B[2]" valueReference="3" description="Normal damping of fingertip 2, eq. (2)" causality="parameter" variability="fixed" initial="exact" declaredType="N.s/m" start="0"/>
    <Float64 name="m_o" valueReference="4" description="Mass of the grasped object, eq. (35)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="2.2"/>
    <Float64 name="m_f[1]" valueReference="5" description="Moving mass of finger 1, eq. (38)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="0.1025"/>
    <Float64 name="m_f[2]" valueReference="6" description="Moving mass of finger 2, eq. (38)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="0.1025"/>
    <Float64 name="I_m[1]" valueReference="7" description="Rotor inertia of the motor of finger 1, eq. (38)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" start="0.000000783"/>
    <Float64 name="I_m[2]" valueReference="8" description="Rotor inertia of the motor of finger 2, eq. (38)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" start="0.000000783"/>
    <Float64 name="D[1]" valueReference="9" description="Transmission of finger 1: fingertip travel per motor angle, x = D phi" causality="parameter" variability="fixed" initial="exact" declaredType="m/rad" start="0.000159"/>
    <Float64 name="D[2]" valueReference="10" description="Transmission of finger 2: fingertip travel per motor angle, x = D phi" causality="parameter" variability="fixed" initial="exact" declaredType="m/rad" start="0.000159"/>
    <Float64 name="Kp" valueReference="11" description="Position gain of the object-space controller, eq. (33)" causality="parameter" variability="fixed" initial="exact" declaredType="1/s2" start="50"/>
    <Float64 name="Kv" valueReference="12" description="Velocity gain of the object-space controller, eq. (33)" causality="parameter" variability="fixed" initial="exact" declaredType="1/s" start="0.012"/>
    <Int32 name="gamma_mode" valueReference="13" description="Treatment of the deformation effect gamma: 0 none, 1 model (index reduction of the contact constraint), 2 planned (feed-forward), 3 delayed (previous sample; unstable)" causality="parameter" variability="fixed" initial="exact" min="0" max="3" start="1"/>
    <Float64 name="T_c" valueReference="14" description="Control period: the controller samples at k T_c and holds tau in between" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="0.002"/>
    <Float64 name="x_o" valueReference="15" description="Measured object position" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="v_o" valueReference="16" description="Measured object velocity" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="phi_dot[1]" valueReference="17" description="Measured motor angular velocity of finger 1" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="phi_dot[2]" valueReference="18" description="Measured motor angular velocity of finger 2" causality="input" variability="continuous" declaredType="rad/s" start="0"/>
    <Float64 name="f_c[1]" valueReference="19" description="Measured force of fingertip 1 on the object along +x" causality="input" variability="continuous" declaredType="N" start="0"/>
    <Float64 name="f_c[2]" valueReference="20" description="Measured force of fingertip 2 on the object along +x" causality="input" variability="continuous" declaredType="N" start="0"/>
    <Boolean name="contact[1]" valueReference="21" description="Whether fingertip 1 touches the object" causality="input" variability="discrete" start="false"/>
    <Boolean name="contact[2]" valueReference="22" description="Whether fingertip 2 touches the object" causality="input" variability="discrete" start="false"/>
    <Float64 name="x_d" valueReference="23" description="Desired object position" causality="input" variability="continuous" declaredType="m" start="0"/>
    <Float64 name="v_d" valueReference="24" description="Desired object velocity" causality="input" variability="continuous" declaredType="m/s" start="0"/>
    <Float64 name="a_d" valueReference="25" description="Desired object acceleration" causality="input" variability="continuous" declaredType="m/s2" start="0"/>
    <Float64 name="tau[1]" valueReference="26" description="Joint torque command for finger 1, eq. (33), held over T_c" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="tau[2]" valueReference="27" description="Joint torque command for finger 2, eq. (33), held over T_c" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="tau_gamma[1]" valueReference="28" description="Gamma compensation contained in tau[1] (per gamma_mode)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="tau_gamma[2]" valueReference="29" description="Gamma compensation contained in tau[2] (per gamma_mode)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="e_o" valueReference="30" description="Tracking error x_d - x_o at the latest sample" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="26" dependencies="15 16 17 18 19 20 21 22 23 24 25"/>
    <Output valueReference="27" dependencies="15 16 17 18 19 20 21 22 23 24 25"/>
    <Output valueReference="28" dependencies="15 16 17 18 19 20 21 22 23 24 25"/>
    <Output valueReference="29" dependencies="15 16 17 18 19 20 21 22 23 24 25"/>
    <Output valueReference="30" dependencies="15 23"/>
    <InitialUnknown valueReference="26" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="27" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="28" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="29" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="30" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 23"/>
  </ModelStructure>
</fmiModelDescription>
