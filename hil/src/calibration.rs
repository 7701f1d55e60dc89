//! Hand calibration: encoder resolution, motor torque constants, transmissions, current limits,
//! tactile scales and axis signs, read from TOML (`calibration/softfinger-hand.toml`), every value
//! overridable by name, and the conversions between SI quantities and board units.

use std::f64::consts::TAU;
use std::path::Path;

use serde::Deserialize;

use crate::protocol::MAX_FINGERS;

/// The calibration shipped with the crate (and in the FMU's resources/).
pub const SHIPPED_CALIBRATION: &str = include_str!("../calibration/softfinger-hand.toml");

/// A calibration that cannot be read or used.
#[derive(Debug, thiserror::Error)]
pub enum CalibrationError {
    /// The file cannot be read.
    #[error("cannot read calibration {path}: {source}")]
    Read {
        /// The calibration file.
        path: String,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The file is not TOML of the calibration's keys and types.
    #[error("calibration {path}: {source}")]
    Syntax {
        /// The calibration file.
        path: String,
        /// The underlying error.
        source: Box<toml::de::Error>,
    },
    /// A value is not usable (the message names it).
    #[error("calibration: {0}")]
    Invalid(String),
    /// An override names a key the calibration does not have.
    #[error("calibration has no key {0:?}")]
    UnknownKey(String),
}

/// The calibration of a hand; per-finger lists are indexed by finger, 0 first.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Calibration {
    /// Number of fingers.
    pub finger_count: usize,
    /// Encoder counts per motor revolution, after quadrature decoding.
    pub counts_per_revolution: u32,
    /// Motor torque constant per finger (N m/A).
    pub torque_constant: Vec<f64>,
    /// Transmission D_i, x_i = D_i phi_i (m/rad).
    pub transmission: Vec<f64>,
    /// Host-side motor current limit per finger (A).
    pub current_limit: Vec<f64>,
    /// Tactile normal force per count (N).
    pub tactile_force_scale: f64,
    /// Tactile contact centroid per count (m).
    pub tactile_centroid_scale: f64,
    /// +1 when positive current drives x_i towards +x and the counts rise with x_i, else -1.
    pub axis_sign: Vec<f64>,
    /// Sign along +x of the force on the object that a positive pad reading means.
    pub tactile_sign: Vec<f64>,
    /// Fingertip position x_i at encoder count 0 (m).
    pub zero_position: Vec<f64>,
    /// The board serial number required at handshake; None accepts any board.
    #[serde(default)]
    pub board_id: Option<u32>,
}

/// A motor current command after conversion and clamping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurrentCommand {
    /// The current sent (A).
    pub current: f64,
    /// Whether the torque asked for more than the limit.
    pub clamped: bool,
}

impl Calibration {
    /// The shipped calibration of the paper's hand.
    pub fn shipped() -> Result<Calibration, CalibrationError> {
        Calibration::parse(SHIPPED_CALIBRATION, "shipped calibration")
    }

    /// Reads and validates a calibration file.
    pub fn load(path: &Path) -> Result<Calibration, CalibrationError> {
        let text = std::fs::read_to_string(path).map_err(|source| CalibrationError::Read {
            path: path.display().to_string(),
            source,
        })?;
        Calibration::parse(&text, &path.display().to_string())
    }

    /// Parses and validates calibration text; `origin` names it in messages.
    pub fn parse(text: &str, origin: &str) -> Result<Calibration, CalibrationError> {
        let calibration: Calibration =
            toml::from_str(text).map_err(|source| CalibrationError::Syntax {
                path: origin.to_owned(),
                source: Box::new(source),
            })?;
        calibration.validate()?;
        Ok(calibration)
    }

    /// Checks list lengths, signs and that every scale is finite and positive.
    pub fn validate(&self) -> Result<(), CalibrationError> {
        let count = self.finger_count;
        if !(1..=MAX_FINGERS).contains(&count) {
            return Err(CalibrationError::Invalid(format!(
                "finger_count = {count}: the protocol carries 1 to {MAX_FINGERS} fingers"
            )));
        }
        if self.counts_per_revolution == 0 {
            return Err(CalibrationError::Invalid(
                "counts_per_revolution = 0: must be > 0".into(),
            ));
        }
        for (key, value) in [
            ("tactile_force_scale", self.tactile_force_scale),
            ("tactile_centroid_scale", self.tactile_centroid_scale),
        ] {
            ensure_positive(key, value)?;
        }
        for (key, list) in self.lists() {
            if list.len() != count {
                return Err(CalibrationError::Invalid(format!(
                    "{key} has {} entries for finger_count = {count}",
                    list.len()
                )));
            }
            for (index, &value) in list.iter().enumerate() {
                let name = format!("{key}[{}]", index + 1);
                match key {
                    "axis_sign" | "tactile_sign" if value != 1.0 && value != -1.0 => {
                        return Err(CalibrationError::Invalid(format!(
                            "{name} = {value}: must be 1 or -1"
                        )));
                    }
                    "zero_position" if !value.is_finite() => {
                        return Err(CalibrationError::Invalid(format!(
                            "{name} = {value}: must be finite"
                        )));
                    }
                    "torque_constant" | "transmission" | "current_limit" => {
                        ensure_positive(&name, value)?
                    }
                    _ => {}
                }
            }
        }
        Ok(())
    }

    /// The per-finger lists by key.
    fn lists(&self) -> [(&'static str, &Vec<f64>); 6] {
        [
            ("torque_constant", &self.torque_constant),
            ("transmission", &self.transmission),
            ("current_limit", &self.current_limit),
            ("axis_sign", &self.axis_sign),
            ("tactile_sign", &self.tactile_sign),
            ("zero_position", &self.zero_position),
        ]
    }

    /// Overrides one value by its key, per-finger keys with a 1-based index as in
    /// `torque_constant[2]`, then validates the result (the calibration is unchanged on error).
    pub fn override_value(&mut self, key: &str, value: f64) -> Result<(), CalibrationError> {
        let mut changed = self.clone();
        let unknown = || CalibrationError::UnknownKey(key.to_owned());
        let integer = |value: f64| {
            if value.fract() == 0.0 && value >= 0.0 && value <= f64::from(u32::MAX) {
                Ok(value as u32)
            } else {
                Err(CalibrationError::Invalid(format!(
                    "{key} = {value}: must be a whole number"
                )))
            }
        };
        match key {
            "counts_per_revolution" => changed.counts_per_revolution = integer(value)?,
            "board_id" => changed.board_id = Some(integer(value)?),
            "tactile_force_scale" => changed.tactile_force_scale = value,
            "tactile_centroid_scale" => changed.tactile_centroid_scale = value,
            _ => {
                let (name, index) = key
                    .strip_suffix(']')
                    .and_then(|rest| rest.split_once('['))
                    .ok_or_else(unknown)?;
                let index: usize = index.parse().map_err(|_| unknown())?;
                let list = match name {
                    "torque_constant" => &mut changed.torque_constant,
                    "transmission" => &mut changed.transmission,
                    "current_limit" => &mut changed.current_limit,
                    "axis_sign" => &mut changed.axis_sign,
                    "tactile_sign" => &mut changed.tactile_sign,
                    "zero_position" => &mut changed.zero_position,
                    _ => return Err(unknown()),
                };
                let entry = index
                    .checked_sub(1)
                    .and_then(|position| list.get_mut(position))
                    .ok_or_else(|| {
                        CalibrationError::Invalid(format!(
                            "{key}: index out of 1..={}",
                            self.finger_count
                        ))
                    })?;
                *entry = value;
            }
        }
        changed.validate()?;
        *self = changed;
        Ok(())
    }

    /// Fingertip travel per encoder count, D_i 2 pi / counts per revolution (m).
    pub fn metres_per_count(&self, finger: usize) -> f64 {
        self.transmission[finger] * TAU / f64::from(self.counts_per_revolution)
    }

    /// Fingertip position x_i (m) from the encoder counts.
    pub fn finger_position(&self, finger: usize, counts: i32) -> f64 {
        self.zero_position[finger]
            + self.axis_sign[finger] * f64::from(counts) * self.metres_per_count(finger)
    }

    /// Encoder counts of fingertip position x_i (m), rounded and saturated to i32.
    pub fn encoder_counts(&self, finger: usize, position: f64) -> i32 {
        let counts = self.axis_sign[finger] * (position - self.zero_position[finger])
            / self.metres_per_count(finger);
        counts.round() as i32
    }

    /// Force of the fingertip on the object along +x (N) from the pad's counts.
    pub fn tactile_force(&self, finger: usize, counts: u16) -> f64 {
        self.tactile_sign[finger] * f64::from(counts) * self.tactile_force_scale
    }

    /// Pad counts of a force on the object along +x (N): rounded, pulling reads 0, saturated.
    pub fn tactile_counts(&self, finger: usize, force: f64) -> u16 {
        (self.tactile_sign[finger] * force / self.tactile_force_scale)
            .round()
            .clamp(0.0, f64::from(u16::MAX)) as u16
    }

    /// Contact centroid coordinate (m) from counts.
    pub fn centroid(&self, counts: i16) -> f64 {
        f64::from(counts) * self.tactile_centroid_scale
    }

    /// Motor current for joint torque tau_i (N m), clamped to the smaller of this calibration's
    /// limit and `board_limit` (A). A non-finite torque gives None.
    pub fn current_for_torque(
        &self,
        finger: usize,
        torque: f64,
        board_limit: f64,
    ) -> Option<CurrentCommand> {
        if !torque.is_finite() {
            return None;
        }
        let limit = self.current_limit[finger].min(board_limit);
        let current = self.axis_sign[finger] * torque / self.torque_constant[finger];
        Some(CurrentCommand {
            current: current.clamp(-limit, limit),
            clamped: current.abs() > limit,
        })
    }

    /// Joint torque tau_i (N m) that motor current `current` (A) produces.
    pub fn torque_for_current(&self, finger: usize, current: f64) -> f64 {
        self.axis_sign[finger] * self.torque_constant[finger] * current
    }
}

fn ensure_positive(name: &str, value: f64) -> Result<(), CalibrationError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(CalibrationError::Invalid(format!(
            "{name} = {value}: must be finite and > 0"
        )))
    }
}
