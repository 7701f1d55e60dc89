//! The closed loop of Fig. 2 for any hand: the task planner (trapezoidal moves per active
//! DOF), the sampled controller of eq. (33) and the general plant, torques held over each
//! control period.

use super::controller::{GeneralReference, HandControllerData};
use super::error::GeneralError;
use super::hand::HandModel;
use super::lanes::LaneRun;
use super::plant::HandData;

pub(super) mod lanes;
pub(super) mod state_vector;

/// Plant, controller and desired trajectory of one hand, with their buffers.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct GeneralClosedLoop {
    hand: HandModel,
    plant: HandData,
    controller: HandControllerData,
    sample_index: u64,
    desired: Vec<f64>,
    desired_velocity: Vec<f64>,
    desired_acceleration: Vec<f64>,
}

impl GeneralClosedLoop {
    /// The loop at t = 0 with the first sample taken (the torques for [0, T_c) are set).
    pub fn new(hand: &HandModel) -> Result<GeneralClosedLoop, GeneralError> {
        let m = hand.object_degrees_of_freedom().len();
        let mut closed_loop = GeneralClosedLoop {
            hand: hand.clone(),
            plant: HandData::new(hand),
            controller: HandControllerData::new(hand),
            sample_index: 0,
            desired: vec![0.0; m],
            desired_velocity: vec![0.0; m],
            desired_acceleration: vec![0.0; m],
        };
        closed_loop.take_sample()?;
        Ok(closed_loop)
    }

    /// One control period: the plant under the held torques, then the next sample.
    pub fn step(&mut self) -> Result<(), GeneralError> {
        let period = self.hand.control_period();
        self.plant
            .advance(&self.hand, self.controller.torques(), period)?;
        self.sample_after_advance()
    }

    /// The plant as the lanes advance it: the hand, the plant and the held torques. Advancing
    /// it one control period and then calling [`Self::sample_after_advance`] is [`Self::step`].
    pub(crate) fn lane_run(&mut self) -> LaneRun<'_> {
        LaneRun {
            hand: &self.hand,
            plant: &mut self.plant,
            torques: self.controller.torques(),
        }
    }

    /// The next sample, once the plant has advanced one control period.
    pub(crate) fn sample_after_advance(&mut self) -> Result<(), GeneralError> {
        self.sample_index += 1;
        self.take_sample()
    }

    /// The sample at the plant's state: the desired motion, the plant's forward pass, and the
    /// controller reading its terms.
    fn take_sample(&mut self) -> Result<(), GeneralError> {
        let time = self.time();
        for r in 0..self.desired.len() {
            let reference = self.hand.trajectory(r).evaluate(time);
            self.desired[r] = reference.position;
            self.desired_velocity[r] = reference.velocity;
            self.desired_acceleration[r] = reference.acceleration;
        }
        let reference = GeneralReference {
            position: &self.desired,
            velocity: &self.desired_velocity,
            acceleration: &self.desired_acceleration,
        };
        let pose = self.plant.object_pose();
        let twist = self.plant.object_twist();
        let terms = self.plant.forward_control(&self.hand);
        self.controller
            .compute_at(&self.hand, terms, (&pose, &twist), &reference)
    }

    /// Time of the latest sample, k T_c (s).
    pub fn time(&self) -> f64 {
        self.sample_index as f64 * self.hand.control_period()
    }

    /// The hand.
    pub fn hand(&self) -> &HandModel {
        &self.hand
    }

    /// The plant.
    pub fn plant(&self) -> &HandData {
        &self.plant
    }

    /// The controller.
    pub fn controller(&self) -> &HandControllerData {
        &self.controller
    }

    /// Desired coordinates of the active DOFs at the latest sample.
    pub fn desired(&self) -> &[f64] {
        &self.desired
    }

    /// Joint torques held from the latest sample (N m or N).
    pub fn torques(&self) -> &[f64] {
        self.controller.torques()
    }

    /// Friction margin per fingertip at the latest sample.
    pub fn friction_margins(&self) -> &[f64] {
        self.controller.friction_margins()
    }

    /// Slip-risk flag per fingertip at the latest sample.
    pub fn slip_risk(&self) -> &[bool] {
        self.controller.slip_risk()
    }
}
