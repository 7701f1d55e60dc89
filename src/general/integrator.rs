//! How the general plant integrates between control samples: the choice the hand file makes.

use serde::{Deserialize, Serialize};

/// How the general plant integrates between control samples (torques held).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Integrator {
    /// Dormand-Prince 5(4) with error control: each step's local error estimate, per state
    /// component, stays below `tolerance` (1 + |x|) in the root-mean-square over the state.
    Adaptive {
        /// Mixed absolute (SI units of each state component) and relative error bound.
        tolerance: f64,
    },
    /// Classic RK4 with this many equal substeps per control period.
    FixedSteps {
        /// Substeps per control period.
        substeps: usize,
    },
}
