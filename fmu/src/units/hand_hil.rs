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
//! This file is the unit's build and step, the mapping between its variables (declared in
//! `variables.rs`) and the session;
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
use softfinger_hil::{connect, Device, DriverConfig, FailSafeHand, FailSafePolicy, FaultCause};

use crate::declaration::{Builder, Capabilities, Declaration, Values, FINGERS};
use crate::unit::{
    BuildError, DataContext, Environment, ModelContext, SafeStateReason, StepOutcome, Unit,
};

mod variables;

use variables::{unit_error, Diagnostics};
pub use variables::{
    HilVariables, CALIBRATION_RESOURCE, CANOPEN_CALIBRATION_RESOURCE,
    DYNAMIXEL_CALIBRATION_RESOURCE,
};

// The estimate is of the hand this unit declares.
const _: () = assert!(softfinger_hil::estimate::FINGERS == FINGERS);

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

/// Puts out `data`'s diagnostics and the latest exchange's round trip (s).
fn write_diagnostics(
    diagnostics: &Diagnostics,
    data: &HilData,
    round_trip: f64,
    values: &mut Values,
) {
    values.set_real(diagnostics.round_trip, round_trip);
    values.set_real(diagnostics.wake_up, data.wake_up);
    values.set_integer(diagnostics.late_steps, data.late_steps);
    values.set_integer(diagnostics.fault, data.fault);
}

/// The session's timing, checked.
struct Timing {
    /// T_c (s).
    period_seconds: f64,
    /// T_c, a whole number of microseconds.
    period: Duration,
    /// late_tolerance (s).
    late_tolerance: f64,
    /// The host watchdog's periods, at least 2.
    watchdog_periods: u32,
}

impl Timing {
    fn read(variables: &HilVariables, values: &Values) -> Result<Timing, BuildError> {
        let period_seconds = values.real(variables.session.period);
        let late_tolerance = values.real(variables.session.late_tolerance);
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
        Ok(Timing {
            period_seconds,
            period: Duration::from_micros((period_seconds * 1e6).round() as u64),
            late_tolerance,
            watchdog_periods: values.integer(variables.session.watchdog_periods).max(2) as u32,
        })
    }

    /// The host watchdog's timeout.
    fn watchdog(&self) -> Duration {
        self.period * self.watchdog_periods
    }

    /// Every call waits at most the watchdog timeout plus one period: a step sleeps at most one
    /// period until its deadline, then writes within one period and waits for the answer for
    /// the rest of the watchdog timeout.
    fn driver_config(&self) -> DriverConfig {
        let (period, watchdog) = (self.period, self.watchdog());
        DriverConfig {
            period,
            reply_timeout: (watchdog - period).max(period),
            handshake_timeout: watchdog,
            write_timeout: period,
            board_watchdog: watchdog + period,
        }
    }
}

/// The telemetry record at `path`, none for an empty path.
fn open_telemetry(path: &str) -> Result<Option<Telemetry>, BuildError> {
    if path.is_empty() {
        return Ok(None);
    }
    Telemetry::create(std::path::Path::new(path), FINGERS, Instant::now())
        .map(Some)
        .map_err(|error| {
            unit_error(format!(
                "hil fault {} ({:?}): telemetry_file {path:?}: {error}",
                FaultCause::Telemetry.code(),
                FaultCause::Telemetry
            ))
        })
}

/// The outputs of the session's initial reading. On an error the session goes with the model:
/// the safe stop was sent, and dropping sends it again before anything else.
fn read_initial(session: &mut Session, estimator: &Estimator) -> Result<HilData, BuildError> {
    let (reading, invalid) = session
        .read_initial()
        .map_err(|fault| unit_error(format!("reading the initial state: {fault}")))?;
    let estimate = estimator
        .first(&reading)
        .map_err(|error| unit_error(format!("the initial reading: {error}")))?;
    Ok(HilData {
        estimate,
        late_steps: invalid as i32,
        ..HilData::default()
    })
}

impl Unit for SoftFingerHandHIL {
    type Configuration = ();
    type Variables = HilVariables;
    type Model = HilModel;
    type Data = HilData;

    fn declare(_: &()) -> (Declaration, HilVariables) {
        let mut builder = Builder::default();
        let variables = HilVariables::declare(&mut builder);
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
        let timing = Timing::read(variables, values)?;
        let device_text = values.text(variables.session.device);
        let device =
            Device::parse(device_text).map_err(|error| unit_error(format!("device: {error}")))?;
        let calibration = variables
            .calibration
            .load(values, &parameters, &device, environment)?;
        let priority = values.integer(variables.session.realtime_priority);
        // Before the link opens: nothing of the set-up may run while the hand is driven.
        let mut pacing = values
            .boolean(variables.session.realtime)
            .then(|| Pacing::enter(timing.period, priority, environment.warn));
        let telemetry = open_telemetry(values.text(variables.session.telemetry_file))?;
        let estimator = Estimator::new(&parameters, &calibration, timing.period_seconds)
            .map_err(|error| unit_error(error.to_string()))?;
        let driver =
            connect(&device, calibration, timing.driver_config(), telemetry).map_err(|error| {
                let cause = FaultCause::of(&error);
                unit_error(format!(
                    "hil fault {} ({cause:?}): {error}; the motors were not enabled",
                    cause.code()
                ))
            })?;
        let policy = FailSafePolicy {
            invalid_frame_limit: values.integer(variables.session.invalid_frame_limit).max(0)
                as u32,
            watchdog_periods: timing.watchdog_periods,
        };
        let hand = FailSafeHand::new(driver, policy, timing.period)
            .map_err(|error| unit_error(format!("cannot start the watchdog thread: {error}")))?;
        if let Some(pacing) = &mut pacing {
            let watchdog = hand.watchdog().map(|watchdog| watchdog.thread_id());
            pacing.add_watchdog(priority, watchdog, environment.warn, environment.note);
        }
        let mut session = Session::open(hand, pacing, environment.warn);
        let initial = read_initial(&mut session, &estimator)?;
        (environment.note)(&format!(
            "connected to {device_text}: {}, watchdog {:?}",
            session.hand().driver().describe(),
            timing.watchdog()
        ));
        Ok(HilModel {
            session: Mutex::new(session),
            initial,
            estimator,
            period: timing.period_seconds,
            late_tolerance: (timing.late_tolerance * 1e9).round() as i128,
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
        write_diagnostics(&variables.diagnostics, data, estimate.round_trip, values);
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
