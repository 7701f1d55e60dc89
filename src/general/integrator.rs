//! How the general plant integrates between control samples: the choice the hand file makes
//! and the explicit Runge-Kutta methods behind it.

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

/// An explicit Runge-Kutta method: stages k_0..k_{s-1} with k_0 = f(x), the new state
/// x + h sum b_r k_r, and for an embedded pair the error weights of k_0..k_{s-1} and of
/// f(new state) (first same as last).
pub(crate) struct Tableau {
    pub(crate) nodes: &'static [&'static [f64]],
    pub(crate) weights: &'static [f64],
    pub(crate) error: Option<(&'static [f64], f64)>,
    pub(crate) order: f64,
}

/// Dormand and Prince (1980), RK5(4)7M.
pub(crate) const DORMAND_PRINCE: Tableau = Tableau {
    nodes: &[
        &[],
        &[1.0 / 5.0],
        &[3.0 / 40.0, 9.0 / 40.0],
        &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
        &[
            19372.0 / 6561.0,
            -25360.0 / 2187.0,
            64448.0 / 6561.0,
            -212.0 / 729.0,
        ],
        &[
            9017.0 / 3168.0,
            -355.0 / 33.0,
            46732.0 / 5247.0,
            49.0 / 176.0,
            -5103.0 / 18656.0,
        ],
    ],
    weights: &[
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
    error: Some((
        &[
            71.0 / 57600.0,
            0.0,
            -71.0 / 16695.0,
            71.0 / 1920.0,
            -17253.0 / 339200.0,
            22.0 / 525.0,
        ],
        -1.0 / 40.0,
    )),
    order: 5.0,
};

/// The classic fourth-order method.
pub(super) const CLASSIC_RK4: Tableau = Tableau {
    nodes: &[&[], &[0.5], &[0.0, 0.5], &[0.0, 0.0, 1.0]],
    weights: &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
    error: None,
    order: 4.0,
};
