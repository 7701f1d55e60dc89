//! `SoftFingerHandHIL`: the drop-in replacement of `SoftFingerHand` that drives the real
//! two-fingered hand (Kim, Sec. 4.2, Fig. 12) through its I/O board (docs/hil-protocol.md).
//! Same inputs and outputs as `SoftFingerHand`, plus the diagnostics `hil_round_trip`,
//! `hil_late_steps` and `hil_fault`.
//!
//! - **Initialisation** (fmi2ExitInitializationMode) loads the calibration (resources/
//!   `softfinger-hand.toml` unless `calibration_file` names another, then `D[i]` as the
//!   transmission, then `calibration_overrides`), connects to `device`, shakes hands, starts the
//!   host watchdog and exchanges one period with zero torque to read the initial outputs (in
//!   the emulator's lockstep mode that advances the emulated hand by one period). With
//!   `realtime` it also tries mlockall and SCHED_FIFO for the calling thread and logs a warning
//!   naming what was not permitted.
//! - **Each fmi2DoStep** is one board period (`T_c`; any other step size is fmi2Error): with
//!   `realtime` it first sleeps until the step's absolute deadline on CLOCK_MONOTONIC
//!   (clock_nanosleep, TIMER_ABSTIME; the deadlines are `start + k T_c`, so lateness does not
//!   accumulate), then exchanges the torques for the state frame. A step is late when its state
//!   frame arrives after the start of the next period, or when the answer was invalid within
//!   `invalid_frame_limit` (the outputs then hold their previous values); it is counted in
//!   `hil_late_steps`. Later than `late_tolerance` is a deadline overrun (fault 8). This path
//!   allocates nothing (fmu/tests/hil_no_allocation.rs).
//! - **Faults** (`FaultCause` codes in `hil_fault`): the hand is put in safe stop first, then
//!   the step returns fmi2Error with the fault in the log, or for the board's emergency stop
//!   fmi2Discard with fmi2Terminated = true. fmi2Terminate, fmi2Reset, fmi2FreeInstance, every
//!   other fmi2Error, and the process's exit (an atexit handler over every live instance) send
//!   the safe stop too; on SIGKILL nothing runs on the host, and the board's own watchdog (set in
//!   the Hello to `watchdog_periods + 1` periods) stops the drivers.
//! - **The object's motion** is not measured by the board: it is estimated from the fingers that
//!   touch ([`softfinger_hil::estimate`], eqs. 2, 3 and 35), with pads from their forces, without
//!   pads by the model-based observer ([`softfinger_hil::observer`]), which takes the hand's
//!   `K[i]`, `B[i]`, `m_o`, `m_f[i]`, `I_m[i]` (unless the calibration gives the motor inertia)
//!   and `d0[i]` (the initial grasp) as its model. With pads those are accepted for the drop-in
//!   and not used.
//!
//! This file is the unit's declaration and the mapping between its variables and the session;
//! the session (the fail-safe hand, the pacing, the process-exit stop) and the estimate are the
//! `softfinger_hil` crate's ([`softfinger_hil::session`], [`softfinger_hil::pacing`]).

use std::sync::Mutex;
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};
use softfinger::Parameters;
use softfinger_hil::calibration::{CIA402_CALIBRATION, SHIPPED_CALIBRATION, XM430_CALIBRATION};
use softfinger_hil::estimate::{Estimate, Estimator};
use softfinger_hil::pacing::Pacing;
use softfinger_hil::session::Session;
use softfinger_hil::sync::lock;
use softfinger_hil::telemetry::Telemetry;
use softfinger_hil::{
    connect, Calibration, Device, DriverConfig, FailSafeHand, FailSafePolicy, FaultCause,
};

use crate::declaration::{
    Boolean, Builder, Capabilities, Declaration, Integer, PerFinger, Real, Text, Values, FINGERS,
};
use crate::unit::{
    BuildError, DataContext, Environment, ModelContext, SafeStateReason, StepOutcome, Unit,
};
use crate::units::hand::{declare_torques, HandOutputs};
use crate::units::PlantParameters;

// The estimate is of the hand this unit declares.
const _: () = assert!(softfinger_hil::estimate::FINGERS == FINGERS);

/// The board's calibration file in the FMU's resources/ directory.
pub const CALIBRATION_RESOURCE: &str = "softfinger-hand.toml";
/// The calibration of a Dynamixel XM430-W350 pair in the FMU's resources/ directory.
pub const DYNAMIXEL_CALIBRATION_RESOURCE: &str = "xm430-w350-pair.toml";
/// The calibration of a CiA 402 drive pair in the FMU's resources/ directory.
pub const CANOPEN_CALIBRATION_RESOURCE: &str = "cia402-pair.toml";

/// The shipped calibration file for the backend `device` names.
fn calibration_resource(device: &Device) -> &'static str {
    match device {
        Device::Serial { .. } | Device::Udp { .. } => CALIBRATION_RESOURCE,
        Device::Dynamixel { .. } => DYNAMIXEL_CALIBRATION_RESOURCE,
        Device::CanopenSlcan { .. } | Device::CanopenSocketcan { .. } => {
            CANOPEN_CALIBRATION_RESOURCE
        }
    }
}

/// The HIL unit's variables.
#[derive(Debug)]
pub struct HilVariables {
    plant: PlantParameters,
    /// T_c, board period = the fixed communication step (s).
    period: Real,
    device: Text,
    realtime: Boolean,
    realtime_priority: Integer,
    /// late_tolerance (s).
    late_tolerance: Real,
    watchdog_periods: Integer,
    invalid_frame_limit: Integer,
    telemetry_file: Text,
    calibration_file: Text,
    calibration_overrides: Text,
    /// tau[i], joint torque input (N m).
    torque: PerFinger<Real>,
    outputs: HandOutputs,
    /// hil_round_trip (s).
    round_trip: Real,
    /// hil_wake_up (s).
    wake_up: Real,
    late_steps: Integer,
    fault: Integer,
}

/// What the unit puts out, from the latest reading; the FMU-state payload (never saved: the
/// unit has no FMU states, its state is the hand's).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct HilData {
    /// The fingers as measured and the object as estimated.
    estimate: Estimate,
    /// How late the latest step woke after its deadline (s).
    wake_up: f64,
    late_steps: i32,
    fault: i32,
}

/// The HIL unit's model: the session behind a mutex (a step needs it mutable; FMI calls on one
/// instance never overlap, so the lock is never contended and allocates nothing).
pub struct HilModel {
    session: Mutex<Session>,
    initial: HilData,
    estimator: Estimator,
    /// T_c (s).
    period: f64,
    /// late_tolerance (ns).
    late_tolerance: i128,
}

impl std::fmt::Debug for HilModel {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter
            .debug_struct("HilModel")
            .field("period", &self.period)
            .finish_non_exhaustive()
    }
}

/// The `SoftFingerHandHIL` unit.
#[derive(Debug)]
pub struct SoftFingerHandHIL;

fn unit_error(message: impl Into<String>) -> BuildError {
    BuildError::Unit(message.into())
}

/// Applies `key=value` pairs separated by `;` (calibration keys, e.g. `torque_constant[2]=0.03`).
fn apply_overrides(calibration: &mut Calibration, overrides: &str) -> Result<(), BuildError> {
    for pair in overrides
        .split(';')
        .map(str::trim)
        .filter(|p| !p.is_empty())
    {
        let (key, value) = pair.split_once('=').ok_or_else(|| {
            unit_error(format!(
                "calibration_overrides: {pair:?} is not key=value (pairs separated by ';')"
            ))
        })?;
        let key = key.trim();
        if key.starts_with("transmission") {
            return Err(unit_error(format!(
                "calibration_overrides: {key} is the parameter D[i] of this unit; set that instead"
            )));
        }
        let value: f64 = value.trim().parse().map_err(|_| {
            unit_error(format!(
                "calibration_overrides: {key} = {:?} is not a number",
                value.trim()
            ))
        })?;
        calibration
            .override_value(key, value)
            .map_err(|error| unit_error(format!("calibration_overrides: {error}")))?;
    }
    Ok(())
}

impl HilVariables {
    /// The calibration: the file (the shipped one of `device`'s backend unless one is named),
    /// D[i] as the transmission, then the overrides.
    fn calibration(
        &self,
        values: &Values,
        parameters: &Parameters,
        device: &Device,
        environment: &Environment,
    ) -> Result<Calibration, BuildError> {
        let file = values.text(self.calibration_file);
        let path = if file.is_empty() {
            let resource = calibration_resource(device);
            environment
                .resource_directory
                .map(|directory| directory.join(resource))
                .ok_or_else(|| {
                    unit_error(format!(
                        "no resources/ directory to read {resource} from (the \
                         fmuResourceLocation is not a local file: URI); set calibration_file"
                    ))
                })?
        } else {
            std::path::PathBuf::from(file)
        };
        let mut calibration =
            Calibration::load(&path).map_err(|error| unit_error(error.to_string()))?;
        if calibration.finger_count != FINGERS {
            return Err(unit_error(format!(
                "calibration {}: finger_count = {}, this unit has {FINGERS} fingers",
                path.display(),
                calibration.finger_count
            )));
        }
        for (i, finger) in parameters.fingers.iter().enumerate() {
            calibration
                .override_value(&format!("transmission[{}]", i + 1), finger.transmission)
                .map_err(|error| unit_error(format!("D[{}]: {error}", i + 1)))?;
        }
        apply_overrides(&mut calibration, values.text(self.calibration_overrides))?;
        Ok(calibration)
    }
}

impl Unit for SoftFingerHandHIL {
    type Configuration = ();
    type Variables = HilVariables;
    type Model = HilModel;
    type Data = HilData;

    fn declare(_: &()) -> (Declaration, HilVariables) {
        let defaults = Parameters::paper_case_a();
        let mut builder = Builder::default();
        let plant = PlantParameters::declare(&mut builder, &defaults);
        let period = builder
            .real("T_c", "s")
            .describe(
                "Board control period: the fixed communication step; the board must report it \
                 at handshake",
            )
            .parameter(defaults.controller.period);
        let device = builder
            .text("device")
            .describe(
                "The hand's link and protocol: the board protocol on serial:PATH[?baud=N] (e.g. \
                 serial:/dev/ttyACM0?baud=1000000) or udp:HOST:PORT; Dynamixel Protocol 2.0 \
                 servos on dynamixel:PATH[?baud=N&ids=1,2]; CiA 402 drives through an SLCAN \
                 adapter on canopen-slcan:PATH[?bitrate=N&nodes=1,2] or on a SocketCAN \
                 interface on canopen-socketcan:IFACE[?nodes=1,2] (ids and nodes in finger \
                 order; docs/hil-drives.md)",
            )
            .parameter("udp:127.0.0.1:7000");
        let realtime = builder
            .boolean("realtime")
            .describe(
                "Pace each fmi2DoStep to the wall clock on absolute deadlines k T_c \
                 (clock_nanosleep), with SCHED_FIFO and mlockall when permitted; false steps as \
                 fast as the master calls (the emulator's lockstep mode)",
            )
            .parameter(true);
        let realtime_priority = builder
            .integer("realtime_priority")
            .describe(
                "SCHED_FIFO priority of the stepping thread in real-time mode (1 lowest, 99 \
                 highest; the watchdog thread runs one above it); 0 keeps SCHED_OTHER",
            )
            .range(0, 99)
            .parameter(10);
        let late_tolerance = builder
            .real("late_tolerance", "s")
            .describe(
                "How late a step's state frame may arrive after its period ended before it is a \
                 deadline overrun (fault 8); a later one within it counts in hil_late_steps. The \
                 default, 10 ms, is above the worst lateness measured on a loaded 2-core host \
                 (docs/hil-protocol.md) and half the default watchdog; real-time mode only",
            )
            .parameter(0.01);
        let watchdog_periods = builder
            .integer("watchdog_periods")
            .describe(
                "Safe stop when no fmi2DoStep arrives within this many periods (host watchdog; \
                 the board's is one period longer); also bounds every call's wait on the board",
            )
            .range(2, 1_000_000)
            .parameter(10);
        let invalid_frame_limit = builder
            .integer("invalid_frame_limit")
            .describe(
                "Consecutive invalid state frames (CRC, framing, length) counted as late steps; \
                 one more is fault 4",
            )
            .range(0, 1000)
            .parameter(1);
        let telemetry_file = builder
            .text("telemetry_file")
            .describe(
                "CSV file of every frame sent and received with host and board times \
                 (docs/hil-protocol.md, Telemetry); empty for none",
            )
            .parameter("");
        let calibration_file = builder
            .text("calibration_file")
            .describe(
                "Calibration TOML of the hand; empty for the FMU's shipped one of the device's \
                 backend: resources/softfinger-hand.toml (board), xm430-w350-pair.toml \
                 (dynamixel), cia402-pair.toml (canopen-slcan, canopen-socketcan)",
            )
            .parameter("");
        let calibration_overrides = builder
            .text("calibration_overrides")
            .describe(
                "Calibration values to override, key=value separated by ';' with the \
                 calibration's keys (torque_constant[2]=0.0255; zero_position[1]=-0.0401); D[i] \
                 is the transmission",
            )
            .parameter("");
        let torque = declare_torques(&mut builder);
        let outputs = HandOutputs::declare(&mut builder);
        let round_trip = builder
            .real("hil_round_trip", "s")
            .describe("Time from writing the latest command frame to decoding its state frame")
            .output();
        let wake_up = builder
            .real("hil_wake_up", "s")
            .describe(
                "How late the latest step woke after its absolute deadline (real time; 0 \
                 otherwise)",
            )
            .output();
        let late_steps = builder
            .integer("hil_late_steps")
            .describe(
                "Steps whose state frame came after their period ended (real time) or was \
                 invalid within invalid_frame_limit",
            )
            .output();
        let fault = builder
            .integer("hil_fault")
            .describe(
                "Latched fault: 0 none, 1 transport, 2 link closed, 3 reply timeout, 4 invalid \
                 frames, 5 board fault, 6 emergency stop, 7 watchdog, 8 deadline overrun, 9 \
                 invalid input, 10 telemetry, 11 handshake, 12 session refused, 13 board locked \
                 (docs/hil-protocol.md)",
            )
            .output();
        let variables = HilVariables {
            plant,
            period,
            device,
            realtime,
            realtime_priority,
            late_tolerance,
            watchdog_periods,
            invalid_frame_limit,
            telemetry_file,
            calibration_file,
            calibration_overrides,
            torque,
            outputs,
            round_trip,
            wake_up,
            late_steps,
            fault,
        };
        let declaration = builder
            .finish(
                "SoftFingerHandHIL",
                "The real two-finger hand (hardware in the loop) through its I/O board, \
                 Dynamixel servos or CiA 402 drives: a drop-in replacement of SoftFingerHand, \
                 with the object's motion estimated from the finger positions and the pad \
                 forces, or without pads by an observer from the motor torques",
                "B.-H. Kim, Motion Analysis of Soft-Fingertip Manipulation Tasks: Sec. 4.2, \
                 Fig. 12 (experimental hand); eqs. (2), (3), (35) for the estimate",
            )
            .with_capabilities(Capabilities {
                variable_step_size: false,
                once_per_process: true,
                fmu_state: false,
                directional_derivatives: false,
            })
            .with_resource(CALIBRATION_RESOURCE, SHIPPED_CALIBRATION)
            .with_resource(DYNAMIXEL_CALIBRATION_RESOURCE, XM430_CALIBRATION)
            .with_resource(CANOPEN_CALIBRATION_RESOURCE, CIA402_CALIBRATION);
        (declaration, variables)
    }

    fn build(
        variables: &HilVariables,
        values: &Values,
        environment: &Environment,
    ) -> Result<HilModel, BuildError> {
        let mut parameters = Parameters::paper_case_a();
        variables.plant.apply(values, &mut parameters);
        parameters.validate()?;
        let period_seconds = values.real(variables.period);
        let late_tolerance = values.real(variables.late_tolerance);
        if !(period_seconds > 0.0 && (period_seconds * 1e6).fract().abs() < 1e-6) {
            return Err(unit_error(format!(
                "T_c = {period_seconds} s: must be > 0 and a whole number of microseconds"
            )));
        }
        if late_tolerance < 0.0 {
            return Err(unit_error(format!(
                "late_tolerance = {late_tolerance} s: must be >= 0 s"
            )));
        }
        let device_text = values.text(variables.device);
        let device =
            Device::parse(device_text).map_err(|error| unit_error(format!("device: {error}")))?;
        let calibration = variables.calibration(values, &parameters, &device, environment)?;
        let period = Duration::from_micros((period_seconds * 1e6).round() as u64);
        let watchdog_periods = values.integer(variables.watchdog_periods).max(2) as u32;
        let watchdog = period * watchdog_periods;
        // Every call waits at most the watchdog timeout plus one period: a step sleeps at most
        // one period until its deadline, then writes within one period and waits for the
        // answer for the rest of the watchdog timeout.
        let config = DriverConfig {
            period,
            reply_timeout: (watchdog - period).max(period),
            handshake_timeout: watchdog,
            write_timeout: period,
            board_watchdog: watchdog + period,
        };
        let priority = values.integer(variables.realtime_priority);
        // Before the link opens: nothing of the set-up may run while the hand is driven.
        let mut pacing = values
            .boolean(variables.realtime)
            .then(|| Pacing::enter(period, priority, environment.warn));
        let telemetry_path = values.text(variables.telemetry_file);
        let telemetry = if telemetry_path.is_empty() {
            None
        } else {
            Some(
                Telemetry::create(
                    std::path::Path::new(telemetry_path),
                    FINGERS,
                    Instant::now(),
                )
                .map_err(|error| {
                    unit_error(format!(
                        "hil fault {} ({:?}): telemetry_file {telemetry_path:?}: {error}",
                        FaultCause::Telemetry.code(),
                        FaultCause::Telemetry
                    ))
                })?,
            )
        };
        let estimator = Estimator::new(&parameters, &calibration, period_seconds)
            .map_err(|error| unit_error(error.to_string()))?;
        let driver = connect(&device, calibration, config, telemetry).map_err(|error| {
            let cause = FaultCause::of(&error);
            unit_error(format!(
                "hil fault {} ({cause:?}): {error}; the motors were not enabled",
                cause.code()
            ))
        })?;
        let policy = FailSafePolicy {
            invalid_frame_limit: values.integer(variables.invalid_frame_limit).max(0) as u32,
            watchdog_periods,
        };
        let hand = FailSafeHand::new(driver, policy, period)
            .map_err(|error| unit_error(format!("cannot start the watchdog thread: {error}")))?;
        if let Some(pacing) = &mut pacing {
            let watchdog = hand.watchdog().map(|watchdog| watchdog.thread_id());
            pacing.add_watchdog(priority, watchdog, environment.warn, environment.note);
        }
        let mut session = Session::open(hand, pacing, environment.warn);
        // On an error the session goes with it: the safe stop was sent, and dropping sends it
        // again before anything else.
        let (reading, invalid) = session
            .read_initial()
            .map_err(|fault| unit_error(format!("reading the initial state: {fault}")))?;
        let estimate = estimator
            .first(&reading)
            .map_err(|error| unit_error(format!("the initial reading: {error}")))?;
        let initial = HilData {
            estimate,
            late_steps: invalid as i32,
            ..HilData::default()
        };
        (environment.note)(&format!(
            "connected to {device_text}: {}, watchdog {watchdog:?}",
            session.hand().driver().describe()
        ));
        Ok(HilModel {
            session: Mutex::new(session),
            initial,
            estimator,
            period: period_seconds,
            late_tolerance: (late_tolerance * 1e9).round() as i128,
        })
    }

    fn initial_data(model: &HilModel) -> HilData {
        model.initial.clone()
    }

    fn evaluate(model: &ModelContext<Self>, data: &mut DataContext<Self>) {
        let ModelContext { variables, model } = *model;
        let DataContext { data, values, .. } = data;
        let outputs = &variables.outputs;
        let estimator = &model.estimator;
        let estimate = &data.estimate;
        values.set_real(outputs.object_position, estimate.object_position);
        values.set_real(outputs.object_velocity, estimate.object_velocity);
        values.set_real(
            outputs.object_acceleration,
            estimator.object_acceleration(estimate),
        );
        for i in 0..FINGERS {
            values.set_real(outputs.finger_position[i], estimate.finger_position[i]);
            values.set_real(outputs.angle[i], estimator.joint_angle(estimate, i));
            values.set_real(
                outputs.angular_velocity[i],
                estimator.joint_velocity(estimate, i),
            );
            values.set_real(outputs.deformation[i], estimator.deformation(estimate, i));
            values.set_real(outputs.contact_force[i], estimate.contact_force[i]);
            values.set_boolean(outputs.contact[i], estimate.contact[i]);
        }
        values.set_real(variables.round_trip, estimate.round_trip);
        values.set_real(variables.wake_up, data.wake_up);
        values.set_integer(variables.late_steps, data.late_steps);
        values.set_integer(variables.fault, data.fault);
    }

    fn step(
        model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        step: f64,
    ) -> Result<StepOutcome, String> {
        let ModelContext { variables, model } = *model;
        let DataContext { data, values, .. } = data;
        let mut session = lock(&model.session);
        if (step - model.period).abs() > 1e-9 * model.period {
            let message = format!(
                "communicationStepSize {step} s is not the board period T_c = {} s: this unit \
                 advances the real hand by exactly one period per fmi2DoStep \
                 (canHandleVariableCommunicationStepSize=\"false\")",
                model.period
            );
            let fault = session.fail(FaultCause::InvalidInput, message);
            data.fault = fault.cause.code();
            return Err(fault.to_string());
        }
        let torques: [f64; FINGERS] = std::array::from_fn(|i| values.real(variables.torque[i]));
        let paced = session.step(&torques);
        if let Some(wake_up) = paced.wake_up {
            data.wake_up = wake_up;
        }
        match paced.outcome {
            Ok(Some(reading)) => {
                if let Err(error) = model.estimator.update(&mut data.estimate, &reading) {
                    let fault = session.fail(FaultCause::InvalidFrames, error.to_string());
                    data.fault = fault.cause.code();
                    return Err(fault.to_string());
                }
                if paced.lateness.is_some_and(|late| late > 0) {
                    data.late_steps += 1;
                }
            }
            Ok(None) => data.late_steps += 1,
            Err(fault) => {
                data.fault = fault.cause.code();
                return if fault.cause == FaultCause::EmergencyStop {
                    Ok(StepOutcome::Terminate(fault.to_string()))
                } else {
                    Err(fault.to_string())
                };
            }
        }
        if let Some(late) = paced.lateness.filter(|&late| late > model.late_tolerance) {
            let fault = session.fail(
                FaultCause::DeadlineOverrun,
                format!(
                    "the state frame came {:.3} ms after the period ended, more than \
                     late_tolerance = {} s",
                    late as f64 / 1e6,
                    model.late_tolerance as f64 / 1e9
                ),
            );
            data.fault = fault.cause.code();
            return Err(fault.to_string());
        }
        Ok(StepOutcome::Completed)
    }

    fn safe_state(model: &ModelContext<Self>, _reason: SafeStateReason) {
        // Best effort: a failure to send is what the board's own watchdog is for, and the
        // fault that caused an error is already in the log.
        let _ = lock(&model.model.session).safe_stop();
    }
}
