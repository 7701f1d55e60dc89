//! The undamped contact-constraint model of the `model` and `planned` gamma modes in modal
//! coordinates. Without dampers every block of the sampled model [P, y, S] (momentum, force
//! error, stiffness rate; `docs/general-model.md` Sec. 5) is a function of the one matrix
//! Omega = K_c M^-1, so its zero-order hold and its dead-beat gains are the one-DOF (planar)
//! formulas evaluated at the eigenvalues of the symmetric Sigma = L^-1 K_c L^-T (M = L L^T,
//! Omega = L Sigma L^-1). Per sample this costs one small symmetric eigenproblem, warm-started
//! from the previous sample's eigenvectors (K_c and M change slowly along a grasp), instead of
//! the 4 n_o matrix exponential and the 3 n_o solve of the general (damped) path.

use nalgebra::{DMatrix, Matrix2, Matrix3, Matrix6, RowVector2, RowVector3, Vector2, Vector3};

/// Largest number of active object DOFs.
const DOFS: usize = 6;
/// Modes softer than this share of the stiffest are uncontrollable for the gain (as the
/// general path's singular controllability matrix).
const SOFTEST_MODE: f64 = 1e-12;
/// Jacobi sweeps before the eigenproblem is declared unconverged (each squares the error).
const SWEEPS: usize = 30;

/// Calls `$method::<M>` with M the constraint's number of active DOFs (1-6): one copy of the
/// work per count, so that its loops have fixed bounds and unroll.
macro_rules! by_dof_count {
    ($self:ident . $method:ident ( $($argument:expr),* )) => {
        match $self.m {
            1 => $self.$method::<1>($($argument),*),
            2 => $self.$method::<2>($($argument),*),
            3 => $self.$method::<3>($($argument),*),
            4 => $self.$method::<4>($($argument),*),
            5 => $self.$method::<5>($($argument),*),
            _ => $self.$method::<DOFS>($($argument),*),
        }
    };
}

/// [phi_0, phi_1, phi_2, phi_3](x) with phi_k(x) = sum_j (-x)^j / (2 j + k)!: for x = (w T)^2
/// cos(w T), sin(w T) / (w T), (1 - cos(w T)) / (w T)^2 and (w T - sin(w T)) / (w T)^3, the
/// entries of the undamped constraint's exponential in units of T.
fn phi(x: f64) -> [f64; 4] {
    let (phi2, phi3) = if x.abs() < 1.0 {
        let (mut term2, mut term3) = (0.5, 1.0 / 6.0);
        let (mut sum2, mut sum3) = (term2, term3);
        for j in 1..40 {
            let j = j as f64;
            term2 *= -x / ((2.0 * j + 1.0) * (2.0 * j + 2.0));
            term3 *= -x / ((2.0 * j + 2.0) * (2.0 * j + 3.0));
            sum2 += term2;
            sum3 += term3;
            if term2.abs() < 1e-18 * sum2.abs() && term3.abs() < 1e-18 * sum3.abs() {
                break;
            }
        }
        (sum2, sum3)
    } else {
        let theta = x.sqrt();
        ((1.0 - theta.cos()) / x, (theta - theta.sin()) / (x * theta))
    };
    [1.0 - x * phi2, 1.0 - x * phi3, phi2, phi3]
}

/// Zero-order hold of one undamped mode over one period, time in units of the period:
/// states [P, y, S] with P' = y, y' = S, S' = -x y + u.
fn mode_hold(x: f64) -> (Matrix3<f64>, Vector3<f64>) {
    let [phi0, phi1, phi2, phi3] = phi(x);
    (
        Matrix3::new(1.0, phi1, phi2, 0.0, phi0, phi1, 0.0, -x * phi1, phi0),
        Vector3::new(phi3, phi2, phi1),
    )
}

/// The momentum gain of one mode (unit period and input): u = -gain [P, y, S] makes the mode
/// dead-beat in three periods (Ackermann for z^3), the planar core's formula.
fn mode_momentum_gain(x: f64) -> Option<RowVector3<f64>> {
    let (transition, input) = mode_hold(x);
    let squared = transition * transition;
    let controllability =
        Matrix3::from_columns(&[input, transition * input, squared * input]).try_inverse()?;
    Some(RowVector3::new(0.0, 0.0, 1.0) * controllability * squared * transition)
}

/// The planned mode's gain of one mode's [y, S] (unit period and input): dead-beat in two
/// periods (Ackermann for z^2).
fn mode_force_gain(x: f64) -> Option<(Matrix2<f64>, Vector2<f64>, RowVector2<f64>)> {
    let (transition, input) = mode_hold(x);
    let transition = transition.fixed_view::<2, 2>(1, 1).into_owned();
    let input = input.fixed_rows::<2>(1).into_owned();
    let controllability = Matrix2::from_columns(&[input, transition * input]).try_inverse()?;
    let gain = RowVector2::new(0.0, 1.0) * controllability * transition * transition;
    Some((transition, input, gain))
}

/// The modal decomposition of the undamped constraint at one sample, with the eigenvectors
/// kept as the next sample's starting guess.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct ModalConstraint {
    m: usize,
    /// Sigma, rotated to (nearly) diagonal by the Jacobi sweeps.
    sigma: [[f64; DOFS]; DOFS],
    /// U: columns are the eigenvectors of Sigma (orthonormal).
    basis: [[f64; DOFS]; DOFS],
    /// Eigenvalues of Sigma (= of Omega), 1/s^2.
    eigenvalues: [f64; DOFS],
    /// Cholesky factor L of M (lower triangle), copied at [`ModalConstraint::update`].
    mass_factor: [[f64; DOFS]; DOFS],
    /// Whether every mode is stiff enough to be shaped.
    controllable: bool,
}

impl ModalConstraint {
    pub fn new(m: usize) -> ModalConstraint {
        assert!(
            (1..=DOFS).contains(&m),
            "an object has one to six degrees of freedom (the hand file validation)"
        );
        let mut basis = [[0.0; DOFS]; DOFS];
        for (k, row) in basis.iter_mut().enumerate() {
            row[k] = 1.0;
        }
        ModalConstraint {
            m,
            sigma: [[0.0; DOFS]; DOFS],
            basis,
            eigenvalues: [0.0; DOFS],
            mass_factor: [[0.0; DOFS]; DOFS],
            controllable: false,
        }
    }

    /// Decomposes Sigma = L^-1 K_c L^-T for the object mass factor L (lower triangle of
    /// `mass_factor`, M = L L^T) and the constraint stiffness K_c (symmetric, N/m and N m/rad
    /// blocks). Returns whether every mode can be shaped (K_c positive definite).
    pub fn update(&mut self, mass_factor: &Matrix6<f64>, stiffness: &DMatrix<f64>) -> bool {
        by_dof_count!(self.update_with(mass_factor, stiffness))
    }

    fn update_with<const M: usize>(
        &mut self,
        mass_factor: &Matrix6<f64>,
        stiffness: &DMatrix<f64>,
    ) -> bool {
        let sigma = self.whitened_stiffness::<M>(mass_factor, stiffness);
        self.orthonormalise_basis::<M>();
        self.warm_start::<M>(&sigma);
        let converged = self.jacobi::<M>();
        for k in 0..M {
            self.eigenvalues[k] = self.sigma[k][k];
        }
        let stiffest = self.eigenvalues[..M].iter().copied().fold(0.0, f64::max);
        self.controllable = converged
            && stiffest.is_finite()
            && stiffest > 0.0
            && self.eigenvalues[..M]
                .iter()
                .all(|&value| value > SOFTEST_MODE * stiffest);
        self.controllable
    }

    /// Keeps the mass factor L and returns Sigma = L^-1 K_c L^-T: X = L^-1 K_c (forward
    /// substitution per column), then Sigma = L^-1 X^T.
    fn whitened_stiffness<const M: usize>(
        &mut self,
        mass_factor: &Matrix6<f64>,
        stiffness: &DMatrix<f64>,
    ) -> [[f64; DOFS]; DOFS] {
        let m = M;
        for r in 0..m {
            for c in 0..m {
                self.mass_factor[r][c] = if c <= r { mass_factor[(r, c)] } else { 0.0 };
            }
        }
        let mut x = [[0.0; DOFS]; DOFS];
        for c in 0..m {
            let mut column = [0.0; DOFS];
            for (r, value) in column.iter_mut().enumerate().take(m) {
                *value = stiffness[(r, c)];
            }
            self.lower_solve::<M>(&mut column);
            for r in 0..m {
                x[r][c] = column[r];
            }
        }
        let mut sigma = [[0.0; DOFS]; DOFS];
        for c in 0..m {
            let mut column = [0.0; DOFS];
            for (r, value) in column.iter_mut().enumerate().take(m) {
                *value = x[c][r];
            }
            self.lower_solve::<M>(&mut column);
            for r in 0..m {
                sigma[r][c] = column[r];
            }
        }
        sigma
    }

    /// The Jacobi iteration's start: `sigma` in the previous eigenbasis, U^T (Sigma U),
    /// symmetrised.
    fn warm_start<const M: usize>(&mut self, sigma: &[[f64; DOFS]; DOFS]) {
        let m = M;
        let mut rotated = [[0.0; DOFS]; DOFS];
        for r in 0..m {
            for q in 0..m {
                rotated[r][q] = (0..m).map(|s| sigma[r][s] * self.basis[s][q]).sum();
            }
        }
        for p in 0..m {
            for q in 0..m {
                self.sigma[p][q] = (0..m).map(|r| self.basis[r][p] * rotated[r][q]).sum();
            }
        }
        for p in 0..m {
            for q in p + 1..m {
                let mean = 0.5 * (self.sigma[p][q] + self.sigma[q][p]);
                self.sigma[p][q] = mean;
                self.sigma[q][p] = mean;
            }
        }
    }

    /// Cyclic Jacobi rotations on `sigma`, accumulated into `basis`.
    fn jacobi<const M: usize>(&mut self) -> bool {
        let m = M;
        for _ in 0..SWEEPS {
            let (mut off, mut diagonal) = (0.0, 0.0);
            for p in 0..m {
                diagonal += self.sigma[p][p] * self.sigma[p][p];
                for q in p + 1..m {
                    off += self.sigma[p][q] * self.sigma[p][q];
                }
            }
            if off <= 1e-32 * diagonal || off == 0.0 {
                return true;
            }
            for p in 0..m {
                for q in p + 1..m {
                    let entry = self.sigma[p][q];
                    if entry == 0.0 {
                        continue;
                    }
                    let theta = (self.sigma[q][q] - self.sigma[p][p]) / (2.0 * entry);
                    let tangent = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                    let cosine = 1.0 / (tangent * tangent + 1.0).sqrt();
                    let sine = tangent * cosine;
                    // J^T Sigma J on the symmetric matrix: the (p, q) entry vanishes, the
                    // diagonal moves by t a_pq, and rows and columns p and q mix elsewhere.
                    self.sigma[p][p] -= tangent * entry;
                    self.sigma[q][q] += tangent * entry;
                    self.sigma[p][q] = 0.0;
                    self.sigma[q][p] = 0.0;
                    for k in (0..m).filter(|&k| k != p && k != q) {
                        let (kp, kq) = (self.sigma[k][p], self.sigma[k][q]);
                        let (rotated_p, rotated_q) =
                            (cosine * kp - sine * kq, sine * kp + cosine * kq);
                        self.sigma[k][p] = rotated_p;
                        self.sigma[p][k] = rotated_p;
                        self.sigma[k][q] = rotated_q;
                        self.sigma[q][k] = rotated_q;
                    }
                    for k in 0..m {
                        let (kp, kq) = (self.basis[k][p], self.basis[k][q]);
                        self.basis[k][p] = cosine * kp - sine * kq;
                        self.basis[k][q] = sine * kp + cosine * kq;
                    }
                }
            }
        }
        false
    }

    /// Modified Gram-Schmidt on the columns of `basis`, so that round-off in the rotations
    /// does not accumulate over a long run.
    fn orthonormalise_basis<const M: usize>(&mut self) {
        let m = M;
        for c in 0..m {
            for previous in 0..c {
                let dot: f64 = (0..m)
                    .map(|r| self.basis[r][c] * self.basis[r][previous])
                    .sum();
                for r in 0..m {
                    self.basis[r][c] -= dot * self.basis[r][previous];
                }
            }
            let norm = (0..m).map(|r| self.basis[r][c].powi(2)).sum::<f64>().sqrt();
            for r in 0..m {
                self.basis[r][c] /= norm;
            }
        }
    }

    /// v <- L^-1 v.
    fn lower_solve<const M: usize>(&self, v: &mut [f64; DOFS]) {
        for i in 0..M {
            let mut value = v[i];
            for k in 0..i {
                value -= self.mass_factor[i][k] * v[k];
            }
            v[i] = value / self.mass_factor[i][i];
        }
    }

    /// Modal coordinates of a force-like vector: U^T L^-1 v.
    fn to_modal<const M: usize>(&self, v: &[f64]) -> [f64; DOFS] {
        let mut scaled = [0.0; DOFS];
        scaled[..M].copy_from_slice(&v[..M]);
        self.lower_solve::<M>(&mut scaled);
        let mut modal = [0.0; DOFS];
        for (k, value) in modal.iter_mut().enumerate().take(M) {
            *value = (0..M).map(|r| self.basis[r][k] * scaled[r]).sum();
        }
        modal
    }

    /// The force-like vector of modal coordinates: L U v.
    fn force_from_modal<const M: usize>(&self, modal: &[f64; DOFS], out: &mut [f64]) {
        let m = M;
        let mut rotated = [0.0; DOFS];
        for (r, value) in rotated.iter_mut().enumerate().take(m) {
            *value = (0..m).map(|k| self.basis[r][k] * modal[k]).sum();
        }
        for r in 0..m {
            out[r] = (0..=r).map(|k| self.mass_factor[r][k] * rotated[k]).sum();
        }
    }

    /// The acceleration-like vector of modal coordinates: L^-T U v.
    fn acceleration_from_modal<const M: usize>(&self, modal: &[f64; DOFS], out: &mut [f64]) {
        let m = M;
        for r in 0..m {
            out[r] = (0..m).map(|k| self.basis[r][k] * modal[k]).sum();
        }
        for i in (0..m).rev() {
            let mut value = out[i];
            for k in i + 1..m {
                value -= self.mass_factor[k][i] * out[k];
            }
            out[i] = value / self.mass_factor[i][i];
        }
    }

    /// The `model` mode's correction delta (active DOFs, 1/s^2 and rad/s^2) for the constraint
    /// state [P, y, S] (3 m values): delta = -K_c^-1 [l(Omega)] [P; y; S] with l the planar
    /// dead-beat gain, evaluated mode by mode (K_c^-1 L U = L^-T U Lambda^-1). False when a
    /// mode is not controllable (delta left untouched).
    pub fn momentum_correction(&self, period: f64, state: &[f64], delta: &mut [f64]) -> bool {
        by_dof_count!(self.momentum_correction_with(period, state, delta))
    }

    fn momentum_correction_with<const M: usize>(
        &self,
        period: f64,
        state: &[f64],
        delta: &mut [f64],
    ) -> bool {
        let m = M;
        if !self.controllable {
            return false;
        }
        let parts = [
            self.to_modal::<M>(&state[..m]),
            self.to_modal::<M>(&state[m..2 * m]),
            self.to_modal::<M>(&state[2 * m..3 * m]),
        ];
        let mut modal = [0.0; DOFS];
        for k in 0..m {
            let lambda = self.eigenvalues[k];
            let Some(gain) = mode_momentum_gain(lambda * period * period) else {
                return false;
            };
            // In units of the period: [P, T y, T^2 S] and u T^3.
            let scaled = gain[0] * parts[0][k]
                + gain[1] * period * parts[1][k]
                + gain[2] * period * period * parts[2][k];
            modal[k] = -scaled / (period.powi(3) * lambda);
        }
        self.acceleration_from_modal::<M>(&modal, delta);
        true
    }

    /// The `planned` mode's step along the plan: with `deviation` = [y; S] - [M a_d; 0]
    /// (2 m values), delta = -K_c^-1 l_y(Omega) deviation and the next modelled [y; S] is
    /// Phi_y deviation + Gamma_y delta + offset (written to `planned`); the planar formulas
    /// mode by mode. False when a mode is not controllable (nothing written).
    pub fn planned_step(
        &self,
        period: f64,
        deviation: &[f64],
        offset: &[f64],
        delta: &mut [f64],
        planned: &mut [f64],
    ) -> bool {
        by_dof_count!(self.planned_step_with(period, deviation, offset, delta, planned))
    }

    fn planned_step_with<const M: usize>(
        &self,
        period: f64,
        deviation: &[f64],
        offset: &[f64],
        delta: &mut [f64],
        planned: &mut [f64],
    ) -> bool {
        let m = M;
        if !self.controllable {
            return false;
        }
        let force = self.to_modal::<M>(&deviation[..m]);
        let rate = self.to_modal::<M>(&deviation[m..2 * m]);
        let (mut modal_delta, mut next_force, mut next_rate) =
            ([0.0; DOFS], [0.0; DOFS], [0.0; DOFS]);
        for k in 0..m {
            let lambda = self.eigenvalues[k];
            let Some((transition, input, gain)) = mode_force_gain(lambda * period * period) else {
                return false;
            };
            // Units of the period: [y, T S], input u T^2 with u = lambda * (U^T L^T delta).
            let state = Vector2::new(force[k], period * rate[k]);
            let input_value = -(gain * state)[0];
            let next = transition * state + input * input_value;
            modal_delta[k] = input_value / (period * period * lambda);
            next_force[k] = next[0];
            next_rate[k] = next[1] / period;
        }
        self.acceleration_from_modal::<M>(&modal_delta, delta);
        self.force_from_modal::<M>(&next_force, &mut planned[..m]);
        self.force_from_modal::<M>(&next_rate, &mut planned[m..2 * m]);
        for r in 0..2 * m {
            planned[r] += offset[r];
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phi_functions_match_their_closed_forms() {
        for x in [1e-8, 0.01, 0.3, 0.99, 1.0, 2.5, 30.0] {
            let theta: f64 = f64::sqrt(x);
            let [phi0, phi1, phi2, phi3] = phi(x);
            assert!((phi0 - theta.cos()).abs() < 1e-15, "{x}");
            assert!((phi1 - theta.sin() / theta).abs() < 1e-15, "{x}");
            if x > 0.01 {
                assert!((phi2 - (1.0 - theta.cos()) / x).abs() < 1e-14, "{x}");
                assert!(
                    (phi3 - (theta - theta.sin()) / (x * theta)).abs() < 1e-13,
                    "{x}"
                );
            }
        }
    }

    #[test]
    fn decomposition_reproduces_sigma_from_a_warm_start() {
        let mass = DMatrix::from_row_slice(3, 3, &[2.0, 0.1, 0.0, 0.1, 1.5, 0.2, 0.0, 0.2, 1.0]);
        let stiffness = DMatrix::from_row_slice(
            3,
            3,
            &[900.0, 50.0, 10.0, 50.0, 700.0, -20.0, 10.0, -20.0, 400.0],
        );
        let mut factor = Matrix6::zeros();
        factor
            .view_mut((0, 0), (3, 3))
            .copy_from(&mass.clone().cholesky().unwrap().l());
        let mut modal = ModalConstraint::new(3);
        for scale in [1.0, 1.01, 1.02] {
            assert!(modal.update(&factor, &(&stiffness * scale)));
            // Omega = K M^-1 has the eigenvalues of Sigma.
            let omega = &stiffness * scale * mass.clone().try_inverse().unwrap();
            for k in 0..3 {
                let shifted = &omega - DMatrix::identity(3, 3) * modal.eigenvalues[k];
                assert!(shifted.determinant().abs() < 1e-6 * omega.norm().powi(3));
            }
        }
    }
}
