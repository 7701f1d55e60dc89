//! Hand calibration: encoder resolution, motor torque constants, transmissions, current limits,
//! axis signs, the motor's inertia and friction, the tactile pads' scales (for hands that have
//! pads) and each drive backend's units, read from TOML (`calibration/softfinger-hand.toml` for
//! the board, `xm430-w350-pair.toml` for Dynamixel servos, `cia402-pair.toml` for CiA 402
//! drives), every number overridable by name, and the conversions between SI quantities and
//! the hand's units.

use std::f64::consts::TAU;
use std::path::Path;

use serde::Deserialize;

use crate::protocol::MAX_FINGERS;

/// The board's calibration shipped with the crate (and in the FMU's resources/).
pub const SHIPPED_CALIBRATION: &str = include_str!("../calibration/softfinger-hand.toml");
/// The calibration of a Dynamixel XM430-W350 pair (the `dynamixel:` backend's default).
pub const XM430_CALIBRATION: &str = include_str!("../calibration/xm430-w350-pair.toml");
/// The calibration of a CiA 402 drive pair (the `canopen-slcan:` backend's default).
pub const CIA402_CALIBRATION: &str = include_str!("../calibration/cia402-pair.toml");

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
    /// Tactile normal force per count (N); none for a hand without pads.
    #[serde(default)]
    pub tactile_force_scale: Option<f64>,
    /// Tactile contact centroid per count (m); none for a hand without pads.
    #[serde(default)]
    pub tactile_centroid_scale: Option<f64>,
    /// +1 when positive current drives x_i towards +x and the counts rise with x_i, else -1.
    pub axis_sign: Vec<f64>,
    /// Sign along +x of the force on the object that a positive pad reading means; none for a
    /// hand without pads.
    #[serde(default)]
    pub tactile_sign: Option<Vec<f64>>,
    /// Fingertip position x_i at encoder count 0 (m).
    pub zero_position: Vec<f64>,
    /// Rotor inertia I_m per finger (kg m^2), for the observer of a hand without pads (its
    /// finger inertia I* = I_m + m_i D_i^2); when not given, the observer takes the HIL unit's
    /// parameter `I_m[i]`.
    #[serde(default)]
    pub motor_inertia: Option<Vec<f64>>,
    /// Viscous friction per finger, at the motor (N m s/rad); 0 when not given.
    #[serde(default)]
    pub viscous_friction: Option<Vec<f64>>,
    /// Coulomb friction per finger, at the motor (N m); 0 when not given.
    #[serde(default)]
    pub coulomb_friction: Option<Vec<f64>>,
    /// The board serial number required at handshake; None accepts any board.
    #[serde(default)]
    pub board_id: Option<u32>,
    /// Units of Dynamixel servos (the `dynamixel:` backend needs them).
    #[serde(default)]
    pub dynamixel: Option<DynamixelCalibration>,
    /// Units of CiA 402 drives (the `canopen-slcan:` backend needs them).
    #[serde(default)]
    pub canopen: Option<CanopenCalibration>,
}

/// The `[dynamixel]` section: what the servos' control-table units are.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DynamixelCalibration {
    /// The Model Number (control table address 0) every servo must report (XM430-W350: 1020).
    pub model_number: u16,
    /// Current per unit of Goal Current and Present Current (A; XM430: 0.00269).
    pub current_unit: f64,
    /// Speed per unit of Present Velocity (rev/min; X series: 0.229).
    pub velocity_unit: f64,
}

/// The `[canopen]` section: what the CiA 402 drives' objects mean.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CanopenCalibration {
    /// The device type (object 0x1000) every drive must report; its low 16 bits are the
    /// profile (0x0192 = CiA 402).
    pub device_type: u32,
    /// Rated torque per finger, what 0x6076 holds (N m): target and actual torque are in per
    /// mille of it.
    pub rated_torque: Vec<f64>,
    /// Speed per unit of velocity actual 0x606C, as the drive is configured (rad/s at the
    /// motor).
    pub velocity_unit: f64,
}

/// The tactile pads' scales, for hands that have pads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PadScales {
    /// Normal force per count (N).
    pub force: f64,
    /// Contact centroid per count (m).
    pub centroid: f64,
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
        let pads = [
            self.tactile_force_scale.is_some(),
            self.tactile_centroid_scale.is_some(),
            self.tactile_sign.is_some(),
        ];
        if pads.contains(&true) && pads.contains(&false) {
            return Err(CalibrationError::Invalid(
                "a hand with tactile pads gives tactile_force_scale, tactile_centroid_scale and \
                 tactile_sign; a hand without gives none of them"
                    .into(),
            ));
        }
        for (key, value) in [
            ("tactile_force_scale", self.tactile_force_scale),
            ("tactile_centroid_scale", self.tactile_centroid_scale),
        ] {
            if let Some(value) = value {
                ensure_positive(key, value)?;
            }
        }
        if let Some(dynamixel) = &self.dynamixel {
            ensure_positive("dynamixel.current_unit", dynamixel.current_unit)?;
            ensure_positive("dynamixel.velocity_unit", dynamixel.velocity_unit)?;
        }
        if let Some(canopen) = &self.canopen {
            ensure_positive("canopen.velocity_unit", canopen.velocity_unit)?;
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
                    "torque_constant"
                    | "transmission"
                    | "current_limit"
                    | "canopen.rated_torque" => ensure_positive(&name, value)?,
                    "motor_inertia" | "viscous_friction" | "coulomb_friction"
                        if !(value.is_finite() && value >= 0.0) =>
                    {
                        return Err(CalibrationError::Invalid(format!(
                            "{name} = {value}: must be finite and >= 0"
                        )));
                    }
                    _ => {}
                }
            }
        }
        Ok(())
    }

    /// The per-finger lists by key, those given.
    fn lists(&self) -> impl Iterator<Item = (&'static str, &Vec<f64>)> {
        [
            ("torque_constant", Some(&self.torque_constant)),
            ("transmission", Some(&self.transmission)),
            ("current_limit", Some(&self.current_limit)),
            ("axis_sign", Some(&self.axis_sign)),
            ("tactile_sign", self.tactile_sign.as_ref()),
            ("zero_position", Some(&self.zero_position)),
            ("motor_inertia", self.motor_inertia.as_ref()),
            ("viscous_friction", self.viscous_friction.as_ref()),
            ("coulomb_friction", self.coulomb_friction.as_ref()),
            (
                "canopen.rated_torque",
                self.canopen.as_ref().map(|canopen| &canopen.rated_torque),
            ),
        ]
        .into_iter()
        .filter_map(|(key, list)| list.map(|list| (key, list)))
    }

    /// The pads' scales, when the hand has pads.
    pub fn pads(&self) -> Option<PadScales> {
        Some(PadScales {
            force: self.tactile_force_scale?,
            centroid: self.tactile_centroid_scale?,
        })
    }

    /// Fingertip speed per unit of the drive's velocity reading, D_i times the unit at the
    /// motor (m/s); none for a backend without a velocity reading (the board).
    pub fn velocity_resolution(&self, finger: usize) -> Option<f64> {
        let motor = match (&self.dynamixel, &self.canopen) {
            (Some(dynamixel), _) => dynamixel.velocity_unit * TAU / 60.0,
            (None, Some(canopen)) => canopen.velocity_unit,
            (None, None) => return None,
        };
        Some(motor * self.transmission[finger])
    }

    /// I_m of finger `finger` (kg m^2), 0 when not given (the estimate then takes the HIL
    /// unit's `I_m[i]`).
    pub fn motor_inertia(&self, finger: usize) -> f64 {
        per_finger_or_zero(&self.motor_inertia, finger)
    }

    /// Viscous friction of finger `finger` at the motor (N m s/rad), 0 when not given.
    pub fn viscous_friction(&self, finger: usize) -> f64 {
        per_finger_or_zero(&self.viscous_friction, finger)
    }

    /// Coulomb friction of finger `finger` at the motor (N m), 0 when not given.
    pub fn coulomb_friction(&self, finger: usize) -> f64 {
        per_finger_or_zero(&self.coulomb_friction, finger)
    }

    /// Overrides one value by its key, per-finger keys with a 1-based index as in
    /// `torque_constant[2]`, then validates the result (the calibration is unchanged on error).
    pub fn override_value(&mut self, key: &str, value: f64) -> Result<(), CalibrationError> {
        let mut changed = self.clone();
        let zeros = vec![0.0; self.finger_count];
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
            "tactile_force_scale" if self.tactile_force_scale.is_some() => {
                changed.tactile_force_scale = Some(value)
            }
            "tactile_centroid_scale" if self.tactile_centroid_scale.is_some() => {
                changed.tactile_centroid_scale = Some(value)
            }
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
                    "zero_position" => &mut changed.zero_position,
                    "tactile_sign" => changed.tactile_sign.as_mut().ok_or_else(unknown)?,
                    "motor_inertia" => changed.motor_inertia.get_or_insert_with(|| zeros.clone()),
                    "viscous_friction" => changed
                        .viscous_friction
                        .get_or_insert_with(|| zeros.clone()),
                    "coulomb_friction" => changed
                        .coulomb_friction
                        .get_or_insert_with(|| zeros.clone()),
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

    /// Sign along +x of what finger `finger`'s pad reads (1 for a hand without pads).
    fn tactile_sign(&self, finger: usize) -> f64 {
        self.tactile_sign
            .as_ref()
            .map_or(1.0, |signs| signs[finger])
    }

    /// Force of the fingertip on the object along +x (N) from the pad's counts; none for a hand
    /// without pads.
    pub fn tactile_force(&self, finger: usize, counts: u16) -> Option<f64> {
        let pads = self.pads()?;
        Some(self.tactile_sign(finger) * f64::from(counts) * pads.force)
    }

    /// Pad counts of a force on the object along +x (N): rounded, pulling reads 0, saturated;
    /// 0 for a hand without pads.
    pub fn tactile_counts(&self, finger: usize, force: f64) -> u16 {
        self.pads().map_or(0, |pads| {
            (self.tactile_sign(finger) * force / pads.force)
                .round()
                .clamp(0.0, f64::from(u16::MAX)) as u16
        })
    }

    /// Contact centroid coordinate (m) from counts; 0 for a hand without pads.
    pub fn centroid(&self, counts: i16) -> f64 {
        self.pads()
            .map_or(0.0, |pads| f64::from(counts) * pads.centroid)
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

fn per_finger_or_zero(list: &Option<Vec<f64>>, finger: usize) -> f64 {
    list.as_ref().map_or(0.0, |list| list[finger])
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
