//! What the driver is configured with ([`DriverConfig`]) and what one exchange brings back
//! ([`HandReading`], one [`FingerMeasurement`] per finger), in SI units.

use std::time::Duration;

use super::error::DriverError;
use crate::calibration::Calibration;
use crate::protocol::{BoardStatus, FaultFlags, MAX_FINGERS};

/// Timing of the driver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriverConfig {
    /// The control period the host runs at; the board must report the same.
    pub period: Duration,
    /// How long an exchange waits for its answer.
    pub reply_timeout: Duration,
    /// How long the handshake or start-up waits for each answer.
    pub handshake_timeout: Duration,
    /// Bound on writing one frame to the link.
    pub write_timeout: Duration,
    /// The hand's own watchdog (the board's, the servos' bus watchdog, the drives' heartbeat
    /// consumer): it stops the motors when no command arrives for this long.
    pub board_watchdog: Duration,
}

impl DriverConfig {
    /// Real-time defaults for `period`: a reply within one period, a frame written within one
    /// period, the hand's watchdog at ten periods, one second for the handshake.
    pub fn for_period(period: Duration) -> DriverConfig {
        DriverConfig {
            period,
            reply_timeout: period,
            handshake_timeout: Duration::from_secs(1),
            write_timeout: period,
            board_watchdog: period * 10,
        }
    }
}

/// What one finger measured, in SI units.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FingerMeasurement {
    /// Fingertip position x_i = D_i phi_i (m).
    pub position: f64,
    /// Fingertip velocity as the drive measures it (m/s); none when it does not.
    pub velocity: Option<f64>,
    /// Motor torque as the drive measures it (present current times the torque constant, or
    /// the drive's torque actual) (N m); none when it does not.
    pub motor_torque: Option<f64>,
    /// Force of the fingertip on the object along +x from the tactile pad (N); none for a hand
    /// without pads.
    pub tactile_force: Option<f64>,
    /// Contact centroid on the pad, along its two axes (m).
    pub contact_centroid: [f64; 2],
    /// Whether the pad reads any force.
    pub in_contact: bool,
    /// The motor current sent this period (A).
    pub current: f64,
    /// Whether the torque asked for more than the current limit.
    pub current_clamped: bool,
}

/// The outcome of one exchange.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandReading {
    /// The command's sequence number.
    pub sequence: u32,
    /// The hand's clock when the readings were sampled (s): the board's, or the host's at
    /// the answer for drives that send no time.
    pub board_time: f64,
    /// The board's fault flags at the sample (drives report faults as errors instead).
    pub fault_flags: FaultFlags,
    /// The board's status at the sample.
    pub status: BoardStatus,
    /// From writing the command to decoding its answer.
    pub round_trip: Duration,
    finger_count: usize,
    fingers: [FingerMeasurement; MAX_FINGERS],
}

impl HandReading {
    /// A reading of `fingers` (at most [`MAX_FINGERS`]; more are cut).
    pub fn new(
        sequence: u32,
        board_time: f64,
        fault_flags: FaultFlags,
        status: BoardStatus,
        round_trip: Duration,
        fingers: &[FingerMeasurement],
    ) -> HandReading {
        let finger_count = fingers.len().min(MAX_FINGERS);
        let mut all = [FingerMeasurement::default(); MAX_FINGERS];
        all[..finger_count].copy_from_slice(&fingers[..finger_count]);
        HandReading {
            sequence,
            board_time,
            fault_flags,
            status,
            round_trip,
            finger_count,
            fingers: all,
        }
    }

    /// A reading of drives that send no time and report faults as errors (servos, CiA 402
    /// drives): timed at `periods` x `period` on the hand's clock, no fault flags, `status`
    /// bits, the round trip since `sent`.
    pub fn of_drives(
        sequence: u32,
        periods: u32,
        period: Duration,
        status: u8,
        sent: std::time::Instant,
        fingers: &[FingerMeasurement],
    ) -> HandReading {
        HandReading::new(
            sequence,
            f64::from(periods) * period.as_secs_f64(),
            FaultFlags(0),
            BoardStatus(status),
            sent.elapsed(),
            fingers,
        )
    }

    /// The measurements, one per finger.
    pub fn fingers(&self) -> &[FingerMeasurement] {
        &self.fingers[..self.finger_count]
    }
}

/// The fingers of one period's command: each torque (N m, one per finger) converted to its
/// motor current through the calibration and clamped to `limit(finger)` (A), as `current` and
/// `current_clamped` of a measurement whose readings the exchange fills in. A wrong number of
/// torques or one that is not finite is an error.
pub fn commanded_fingers(
    calibration: &Calibration,
    torques: &[f64],
    limit: impl Fn(usize) -> f64,
) -> Result<[FingerMeasurement; MAX_FINGERS], DriverError> {
    let count = calibration.finger_count;
    if torques.len() != count {
        return Err(DriverError::FingerCount {
            what: "torques",
            expected: count,
            got: torques.len(),
        });
    }
    let mut fingers = [FingerMeasurement::default(); MAX_FINGERS];
    for (finger, &torque) in torques.iter().enumerate() {
        let command = calibration
            .current_for_torque(finger, torque, limit(finger))
            .ok_or(DriverError::InvalidTorque {
                finger: finger + 1,
                value: torque,
            })?;
        fingers[finger].current = command.current;
        fingers[finger].current_clamped = command.clamped;
    }
    Ok(fingers)
}
