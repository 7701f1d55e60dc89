//! `SoftFingerHandHIL`'s variables, declared in value-reference order: the plant's parameters,
//! the session's, the calibration's, the torques, `SoftFingerHand`'s outputs and the
//! diagnostics.

use softfinger::Parameters;
use softfinger_hil::{Calibration, Device};

use crate::declaration::{Boolean, Builder, Integer, PerFinger, Real, Text, Values, FINGERS};
use crate::unit::{BuildError, Environment};
use crate::units::hand::{declare_torques, HandOutputs};
use crate::units::PlantParameters;

/// The board's calibration file in the FMU's resources/ directory.
pub const CALIBRATION_RESOURCE: &str = "softfinger-hand.toml";
/// The calibration of a Dynamixel XM430-W350 pair in the FMU's resources/ directory.
pub const DYNAMIXEL_CALIBRATION_RESOURCE: &str = "xm430-w350-pair.toml";
/// The calibration of a CiA 402 drive pair in the FMU's resources/ directory.
pub const CANOPEN_CALIBRATION_RESOURCE: &str = "cia402-pair.toml";

/// The HIL unit's variables.
#[derive(Debug)]
pub struct HilVariables {
    pub(super) plant: PlantParameters,
    pub(super) session: SessionParameters,
    pub(super) calibration: CalibrationParameters,
    /// tau[i], joint torque input (N m).
    pub(super) torque: PerFinger<Real>,
    pub(super) outputs: HandOutputs,
    pub(super) diagnostics: Diagnostics,
}

/// How the unit reaches the hand and keeps its period.
#[derive(Debug)]
pub(super) struct SessionParameters {
    /// T_c, board period = the fixed communication step (s).
    pub(super) period: Real,
    pub(super) device: Text,
    pub(super) realtime: Boolean,
    pub(super) realtime_priority: Integer,
    /// late_tolerance (s).
    pub(super) late_tolerance: Real,
    pub(super) watchdog_periods: Integer,
    pub(super) invalid_frame_limit: Integer,
    pub(super) telemetry_file: Text,
}

/// Which calibration the hand is read through.
#[derive(Debug)]
pub(super) struct CalibrationParameters {
    file: Text,
    overrides: Text,
}

/// The session's health, put out every step.
#[derive(Debug)]
pub(super) struct Diagnostics {
    /// hil_round_trip (s).
    pub(super) round_trip: Real,
    /// hil_wake_up (s).
    pub(super) wake_up: Real,
    pub(super) late_steps: Integer,
    pub(super) fault: Integer,
}

impl HilVariables {
    /// Declares every variable, in the order that numbers their value references.
    pub(super) fn declare(builder: &mut Builder) -> HilVariables {
        let defaults = Parameters::paper_case_a();
        HilVariables {
            plant: PlantParameters::declare(builder, &defaults),
            session: SessionParameters::declare(builder, &defaults),
            calibration: CalibrationParameters::declare(builder),
            torque: declare_torques(builder),
            outputs: HandOutputs::declare(builder),
            diagnostics: Diagnostics::declare(builder),
        }
    }
}

impl SessionParameters {
    fn declare(builder: &mut Builder, defaults: &Parameters) -> SessionParameters {
        let (period, device) = Self::declare_link(builder, defaults);
        let (realtime, realtime_priority, late_tolerance) = Self::declare_pacing(builder);
        let (watchdog_periods, invalid_frame_limit, telemetry_file) =
            Self::declare_supervision(builder);
        SessionParameters {
            period,
            device,
            realtime,
            realtime_priority,
            late_tolerance,
            watchdog_periods,
            invalid_frame_limit,
            telemetry_file,
        }
    }

    /// The period and the device.
    fn declare_link(builder: &mut Builder, defaults: &Parameters) -> (Real, Text) {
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
        (period, device)
    }

    /// The real-time pacing of the steps.
    fn declare_pacing(builder: &mut Builder) -> (Boolean, Integer, Real) {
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
        (realtime, realtime_priority, late_tolerance)
    }

    /// The watchdog, the tolerance of bad frames and the telemetry record.
    fn declare_supervision(builder: &mut Builder) -> (Integer, Integer, Text) {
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
        (watchdog_periods, invalid_frame_limit, telemetry_file)
    }
}

impl CalibrationParameters {
    fn declare(builder: &mut Builder) -> CalibrationParameters {
        let file = builder
            .text("calibration_file")
            .describe(
                "Calibration TOML of the hand; empty for the FMU's shipped one of the device's \
             backend: resources/softfinger-hand.toml (board), xm430-w350-pair.toml \
             (dynamixel), cia402-pair.toml (canopen-slcan, canopen-socketcan)",
            )
            .parameter("");
        let overrides = builder
            .text("calibration_overrides")
            .describe(
                "Calibration values to override, key=value separated by ';' with the \
             calibration's keys (torque_constant[2]=0.0255; zero_position[1]=-0.0401); D[i] \
             is the transmission",
            )
            .parameter("");
        CalibrationParameters { file, overrides }
    }

    /// The calibration: the file (the shipped one of `device`'s backend unless one is named),
    /// D[i] as the transmission, then the overrides.
    pub(super) fn load(
        &self,
        values: &Values,
        parameters: &Parameters,
        device: &Device,
        environment: &Environment,
    ) -> Result<Calibration, BuildError> {
        let file = values.text(self.file);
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
        apply_overrides(&mut calibration, values.text(self.overrides))?;
        Ok(calibration)
    }
}

impl Diagnostics {
    fn declare(builder: &mut Builder) -> Diagnostics {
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
        Diagnostics {
            round_trip,
            wake_up,
            late_steps,
            fault,
        }
    }
}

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

/// A unit error with `message`.
pub(super) fn unit_error(message: impl Into<String>) -> BuildError {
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
