//! The hand behind every emulator, whatever protocol it speaks: the physics core's planar plant
//! of the scenario's hand, advanced one period at a time with the joint torques the emulated
//! motors hold, and the true finger motion and contact forces the emulated sensors quantise.

use softfinger::plant::{PlantData, PlantModel};
use softfinger::ContactLaw;

use super::config::{EmulatorConfig, EmulatorError, Mode};
use crate::protocol::MAX_FINGERS;

/// What one finger truly does, before any sensor quantises it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FingerTruth {
    /// Fingertip position x_i (m).
    pub position: f64,
    /// Fingertip velocity (m/s).
    pub velocity: f64,
    /// Force of the fingertip on the object along +x (N): what a pad would read.
    pub contact_force: f64,
}

/// The emulated hand.
pub struct EmulatedHand {
    model: PlantModel,
    plant: PlantData,
    /// Joint torques applied from the next period on (N m).
    torques: [f64; MAX_FINGERS],
    /// Whether the hand has started to move: in real time the plant holds the scenario's
    /// initial grasp until the motors are first enabled (the hand is placed in its grasp for
    /// the run), so the time a host takes to connect does not matter; in lockstep it moves
    /// from the first period.
    moving: bool,
    /// The period (s).
    period: f64,
}

impl EmulatedHand {
    /// The hand of `config` at its initial grasp, torques zero.
    pub fn new(config: &EmulatorConfig) -> Result<EmulatedHand, EmulatorError> {
        let fingers = config.parameters.finger_count();
        if config.calibration.finger_count != fingers {
            return Err(EmulatorError::FingerCount {
                calibration: config.calibration.finger_count,
                hand: fingers,
            });
        }
        let period = config.period.as_secs_f64();
        let model = PlantModel::new(&config.parameters, ContactLaw::Unilateral, period)?;
        let plant = model.initial_state(&config.parameters);
        Ok(EmulatedHand {
            model,
            plant,
            torques: [0.0; MAX_FINGERS],
            moving: config.mode == Mode::Lockstep,
            period,
        })
    }

    /// Holds the initial grasp until the motors are first enabled in lockstep too: for a
    /// protocol whose initial reading with the motors off is a period of its own (a CiA 402
    /// SYNC), so that the hand starts driven, as the same-step simulated hand does.
    pub fn hold_until_enabled(&mut self) {
        self.moving = false;
    }

    /// The number of fingers.
    pub fn finger_count(&self) -> usize {
        self.model.finger_count()
    }

    /// Holds joint torque tau (N m) on `finger` from the next period on.
    pub fn set_torque(&mut self, finger: usize, torque: f64) {
        self.torques[finger] = torque;
    }

    /// One period. `enabled`: the host has the motors enabled (the hand leaves its held grasp
    /// from the first such period on); `drive`: the held torques act this period (zero torque
    /// otherwise, e.g. with a fault raised).
    pub fn advance(&mut self, enabled: bool, drive: bool) {
        self.moving |= enabled;
        if !self.moving {
            return;
        }
        for finger in 0..self.model.finger_count() {
            let torque = if drive { self.torques[finger] } else { 0.0 };
            self.model.set_torque(&mut self.plant, finger, torque);
        }
        // The period is finite and positive (checked by PlantModel::new), so this cannot fail.
        let _ = self.model.advance(&mut self.plant, self.period);
    }

    /// What `finger` truly does now.
    pub fn finger(&self, finger: usize) -> FingerTruth {
        let (position, velocity) = self.model.finger_motion(&self.plant, finger);
        FingerTruth {
            position,
            velocity,
            contact_force: self.model.contact_force(&self.plant, finger),
        }
    }
}
