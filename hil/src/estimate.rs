//! The object's motion estimated from the hand's readings. The hand measures the fingers
//! (positions, and pad forces or motor torques), not the object.
//!
//! **With tactile pads** the pads give the contact forces. From each finger that touches, the
//! deformation `d_i = f_i / K_i` (eq. 2 with B_i = 0; with damping the estimate lags by the
//! damping force) and eq. (3) give `x_o,i = x_i - Delta_i - d_i`, with `Delta_1 = -(l_1 + r_tip)`
//! and `Delta_2 = l_2 + r_tip`; `x_o` is their mean (held while no finger touches), `v_o` and the
//! finger velocities are backward differences over the board's own clock between two readings.
//!
//! **Without pads** (servos and drives measure current or torque, not the pad force) the
//! [`Observer`] carries the hand and the object through the plant's own model, driven by the
//! torques the motors applied and corrected by the measured finger positions and velocities:
//! the contact forces, contact flags, object motion and finger velocities are its estimated
//! state's. docs/hil-drives.md gives its gain and its measured error.
//!
//! Either way `a_o = (f_1 + f_2) / m_o` (eq. 35).

use std::time::Duration;

use serde::{Deserialize, Serialize};
use softfinger::plant::PlantData;
use softfinger::Parameters;

use crate::calibration::Calibration;
use crate::driver::{FingerMeasurement, HandReading};
use crate::observer::{Observer, ObserverError};

/// The fingers of the planar hand of Sec. 4.2 (finger 1 presses from the left, 2 from the right).
pub const FINGERS: usize = 2;
/// Side of each finger along x: finger 1 presses from the left, finger 2 from the right.
const SIDE: [f64; FINGERS] = [-1.0, 1.0];

/// The hand's geometry and stiffness the estimate uses, and the observer of a hand without pads.
#[derive(Clone, Debug)]
pub struct Estimator {
    /// K_i (N/m).
    stiffness: [f64; FINGERS],
    /// Delta_i, the undeformed contact offsets of eq. (3) (m).
    offset: [f64; FINGERS],
    /// D_i (m/rad).
    transmission: [f64; FINGERS],
    /// m_o (kg).
    object_mass: f64,
    /// The observer when the calibration has no pads.
    observer: Option<Observer>,
}

/// The measured and estimated state of the hand and the object, from the latest reading.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// Fingertip positions x_i as measured (m).
    pub finger_position: [f64; FINGERS],
    /// Fingertip velocities (m/s): the observer's, or backward differences with pads.
    pub finger_velocity: [f64; FINGERS],
    /// Contact forces on the object along +x (N): the pads', or the observer's.
    pub contact_force: [f64; FINGERS],
    /// Whether each finger touches the object.
    pub contact: [bool; FINGERS],
    /// Estimated object position (m).
    pub object_position: f64,
    /// Estimated object velocity (m/s).
    pub object_velocity: f64,
    /// Board clock of the latest reading (s).
    pub board_time: f64,
    /// Round trip of the latest exchange (s).
    pub round_trip: f64,
    /// The observer's state of the hand and the object (a hand without pads).
    observer: Option<PlantData>,
}

impl Estimator {
    /// The estimator of the hand in `parameters` (fingertip stiffness and radius, object half
    /// widths and mass, transmissions, finger masses, motor inertias and initial deformations)
    /// driven through `calibration` every `period` (s): with the observer when the calibration
    /// has no pads.
    pub fn new(
        parameters: &Parameters,
        calibration: &Calibration,
        period: f64,
    ) -> Result<Estimator, ObserverError> {
        let observer = match calibration.pads() {
            Some(_) => None,
            None => Some(Observer::new(parameters, calibration, period)?),
        };
        Ok(Estimator {
            stiffness: std::array::from_fn(|i| parameters.fingertips[i].normal_stiffness()),
            offset: std::array::from_fn(|i| {
                SIDE[i]
                    * (parameters.object.contacts[i].half_width + parameters.fingertips[i].radius)
            }),
            transmission: std::array::from_fn(|i| parameters.fingers[i].transmission),
            object_mass: parameters.object.mass,
            observer,
        })
    }

    /// The estimate of the first reading: nothing has moved before it as far as anyone knows
    /// (the observer starts at rest in the initial grasp of the parameters' `d0_i`).
    pub fn first(&self, reading: &HandReading) -> Result<Estimate, ObserverError> {
        let mut estimate = Estimate {
            board_time: reading.board_time,
            ..Estimate::default()
        };
        match &self.observer {
            Some(observer) => {
                let state = observer.first(reading.fingers())?;
                publish(observer, &state, &mut estimate, reading.fingers());
                estimate.observer = Some(state);
                estimate.round_trip = reading.round_trip.as_secs_f64();
            }
            None => {
                self.record(
                    &mut estimate,
                    reading.board_time,
                    reading.round_trip,
                    reading.fingers(),
                );
                estimate.finger_velocity = [0.0; FINGERS];
                estimate.object_velocity = 0.0;
            }
        }
        Ok(estimate)
    }

    /// Updates `estimate` from a reading: positions as measured, forces and the object's motion
    /// estimated (see the module documentation). A reading that is not a number is an error.
    pub fn update(
        &self,
        estimate: &mut Estimate,
        reading: &HandReading,
    ) -> Result<(), ObserverError> {
        let Some(observer) = &self.observer else {
            self.record(
                estimate,
                reading.board_time,
                reading.round_trip,
                reading.fingers(),
            );
            return Ok(());
        };
        let elapsed = reading.board_time - estimate.board_time;
        let mut state = match estimate.observer.take() {
            Some(state) => state,
            None => observer.first(reading.fingers())?,
        };
        let updated = observer.update(&mut state, elapsed.max(0.0), reading.fingers());
        if updated.is_ok() {
            publish(observer, &state, estimate, reading.fingers());
        }
        estimate.observer = Some(state);
        updated?;
        if elapsed > 0.0 {
            estimate.board_time = reading.board_time;
        }
        estimate.round_trip = reading.round_trip.as_secs_f64();
        Ok(())
    }

    /// [`Estimator::update`] of a hand with pads from the reading's parts: the board time (s),
    /// the round trip and the finger measurements.
    fn record(
        &self,
        estimate: &mut Estimate,
        board_time: f64,
        round_trip: Duration,
        fingers: &[FingerMeasurement],
    ) {
        let elapsed = board_time - estimate.board_time;
        let mut sum = 0.0;
        let mut touching = 0;
        for (i, finger) in fingers.iter().enumerate().take(FINGERS) {
            if elapsed > 0.0 {
                estimate.finger_velocity[i] = finger
                    .velocity
                    .unwrap_or((finger.position - estimate.finger_position[i]) / elapsed);
            }
            estimate.finger_position[i] = finger.position;
            let (force, contact) = match finger.tactile_force {
                Some(force) => (force, finger.in_contact),
                None => (0.0, false),
            };
            estimate.contact_force[i] = force;
            estimate.contact[i] = contact;
            if contact {
                sum += finger.position - self.offset[i] - force / self.stiffness[i];
                touching += 1;
            }
        }
        if touching > 0 {
            let position = sum / f64::from(touching);
            if elapsed > 0.0 {
                estimate.object_velocity = (position - estimate.object_position) / elapsed;
            }
            estimate.object_position = position;
        }
        if elapsed > 0.0 {
            estimate.board_time = board_time;
        }
        estimate.round_trip = round_trip.as_secs_f64();
    }

    /// a_o = (f_1 + f_2) / m_o (m/s^2), eq. (35).
    pub fn object_acceleration(&self, estimate: &Estimate) -> f64 {
        estimate.contact_force.iter().sum::<f64>() / self.object_mass
    }

    /// The joint angle phi_i = x_i / D_i of finger `i` (0-based) (rad).
    pub fn joint_angle(&self, estimate: &Estimate, i: usize) -> f64 {
        estimate.finger_position[i] / self.transmission[i]
    }

    /// The joint velocity of finger `i` (0-based) (rad/s).
    pub fn joint_velocity(&self, estimate: &Estimate, i: usize) -> f64 {
        estimate.finger_velocity[i] / self.transmission[i]
    }

    /// The deformation d_i of fingertip `i` (0-based) (m): the observer's (eq. 3), or f_i / K_i
    /// from the pad (eq. 2 with B_i = 0).
    pub fn deformation(&self, estimate: &Estimate, i: usize) -> f64 {
        match (&self.observer, &estimate.observer) {
            (Some(observer), Some(state)) => observer.plant().deformation_of(state, i).0,
            _ => estimate.contact_force[i] / self.stiffness[i],
        }
    }
}

/// The observer's state `state` into the estimate's outputs, the finger positions as `fingers`
/// measured them.
fn publish(
    observer: &Observer,
    state: &PlantData,
    estimate: &mut Estimate,
    fingers: &[FingerMeasurement],
) {
    let plant = observer.plant();
    for (i, finger) in fingers.iter().enumerate().take(FINGERS) {
        estimate.finger_position[i] = finger.position;
        estimate.finger_velocity[i] = plant.finger_motion(state, i).1;
        estimate.contact_force[i] = plant.contact_force(state, i);
        estimate.contact[i] = plant.in_contact(state, i);
    }
    (estimate.object_position, estimate.object_velocity) = plant.object_motion(state);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn finger(position: f64, tactile_force: f64) -> FingerMeasurement {
        FingerMeasurement {
            position,
            tactile_force: Some(tactile_force),
            in_contact: tactile_force > 0.0,
            ..FingerMeasurement::default()
        }
    }

    fn estimator() -> Estimator {
        Estimator::new(
            &Parameters::paper_case_a(),
            &Calibration::shipped().unwrap(),
            0.002,
        )
        .unwrap()
    }

    #[test]
    fn each_touching_finger_places_the_object_by_eq_3() {
        let parameters = Parameters::paper_case_a();
        let estimator = estimator();
        let (radius, half_width) = (
            parameters.fingertips[0].radius,
            parameters.object.contacts[0].half_width,
        );
        let stiffness = parameters.fingertips[0].normal_stiffness();
        let mut estimate = Estimate::default();
        // Only finger 1 touches: x_o = x_1 + (l_1 + r_tip) - f_1 / K_1.
        estimator.record(
            &mut estimate,
            0.002,
            Duration::from_micros(300),
            &[finger(-0.05, 2.0), finger(0.07, 0.0)],
        );
        let expected = -0.05 + half_width + radius - 2.0 / stiffness;
        assert!((estimate.object_position - expected).abs() < 1e-15);
        assert_eq!(estimate.contact, [true, false]);
        assert_eq!(estimate.round_trip, 300e-6);
        assert!((estimator.deformation(&estimate, 0) - 2.0 / stiffness).abs() < 1e-15);
        assert!(
            (estimator.object_acceleration(&estimate) - 2.0 / parameters.object.mass).abs() < 1e-12
        );
    }

    #[test]
    fn velocities_are_backward_differences_over_the_board_clock() {
        let estimator = estimator();
        let mut estimate = Estimate::default();
        estimator.record(
            &mut estimate,
            0.010,
            Duration::ZERO,
            &[finger(0.001, 1.0), finger(0.002, 1.0)],
        );
        let before = estimate.object_position;
        estimator.record(
            &mut estimate,
            0.012,
            Duration::ZERO,
            &[finger(0.003, 1.0), finger(0.004, 1.0)],
        );
        assert!((estimate.finger_velocity[0] - 1.0).abs() < 1e-9);
        assert!(
            (estimate.object_velocity - (estimate.object_position - before) / 0.002).abs() < 1e-9
        );
        // The same board time again: no new difference, the velocities are held.
        let held = estimate.clone();
        estimator.record(
            &mut estimate,
            0.012,
            Duration::ZERO,
            &[finger(0.009, 1.0), finger(0.004, 1.0)],
        );
        assert_eq!(estimate.finger_velocity, held.finger_velocity);
        assert_eq!(estimate.board_time, 0.012);
    }

    #[test]
    fn without_contact_the_object_position_is_held() {
        let estimator = estimator();
        let mut estimate = Estimate::default();
        estimator.record(
            &mut estimate,
            0.002,
            Duration::ZERO,
            &[finger(0.001, 1.0), finger(0.002, 1.0)],
        );
        let held = estimate.object_position;
        estimator.record(
            &mut estimate,
            0.004,
            Duration::ZERO,
            &[finger(-0.01, 0.0), finger(0.01, 0.0)],
        );
        assert_eq!(estimate.object_position, held);
        assert_eq!(estimate.contact, [false, false]);
        assert_eq!(estimator.object_acceleration(&estimate), 0.0);
    }
}
