<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SoftFingerHandHIL" instantiationToken="{c0265f7e-79f8-521f-a50b-9b78e6813def}" description="The real two-finger hand (hardware in the loop) through its I/O board, Dynamixel servos or CiA 402 drives: a drop-in replacement of SoftFingerHand, with the object&apos;s motion estimated from the finger positions and the pad forces, or without pads by an observer from the motor torques" version="0.1.0" generationTool="softfinger-fmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="SoftFingerHandHIL" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="true" canGetAndSetFMUState="false" canSerializeFMUState="false" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m/rad" unit="m/rad"/>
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
    <Float64 name="time" valueReference="47" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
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
    <Float64 name="l[1]" valueReference="11" description="Distance from the object&apos;s origin to its surface at contact 1, eq. (3)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.03"/>
    <Float64 name="l[2]" valueReference="12" description="Distance from the object&apos;s origin to its surface at contact 2, eq. (3)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.03"/>
    <Float64 name="r_tip" valueReference="13" description="Radius of the hemispherical soft fingertips, eq. (3)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.01"/>
    <Float64 name="d0[1]" valueReference="14" description="Deformation of fingertip 1 at t = 0 (&gt; 0 on the left, &lt; 0 on the right), eq. (34)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0.0025"/>
    <Float64 name="d0[2]" valueReference="15" description="Deformation of fingertip 2 at t = 0 (&gt; 0 on the left, &lt; 0 on the right), eq. (34)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="-0.0025"/>
    <Float64 name="T_c" valueReference="16" description="Board control period: the fixed communication step; the board must report it at handshake" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="0.002"/>
    <String name="device" valueReference="17" description="The hand&apos;s link and protocol: the board protocol on serial:PATH[?baud=N] (e.g. serial:/dev/ttyACM0?baud=1000000) or udp:HOST:PORT; Dynamixel Protocol 2.0 servos on dynamixel:PATH[?baud=N&amp;ids=1,2]; CiA 402 drives through an SLCAN adapter on canopen-slcan:PATH[?bitrate=N&amp;nodes=1,2] or on a SocketCAN interface on canopen-socketcan:IFACE[?nodes=1,2] (ids and nodes in finger order; docs/hil-drives.md)" causality="parameter" variability="fixed" initial="exact">
      <Start value="udp:127.0.0.1:7000"/>
    </String>
    <Boolean name="realtime" valueReference="18" description="Pace each fmi2DoStep to the wall clock on absolute deadlines k T_c (clock_nanosleep), with SCHED_FIFO and mlockall when permitted; false steps as fast as the master calls (the emulator&apos;s lockstep mode)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Int32 name="realtime_priority" valueReference="19" description="SCHED_FIFO priority of the stepping thread in real-time mode (1 lowest, 99 highest; the watchdog thread runs one above it); 0 keeps SCHED_OTHER" causality="parameter" variability="fixed" initial="exact" min="0" max="99" start="10"/>
    <Float64 name="late_tolerance" valueReference="20" description="How late a step&apos;s state frame may arrive after its period ended before it is a deadline overrun (fault 8); a later one within it counts in hil_late_steps. The default, 10 ms, is above the worst lateness measured on a loaded 2-core host (docs/hil-protocol.md) and half the default watchdog; real-time mode only" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="0.01"/>
    <Int32 name="watchdog_periods" valueReference="21" description="Safe stop when no fmi2DoStep arrives within this many periods (host watchdog; the board&apos;s is one period longer); also bounds every call&apos;s wait on the board" causality="parameter" variability="fixed" initial="exact" min="2" max="1000000" start="10"/>
    <Int32 name="invalid_frame_limit" valueReference="22" description="Consecutive invalid state frames (CRC, framing, length) counted as late steps; one more is fault 4" causality="parameter" variability="fixed" initial="exact" min="0" max="1000" start="1"/>
    <String name="telemetry_file" valueReference="23" description="CSV file of every frame sent and received with host and board times (docs/hil-protocol.md, Telemetry); empty for none" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="calibration_file" valueReference="24" description="Calibration TOML of the hand; empty for the FMU&apos;s shipped one of the device&apos;s backend: resources/softfinger-hand.toml (board), xm430-w350-pair.toml (dynamixel), cia402-pair.toml (canopen-slcan, canopen-socketcan)" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="calibration_overrides" valueReference="25" description="Calibration values to override, key=value separated by &apos;;&apos; with the calibration&apos;s keys (torque_constant[2]=0.0255; zero_position[1]=-0.0401); D[i] is the transmission" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="tau[1]" valueReference="26" description="Joint torque of the motor of finger 1, held over the step" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="tau[2]" valueReference="27" description="Joint torque of the motor of finger 2, held over the step" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="x_o" valueReference="28" description="Object position along x" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="v_o" valueReference="29" description="Object velocity along x" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="a_o" valueReference="30" description="Object acceleration, sum of the contact forces over m_o, eq. (35)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="x_f[1]" valueReference="31" description="Fingertip joint position of finger 1, x = D phi" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="x_f[2]" valueReference="32" description="Fingertip joint position of finger 2, x = D phi" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="phi[1]" valueReference="33" description="Motor angle of finger 1" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="phi[2]" valueReference="34" description="Motor angle of finger 2" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="phi_dot[1]" valueReference="35" description="Motor angular velocity of finger 1" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="phi_dot[2]" valueReference="36" description="Motor angular velocity of finger 2" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="d[1]" valueReference="37" description="Deformation of fingertip 1, d = x_f - x_o - Delta, eq. (3)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="d[2]" valueReference="38" description="Deformation of fingertip 2, d = x_f - x_o - Delta, eq. (3)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="f_c[1]" valueReference="39" description="Force of fingertip 1 on the object along +x, eq. (2); 0 when open" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="f_c[2]" valueReference="40" description="Force of fingertip 2 on the object along +x, eq. (2); 0 when open" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Boolean name="contact[1]" valueReference="41" description="Whether fingertip 1 touches the object (unilateral contact)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="contact[2]" valueReference="42" description="Whether fingertip 2 touches the object (unilateral contact)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="hil_round_trip" valueReference="43" description="Time from writing the latest command frame to decoding its state frame" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Float64 name="hil_wake_up" valueReference="44" description="How late the latest step woke after its absolute deadline (real time; 0 otherwise)" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Int32 name="hil_late_steps" valueReference="45" description="Steps whose state frame came after their period ended (real time) or was invalid within invalid_frame_limit" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="hil_fault" valueReference="46" description="Latched fault: 0 none, 1 transport, 2 link closed, 3 reply timeout, 4 invalid frames, 5 board fault, 6 emergency stop, 7 watchdog, 8 deadline overrun, 9 invalid input, 10 telemetry, 11 handshake, 12 session refused, 13 board locked (docs/hil-protocol.md)" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <InitialUnknown valueReference="28" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="29" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="30" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="31" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="32" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="33" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="34" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="35" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="36" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="37" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="38" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="39" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="40" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="41" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="42" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="43" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="44" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="45" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
    <InitialUnknown valueReference="46" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
  </ModelStructure>
</fmiModelDescription>
