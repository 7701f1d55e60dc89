//! The general plant's data: its state, the terms at the state and the integrator's memory,
//! field by field with the function that computes each.

use nalgebra::DVector;

use crate::general::scalar::Masked;

use crate::general::hand::HandModel;
use crate::general::kinematics::FingerAngles;
use crate::general::terms::HandTerms;

/// Which contact set the forces at a state take.
#[derive(Clone, Copy)]
pub(crate) enum ContactSet {
    /// The set the state implies (the contact rule).
    Implied,
    /// The plant's current set, frozen.
    Frozen,
}

/// State layout: [phi (n), phi_dot (n), p_o (3), q_o (4: w, x, y, z), nu (6), psi (n_f)].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub(crate) struct Layout {
    pub(crate) joints: usize,
    pub(crate) fingers: usize,
}

impl Layout {
    /// The layout of `hand`'s plant state.
    pub(crate) fn of(hand: &HandModel) -> Layout {
        Layout {
            joints: hand.joint_count(),
            fingers: hand.finger_count(),
        }
    }
    /// Start of phi_dot.
    pub(crate) fn velocity(self) -> usize {
        self.joints
    }
    /// Start of p_o.
    pub(crate) fn position(self) -> usize {
        2 * self.joints
    }
    pub(crate) fn orientation(self) -> usize {
        2 * self.joints + 3
    }
    /// Start of nu = [v_o, omega_o].
    pub(crate) fn twist(self) -> usize {
        2 * self.joints + 7
    }
    pub(crate) fn torsion(self) -> usize {
        2 * self.joints + 13
    }
    pub(crate) fn dimension(self) -> usize {
        2 * self.joints + 13 + self.fingers
    }
}

/// The general plant's data, the mutable half of a simulation whose model is the [`HandModel`]
/// (MuJoCo's `mjData` to its `mjModel`): the state the integrator advances, the terms at that
/// state, and the integrator's memory. Every operation takes the hand it was made for.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct HandData {
    // The state.
    pub(crate) layout: Layout,
    /// [phi, phi_dot, p_o, q_o, nu, psi], see [`Layout`].
    pub(crate) state: DVector<f64>,
    /// The joint torques held (N m or N).
    pub(crate) torques: Vec<f64>,
    /// The contact set: which fingertips touch the object.
    pub(crate) closed: Vec<bool>,
    /// Simulated time (s).
    pub(crate) time: f64,
    /// Contact changes located since the start.
    pub(crate) contact_events: u64,
    // Terms at the current state.
    /// Kinematics, deformations and contact forces at `state` with the set `closed`, in every
    /// call's result: computed by `HandData::forward` (an accepted step hands over its last
    /// stage's); the generalised inverses by [`HandData::forward_control`] only.
    pub(crate) terms: HandTerms,
    // Memory.
    /// Where the joint angles' sines come from, per finger, in every configuration of the
    /// state and of the integrator's stages (see `scalar::AngleBase`).
    pub(crate) angles: Vec<FingerAngles>,
    /// The integrator's memory and scratch.
    pub(crate) stepper: Stepper,
}

/// The integrator's memory (step length, first stage) and scratch (stages and their terms).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct Stepper {
    /// The adaptive integrator's next step length (s).
    pub(crate) step_size: f64,
    /// Whether the next step starts from `k[0]`, the last accepted step's final stage (first
    /// same as last) or the continuous view's rate, evaluated with `first_stage_torques`;
    /// otherwise its first stage is evaluated from the terms at the state. (A bool, not an
    /// enum: an FMU state snapshot may differ from the unit's in numbers and bools only.)
    pub(crate) reuse_first_stage: bool,
    /// The joint torques `k[0]` was evaluated with (N m or N).
    pub(crate) first_stage_torques: Vec<f64>,
    /// The stages' scratch.
    pub(crate) stages: Stages,
}

/// The stages' scratch: the state at a stage, its terms and the stages' rates.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
#[serde(bound(
    serialize = "T: serde::Serialize, T::Mask: serde::Serialize",
    deserialize = "T: serde::Deserialize<'de>, T::Mask: serde::Deserialize<'de>"
))]
pub(crate) struct Stages<T: Masked = f64> {
    /// The state at a stage, then at the step's end.
    pub(crate) stage: DVector<T>,
    /// The terms at `stage`; handed to the plant with the stage when a step is accepted.
    pub(crate) terms: HandTerms<T>,
    /// The embedded pair's error estimate, sum e_r k_r (state units per second).
    pub(crate) estimate: DVector<T>,
    /// The stages' time derivatives.
    pub(crate) k: [DVector<T>; 7],
    /// Joint accelerations (rad/s^2 or m/s^2) of one evaluation.
    pub(crate) accelerations: Vec<T>,
    /// Active object accelerations (m/s^2 or rad/s^2) of one evaluation.
    pub(crate) object_acceleration: Vec<T>,
}
