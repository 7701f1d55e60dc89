//! Linear analysis of the planar closed loop: the continuous characteristic polynomial of the
//! idealised loop and the exact sampled-data poles at T_c, for each gamma mode.

use nalgebra::{Complex, DMatrix};

use crate::parameters::{GammaMode, ParameterError, Parameters};
use crate::plant::ContactLaw;
use crate::simulation::ClosedLoop;

/// The continuous-time closed loop with a continuous controller (tau_c = D f(t) cancels the
/// contact reaction, so every fingertip accelerates as commanded) and all contacts closed.
#[derive(Clone, Debug, PartialEq)]
pub struct ContinuousAnalysis {
    /// Polynomial coefficients in s, highest power first (leading 1); empty when the mode has
    /// no continuous-time counterpart.
    pub coefficients: Vec<f64>,
    /// Its roots (1/s).
    pub roots: Vec<Complex<f64>>,
    /// What the polynomial describes.
    pub note: &'static str,
}

/// The sampled-data closed loop: plant discretised exactly with zero-order hold at T_c,
/// controller sampled, contacts bilateral (the linear regime of a kept grasp).
#[derive(Clone, Debug, PartialEq)]
pub struct SampledAnalysis {
    /// Eigenvalues of the one-period map, largest modulus first.
    pub poles: Vec<Complex<f64>>,
    /// Largest pole modulus.
    pub spectral_radius: f64,
    /// ln(spectral radius) / T_c (1/s): > 0 grows, < 0 decays.
    pub growth_rate: f64,
}

/// Sums of the normal stiffness (N/m) and damping (N s/m) over the fingertips.
fn contact_sums(parameters: &Parameters) -> (f64, f64) {
    parameters
        .fingertips
        .iter()
        .fold((0.0, 0.0), |(k, b), tip| {
            (k + tip.normal_stiffness(), b + tip.normal_damping())
        })
}

/// Roots of a monic polynomial (highest power first) as eigenvalues of its companion matrix.
pub fn polynomial_roots(coefficients: &[f64]) -> Vec<Complex<f64>> {
    let degree = coefficients.len().saturating_sub(1);
    if degree == 0 {
        return Vec::new();
    }
    let mut companion = DMatrix::zeros(degree, degree);
    for (column, coefficient) in coefficients[1..].iter().enumerate() {
        companion[(0, column)] = -coefficient / coefficients[0];
    }
    for row in 1..degree {
        companion[(row, row - 1)] = 1.0;
    }
    sorted_by_modulus(companion.complex_eigenvalues().iter().copied().collect())
}

fn sorted_by_modulus(mut values: Vec<Complex<f64>>) -> Vec<Complex<f64>> {
    values.sort_by(|a, b| b.norm().total_cmp(&a.norm()).then(b.im.total_cmp(&a.im)));
    values
}

/// The continuous characteristic polynomial for `mode`. With w^2 = sum K / m_o and
/// b = sum B / m_o, the uncompensated loop is
/// s^4 + b s^3 + (w^2 + b Kv) s^2 + (w^2 Kv + b Kp) s + w^2 Kp; the ideal model compensation
/// enforces x_o'' = a and leaves s^2 + Kv s + Kp; the planned feed-forward leaves the poles of
/// the uncompensated loop; the delayed reading has no continuous counterpart (the literal
/// compensation with the actual d'' cancels the input).
pub fn continuous(parameters: &Parameters, mode: GammaMode) -> ContinuousAnalysis {
    let (stiffness_sum, damping_sum) = contact_sums(parameters);
    let mass = parameters.object.mass;
    let (w2, b) = (stiffness_sum / mass, damping_sum / mass);
    let (kp, kv) = (
        parameters.controller.position_gain,
        parameters.controller.velocity_gain,
    );
    let (coefficients, note) = match mode {
        GammaMode::None | GammaMode::Planned => (
            vec![1.0, b, w2 + b * kv, w2 * kv + b * kp, w2 * kp],
            "fingertips accelerate as commanded, object on the soft contacts",
        ),
        GammaMode::Model => (
            vec![1.0, kv, kp],
            "contact constraint enforced exactly: x_o'' = a",
        ),
        GammaMode::Delayed => (
            Vec::new(),
            "none: compensating with the actual d'' is singular in continuous time",
        ),
    };
    ContinuousAnalysis {
        roots: polynomial_roots(&coefficients),
        coefficients,
        note,
    }
}

/// The one-period map of the sampled closed loop for `mode` (bilateral contacts, constant
/// reference), as a matrix on [x_f, v_f, x_o, v_o, u, controller memory]. The map is affine,
/// so differencing it at unit perturbations gives its linear part exactly up to round-off.
pub fn period_map(
    parameters: &Parameters,
    mode: GammaMode,
) -> Result<DMatrix<f64>, ParameterError> {
    let mut held = parameters.clone();
    held.controller.gamma_mode = mode;
    held.trajectory.x_travel = 0.0;
    let closed_loop = ClosedLoop::new(&held, ContactLaw::Bilateral)?;
    let base = closed_loop.initial_data();
    let base_values = closed_loop.state_values(&base);
    let advance = |values: &[f64]| {
        let mut data = base.clone();
        closed_loop.set_state_values(&mut data, values);
        closed_loop.step(&mut data);
        closed_loop.state_values(&data)
    };
    let base_next = advance(&base_values);
    let dimension = base_values.len();
    let mut map = DMatrix::zeros(dimension, dimension);
    for column in 0..dimension {
        let perturbation = 1e-6 * base_values[column].abs().max(1.0);
        let mut values = base_values.clone();
        values[column] += perturbation;
        let next = advance(&values);
        for row in 0..dimension {
            map[(row, column)] = (next[row] - base_next[row]) / perturbation;
        }
    }
    Ok(map)
}

/// The sampled-data poles of the closed loop for `mode`.
pub fn sampled(
    parameters: &Parameters,
    mode: GammaMode,
) -> Result<SampledAnalysis, ParameterError> {
    let map = period_map(parameters, mode)?;
    let poles = sorted_by_modulus(map.complex_eigenvalues().iter().copied().collect());
    let spectral_radius = poles.first().map_or(0.0, |p| p.norm());
    Ok(SampledAnalysis {
        growth_rate: spectral_radius.ln() / parameters.controller.period,
        spectral_radius,
        poles,
    })
}
