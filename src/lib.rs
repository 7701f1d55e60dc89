//! Physics core of the soft-fingertip manipulation system of B.-H. Kim, "Motion Analysis of
//! Soft-Fingertip Manipulation Tasks": the planar two-finger hand of Sec. 4.1 (any number of
//! fingers up to [`parameters::MAX_PLANAR_FINGERS`]), its soft fingertips and object, the
//! sampled dynamic manipulation controller of eq. (33) with its gamma modes, the trapezoidal
//! task planner, scenario files, metrics and the linear analysis.
//!
//! The core knows nothing of FMI. Parameters are immutable and validated; the mutable state
//! lives in separate data structs that every call takes, and nothing allocates inside a step.
#![forbid(unsafe_code)]

pub mod analysis;
pub mod controller;
pub mod general;
pub mod hand_analysis;
pub mod hand_run;
pub mod hand_sweep;
pub mod metrics;
pub mod parameters;
pub mod plant;
pub mod scenario;
pub mod simulation;
pub mod sweep;
pub mod trajectory;
pub mod validation;

pub use parameters::{GammaMode, ParameterError, Parameters};
pub use plant::ContactLaw;
pub use scenario::{Scenario, ScenarioError};
pub use simulation::{ClosedLoop, ClosedLoopData, Sample};
