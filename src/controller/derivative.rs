//! The exact Jacobian of one sample of eq. (33) with respect to the controller's Real inputs,
//! for exporters that offer partial derivatives (FMI directional derivatives).
//!
//! # Derivation
//!
//! At sample t_k, with the Boolean contact flags and the memory of the previous samples fixed,
//! every output of [`ControllerModel::compute`] is affine in the Real inputs: the measured
//! object position x_o and velocity v_o, the fingertip velocities w_j = D_j phi_dot_j, the
//! contact forces f_j and the reference x_d, v_d, a_d. With
//!
//! - a = a_d + Kv (v_d - v_o) + Kp (x_d - x_o), the commanded acceleration;
//! - e_o = x_d - x_o, the tracking error;
//! - tau_i = alpha_i a + D_i f_i + tau_gamma_i, tau_gamma_i = alpha_i delta_i,
//!
//! the partial derivative of tau_i with respect to an input q is
//! alpha_i (da/dq + d delta_i/dq) + D_i df_i/dq, where da/dx_o = -Kp, da/dv_o = -Kv,
//! da/dx_d = Kp, da/dv_d = Kv, da/da_d = 1 and de_o/dx_d = 1, de_o/dx_o = -1. The deformation
//! acceleration delta_i the gamma mode asks for (docs/model.md), with the total force
//! F = sum_j f_j, the stiffness rate S = sum_(j touching) K_j (w_j - v_o) and the contact set C
//! from the flags:
//!
//! - `none`: delta = 0, so every derivative of tau_gamma is 0.
//! - `delayed`: delta_i = (r_i - r_i,prev) / T_c with r_i = w_i - v_o, so
//!   d delta_i / dw_i = 1 / T_c and d delta_i / dv_o = -1 / T_c; at the first sample the memory
//!   is set to the same r_i, delta_i is 0 whatever the inputs and so are its derivatives.
//! - `planned`: delta = -g (P - [m_o a_d, 0]) with the gain g of the model with every fingertip
//!   touching and the planned constraint P from memory: d delta / da_d = g_0 m_o. At the first
//!   sample P is the measured [F, S], adding d delta / df_j = -g_0,
//!   d delta / dw_j = -g_1 K_j (j in C) and d delta / dv_o = g_1 sum_(j in C) K_j.
//! - `model`: delta = -L [m_o (v_o - v_c), F - m_o a, S] with the momentum gain L of set C and
//!   the commanded velocity v_c from memory, so
//!   d delta / dq = -(L_0 m_o dv_o/dq + L_1 (dF/dq - m_o da/dq) + L_2 dS/dq); at the first
//!   sample v_c is the measured v_o, the momentum term is 0 whatever the inputs and its
//!   derivative drops out.
//!
//! Where eq. (33) is not differentiable: the contact flags switch the constraint model and S
//! (they are Boolean inputs, not knowns of a derivative), and the first sample switches the
//! memory as above; the derivatives here hold with the flags and the memory as they are.

use super::{ControllerModel, ControllerState, GammaMode};

/// A Real input of eq. (33) at one sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SampleInput {
    /// Measured object position x_o (m).
    ObjectPosition,
    /// Measured object velocity v_o (m/s).
    ObjectVelocity,
    /// Measured fingertip joint velocity D_j phi_dot_j of finger j (0-based) (m/s).
    FingerVelocity(usize),
    /// Measured contact force f_j of finger j (0-based) on the object (N).
    ContactForce(usize),
    /// Desired object position x_d (m).
    DesiredPosition,
    /// Desired object velocity v_d (m/s).
    DesiredVelocity,
    /// Desired object acceleration a_d (m/s^2).
    DesiredAcceleration,
}

impl ControllerModel {
    /// The partial derivatives of one sample's outputs, computed by
    /// [`ControllerModel::compute`] from `state` with the contact flags `in_contact`, with
    /// respect to `input` (see the module's derivation): writes d tau_i / d input into `torque`
    /// and d tau_gamma_i / d input into `tau_gamma` (N m per the input's unit), and returns
    /// d e_o / d input.
    pub fn sample_partials(
        &self,
        state: &ControllerState,
        in_contact: &[bool],
        input: SampleInput,
        torque: &mut [f64],
        tau_gamma: &mut [f64],
    ) -> f64 {
        let n = self.alpha.len();
        let unit = |matches: bool| if matches { 1.0 } else { 0.0 };
        let object_position = unit(input == SampleInput::ObjectPosition);
        let object_velocity = unit(input == SampleInput::ObjectVelocity);
        let desired_position = unit(input == SampleInput::DesiredPosition);
        let commanded_acceleration = unit(input == SampleInput::DesiredAcceleration)
            + self.velocity_gain * (unit(input == SampleInput::DesiredVelocity) - object_velocity)
            + self.position_gain * (desired_position - object_position);
        let force = |j: usize| unit(input == SampleInput::ContactForce(j));
        let deformation_rate =
            |j: usize| unit(input == SampleInput::FingerVelocity(j)) - object_velocity;
        let mut contact_set = 0usize;
        let mut total_force = 0.0;
        let mut stiffness_rate = 0.0;
        for (j, &touching) in in_contact.iter().enumerate().take(n) {
            total_force += force(j);
            if touching {
                contact_set |= 1 << j;
                stiffness_rate += self.stiffness[j] * deformation_rate(j);
            }
        }
        let common = match self.gamma_mode {
            GammaMode::Model => {
                let momentum = if state.started {
                    self.object_mass * object_velocity
                } else {
                    0.0
                };
                let gain = &self.constraint[contact_set].momentum_gain;
                -(gain[0] * momentum
                    + gain[1] * (total_force - self.object_mass * commanded_acceleration)
                    + gain[2] * stiffness_rate)
            }
            GammaMode::Planned => {
                let gain = &self.constraint[(1usize << n) - 1].gain;
                let planned = if state.started {
                    [0.0, 0.0]
                } else {
                    [total_force, stiffness_rate]
                };
                let offset = self.object_mass * unit(input == SampleInput::DesiredAcceleration);
                -(gain[0] * (planned[0] - offset) + gain[1] * planned[1])
            }
            GammaMode::None | GammaMode::Delayed => 0.0,
        };
        for i in 0..n {
            let deformation_acceleration = match self.gamma_mode {
                GammaMode::Delayed if state.started => deformation_rate(i) / self.period,
                GammaMode::Delayed => 0.0,
                _ => common,
            };
            tau_gamma[i] = self.alpha[i] * deformation_acceleration;
            torque[i] = self.alpha[i] * commanded_acceleration
                + self.transmission[i] * force(i)
                + tau_gamma[i];
        }
        desired_position - object_position
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::Measurement;
    use crate::trajectory::Reference;
    use crate::Parameters;

    /// Central differences of `compute` (affine in the Real inputs, so exact to round-off)
    /// equal the partials for every gamma mode, contact set and memory (first sample or not).
    #[test]
    fn partials_are_the_central_differences_of_compute() {
        let inputs = [
            SampleInput::ObjectPosition,
            SampleInput::ObjectVelocity,
            SampleInput::FingerVelocity(0),
            SampleInput::FingerVelocity(1),
            SampleInput::ContactForce(0),
            SampleInput::ContactForce(1),
            SampleInput::DesiredPosition,
            SampleInput::DesiredVelocity,
            SampleInput::DesiredAcceleration,
        ];
        // Inputs in the order above.
        let base = [0.001, 0.003, 0.002, -0.001, 1.3, -1.1, 0.0015, 0.01, 0.05];
        // The outputs of one sample at inputs `q`, updating `memory`.
        let outputs = |model: &ControllerModel,
                       memory: &mut ControllerState,
                       q: &[f64; 9],
                       flags: &[bool]| {
            let (mut torque, mut tau_gamma) = ([0.0; 2], [0.0; 2]);
            let measurement = Measurement {
                object_position: q[0],
                object_velocity: q[1],
                finger_velocity: &q[2..4],
                contact_force: &q[4..6],
                in_contact: flags,
            };
            let reference = Reference {
                position: q[6],
                velocity: q[7],
                acceleration: q[8],
            };
            let output = model.compute(
                memory,
                &measurement,
                &reference,
                &mut torque,
                &mut tau_gamma,
            );
            [
                torque[0],
                torque[1],
                tau_gamma[0],
                tau_gamma[1],
                output.tracking_error,
            ]
        };
        for mode in GammaMode::ALL {
            for damping in [0.0, 10.0] {
                let mut parameters = Parameters::paper_case_a();
                parameters.controller.gamma_mode = mode;
                for tip in &mut parameters.fingertips {
                    tip.set_normal_damping(damping);
                }
                let model = ControllerModel::new(&parameters);
                let fresh = model.initial_state();
                // A running memory: one sample taken at other inputs.
                let mut running = fresh.clone();
                let earlier = [0.0, 0.001, 0.0005, 0.0, 1.25, -1.25, 0.0, 0.0, 0.02];
                outputs(&model, &mut running, &earlier, &[true, true]);
                for memory in [&fresh, &running] {
                    for flags in [[true, true], [false, true], [false, false]] {
                        for (column, &input) in inputs.iter().enumerate() {
                            let step = 1e-6;
                            let (mut up, mut down) = (base, base);
                            up[column] += step;
                            down[column] -= step;
                            let (high, low) = (
                                outputs(&model, &mut memory.clone(), &up, &flags),
                                outputs(&model, &mut memory.clone(), &down, &flags),
                            );
                            let (mut torque, mut tau_gamma) = ([0.0; 2], [0.0; 2]);
                            let error = model.sample_partials(
                                memory,
                                &flags,
                                input,
                                &mut torque,
                                &mut tau_gamma,
                            );
                            let exact = [torque[0], torque[1], tau_gamma[0], tau_gamma[1], error];
                            let scale = exact.iter().fold(1e-12_f64, |m, v| m.max(v.abs()));
                            for ((high, low), exact) in high.iter().zip(&low).zip(exact) {
                                let central = (high - low) / (2.0 * step);
                                assert!(
                                    (central - exact).abs() <= 1e-6 * scale,
                                    "{mode:?} B = {damping} {flags:?} {input:?}: {central} vs \
                                     {exact}"
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}
