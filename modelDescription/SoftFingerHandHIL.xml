<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SoftFingerHandHIL" guid="{c0265f7e-79f8-521f-a50b-9b78e6813def}" description="The real two-finger hand (hardware in the loop) through its I/O board, Dynamixel servos or CiA 402 drives: a drop-in replacement of SoftFingerHand, with the object&apos;s motion estimated from the finger positions and the pad forces, or without pads by an observer from the motor torques" version="0.1.0" generationTool="softfinger-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SoftFingerHandHIL" needsExecutionTool="false" canHandleVariableCommunicationStepSize="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="false" canSerializeFMUstate="false" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="T_c" valueReference="16" description="Board control period: the fixed communication step; the board must report it at handshake" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="device" valueReference="17" description="The hand&apos;s link and protocol: the board protocol on serial:PATH[?baud=N] (e.g. serial:/dev/ttyACM0?baud=1000000) or udp:HOST:PORT; Dynamixel Protocol 2.0 servos on dynamixel:PATH[?baud=N&amp;ids=1,2]; CiA 402 drives through an SLCAN adapter on canopen-slcan:PATH[?bitrate=N&amp;nodes=1,2] or on a SocketCAN interface on canopen-socketcan:IFACE[?nodes=1,2] (ids and nodes in finger order; docs/hil-drives.md)" causality="parameter" variability="fixed" initial="exact">
      <String start="udp:127.0.0.1:7000"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="realtime" valueReference="18" description="Pace each fmi2DoStep to the wall clock on absolute deadlines k T_c (clock_nanosleep), with SCHED_FIFO and mlockall when permitted; false steps as fast as the master calls (the emulator&apos;s lockstep mode)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="realtime_priority" valueReference="19" description="SCHED_FIFO priority of the stepping thread in real-time mode (1 lowest, 99 highest; the watchdog thread runs one above it); 0 keeps SCHED_OTHER" causality="parameter" variability="fixed" initial="exact">
      <Integer start="10" min="0" max="99"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="late_tolerance" valueReference="20" description="How late a step&apos;s state frame may arrive after its period ended before it is a deadline overrun (fault 8); a later one within it counts in hil_late_steps. The default, 10 ms, is above the worst lateness measured on a loaded 2-core host (docs/hil-protocol.md) and half the default watchdog; real-time mode only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="watchdog_periods" valueReference="21" description="Safe stop when no fmi2DoStep arrives within this many periods (host watchdog; the board&apos;s is one period longer); also bounds every call&apos;s wait on the board" causality="parameter" variability="fixed" initial="exact">
      <Integer start="10" min="2" max="1000000"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="invalid_frame_limit" valueReference="22" description="Consecutive invalid state frames (CRC, framing, length) counted as late steps; one more is fault 4" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="1000"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="telemetry_file" valueReference="23" description="CSV file of every frame sent and received with host and board times (docs/hil-protocol.md, Telemetry); empty for none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="calibration_file" valueReference="24" description="Calibration TOML of the hand; empty for the FMU&apos;s shipped one of the device&apos;s backend: resources/softfinger-hand.toml (board), xm430-w350-pair.toml (dynamixel), cia402-pair.toml (canopen-slcan, canopen-socketcan)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="calibration_overrides" valueReference="25" description="Calibration values to override, key=value separated by &apos;;&apos; with the calibration&apos;s keys (torque_constant[2]=0.0255; zero_position[1]=-0.0401); D[i] is the transmission" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="tau[1]" valueReference="26" description="Joint torque of the motor of finger 1, held over the step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="tau[2]" valueReference="27" description="Joint torque of the motor of finger 2, held over the step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="x_o" valueReference="28" description="Object position along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="v_o" valueReference="29" description="Object velocity along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="a_o" valueReference="30" description="Object acceleration, sum of the contact forces over m_o, eq. (35)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="x_f[1]" valueReference="31" description="Fingertip joint position of finger 1, x = D phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="x_f[2]" valueReference="32" description="Fingertip joint position of finger 2, x = D phi" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="phi[1]" valueReference="33" description="Motor angle of finger 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="phi[2]" valueReference="34" description="Motor angle of finger 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="phi_dot[1]" valueReference="35" description="Motor angular velocity of finger 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="phi_dot[2]" valueReference="36" description="Motor angular velocity of finger 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="d[1]" valueReference="37" description="Deformation of fingertip 1, d = x_f - x_o - Delta, eq. (3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="d[2]" valueReference="38" description="Deformation of fingertip 2, d = x_f - x_o - Delta, eq. (3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="f_c[1]" valueReference="39" description="Force of fingertip 1 on the object along +x, eq. (2); 0 when open" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="f_c[2]" valueReference="40" description="Force of fingertip 2 on the object along +x, eq. (2); 0 when open" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="contact[1]" valueReference="41" description="Whether fingertip 1 touches the object (unilateral contact)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="contact[2]" valueReference="42" description="Whether fingertip 2 touches the object (unilateral contact)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="hil_round_trip" valueReference="43" description="Time from writing the latest command frame to decoding its state frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="hil_wake_up" valueReference="44" description="How late the latest step woke after its absolute deadline (real time; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="hil_late_steps" valueReference="45" description="Steps whose state frame came after their period ended (real time) or was invalid within invalid_frame_limit" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="hil_fault" valueReference="46" description="Latched fault: 0 none, 1 transport, 2 link closed, 3 reply timeout, 4 invalid frames, 5 board fault, 6 emergency stop, 7 watchdog, 8 deadline overrun, 9 invalid input, 10 telemetry, 11 handshake, 12 session refused, 13 board locked (docs/hil-protocol.md)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
