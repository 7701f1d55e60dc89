//! The general n_f-fingered soft-fingertip manipulation model of B.-H. Kim's paper, Secs. 2-3
//! (eqs. 1-34): serial-chain fingers with motors, 4-DOF soft contacts (x, y, z and the rotation
//! about the contact normal), a rigid object with a full 6-DOF pose, the object-space model of
//! eq. (20) and the controller of eq. (33) with the gamma modes of the planar core.
//!
//! Shape (as in the planar core): an immutable [`HandModel`] built and validated from a
//! [`HandDescription`] (a TOML hand file), mutable [`HandData`] and [`HandControllerData`]
//! data that every call takes the hand with, preallocated workspaces so that nothing allocates
//! inside a step. `docs/general-model.md` states the formulation and the interpretation choices.

// Index loops run over several same-sized small blocks at once (G, I*, forces); iterator
// chains over four slices would hide that.
#![allow(clippy::needless_range_loop)]

mod builders;
mod closed_loop;
mod compile;
mod constraint;
mod controller;
mod dense;
mod description;
pub mod dispatch;
mod error;
mod grasp;
mod hand;
mod hand_file;
pub mod import;
mod integrator;
mod joint;
mod kinematics;
pub mod lanes;
mod modal;
mod model_terms;
mod object;
mod plant;
mod scalar;
mod terms;

pub use closed_loop::lanes::{run_all, run_alone, run_in_lanes, LaneCount, LanedRun};
pub use closed_loop::state_vector::{LoopStateError, LoopStateLabel};
pub use closed_loop::GeneralClosedLoop;
pub use controller::{GeneralMeasurement, GeneralReference, HandControllerData};
pub use description::{
    ContactDescription, ControllerDescription, FingerDescription, FingertipDescription,
    HandDescription, JointDescription, MoveDescription, ObjectDescription, TaskDescription,
    DEFAULT_INTEGRATOR_TOLERANCE,
};
pub use error::{GeneralError, HandFileError};
pub use hand::HandModel;
pub use integrator::Integrator;
pub use joint::{JointInfo, JointKind};
pub use kinematics::FingerKinematics;
pub use model_terms::{model_terms, ModelTerms};
pub use object::{ObjectDegreeOfFreedom, ObjectPose};
pub use plant::outputs::PlantOutputs;
pub use plant::HandData;
