//! The object-space model of eq. (20) at a plant state: alpha (eq. 21), beta (the
//! velocity-product and gravity terms), tau_phic (eq. 16) and gamma1..3 (eqs. 27-32), per
//! finger block, with the residual that checks them against the plant's dynamics.

use nalgebra::{DMatrix, DVector};

use super::hand::HandModel;
use super::kinematics::contact_map_rate;
use super::plant::HandData;
use super::terms::{inertia_inverse, map_rate_parts, quadratic, HandTerms, Twist};

/// The terms of eq. (20) at one plant state, tau - tau_phic = alpha nu_dot_o + beta + gamma1
/// + gamma2 + gamma3, with the plant's own accelerations.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct ModelTerms {
    /// alpha = I* G^+ A S (eq. 21), n_phi x n_o.
    pub alpha: DMatrix<f64>,
    /// beta: I* G^+ [omega x (omega x r); 0] + Q(A nu) - tau_gravity (velocity products of the
    /// rigid motion and the fingers' weight).
    pub beta: DVector<f64>,
    /// tau_phic = G^T T_fc (eq. 16).
    pub tau_contact: DVector<f64>,
    /// gamma1 = I* G^+ d_ddot (eq. 28).
    pub gamma1: DVector<f64>,
    /// gamma2 = d_dot^T P*_phifff d_dot (eq. 29-31).
    pub gamma2: DVector<f64>,
    /// gamma3: the cross terms of A nu and d_dot in P*, and I* G^+ [omega x d_dot; 0] (eq. 32).
    pub gamma3: DVector<f64>,
    /// The held joint torques tau (N m or N).
    pub joint_torques: DVector<f64>,
    /// Joint accelerations from the dynamics (rad/s^2 or m/s^2).
    pub joint_accelerations: DVector<f64>,
    /// Active object accelerations from the dynamics.
    pub object_acceleration: DVector<f64>,
    /// d_dot, world components, 4 per finger.
    pub deformation_rate: DVector<f64>,
    /// d_ddot = G phi_ddot + G_dot phi_dot - A nu_dot - A_dot nu, world components.
    pub deformation_acceleration: DVector<f64>,
}

impl ModelTerms {
    /// tau - tau_phic - (alpha nu_dot + beta + gamma1 + gamma2 + gamma3): zero up to round-off.
    pub fn residual(&self) -> DVector<f64> {
        &self.joint_torques
            - &self.tau_contact
            - (&self.alpha * &self.object_acceleration
                + &self.beta
                + &self.gamma1
                + &self.gamma2
                + &self.gamma3)
    }

    /// The largest magnitude among the terms, to judge the residual against.
    pub fn scale(&self) -> f64 {
        [
            (&self.alpha * &self.object_acceleration).amax(),
            self.beta.amax(),
            self.tau_contact.amax(),
            self.gamma1.amax(),
            self.gamma2.amax(),
            self.gamma3.amax(),
            self.joint_torques.amax(),
        ]
        .into_iter()
        .fold(0.0, f64::max)
    }
}

/// The terms of eq. (20) at the plant's state with its held torques.
pub fn model_terms(hand: &HandModel, plant: &HandData) -> ModelTerms {
    let (state_terms, joint_accelerations, object_acceleration) = plant.evaluate(hand);
    let n_phi = hand.joint_count();
    let n_o = hand.object_degrees_of_freedom().len();
    let mut terms = ModelTerms {
        alpha: DMatrix::zeros(n_phi, n_o),
        beta: DVector::zeros(n_phi),
        tau_contact: DVector::zeros(n_phi),
        gamma1: DVector::zeros(n_phi),
        gamma2: DVector::zeros(n_phi),
        gamma3: DVector::zeros(n_phi),
        joint_torques: DVector::from_column_slice(plant.joint_torques()),
        joint_accelerations: DVector::from_column_slice(&joint_accelerations),
        object_acceleration: DVector::from_column_slice(&object_acceleration),
        deformation_rate: DVector::zeros(4 * hand.finger_count()),
        deformation_acceleration: DVector::zeros(4 * hand.finger_count()),
    };
    let acceleration = state_terms.expand(&object_acceleration);
    for i in 0..hand.finger_count() {
        add_deformation_terms(&mut terms, hand, (&state_terms, i), &acceleration);
        add_velocity_product_terms(&mut terms, hand, (&state_terms, i));
    }
    terms
}

/// Finger i's deformation rate and acceleration (from the plant's accelerations: u_ddot = G
/// phi_ddot + G_dot phi_dot), its gamma1 and its columns of alpha; `acceleration` is the
/// object's acceleration as a twist.
fn add_deformation_terms(
    terms: &mut ModelTerms,
    hand: &HandModel,
    (state_terms, i): (&HandTerms, usize),
    acceleration: &Twist,
) {
    let finger = &hand.fingers[i];
    let n = finger.joint_count();
    let range = finger.first_joint..finger.first_joint + n;
    let finger_terms = &state_terms.fingers[i];
    let contact = &state_terms.contacts[i];
    let twist = state_terms.twist;
    let (mut v, mut out) = (vec![0.0; n], vec![0.0; n]);
    let mut tip_acceleration = contact.velocity.tip_bias;
    for k in 0..n {
        for row in 0..4 {
            tip_acceleration[row] +=
                finger_terms.jacobian[(row, k)] * terms.joint_accelerations[range.start + k];
        }
    }
    let rate_map = contact_map_rate(
        &contact
            .velocity
            .tip_velocity
            .fixed_rows::<3>(0)
            .into_owned(),
        &twist,
        &contact.frame.column(0).into_owned(),
    );
    let deformation_acceleration = tip_acceleration - contact.map * acceleration - rate_map * twist;
    terms
        .deformation_rate
        .fixed_rows_mut::<4>(4 * i)
        .copy_from(&contact.rate_world);
    terms
        .deformation_acceleration
        .fixed_rows_mut::<4>(4 * i)
        .copy_from(&deformation_acceleration);
    inertia_inverse(finger_terms, &deformation_acceleration, &mut v, &mut out);
    terms.gamma1.rows_mut(range.start, n).copy_from_slice(&out);
    for (column, &index) in state_terms.active.iter().enumerate() {
        let x = contact.map.column(index).into_owned();
        inertia_inverse(finger_terms, &x, &mut v, &mut out);
        for k in 0..n {
            terms.alpha[(range.start + k, column)] = out[k];
        }
    }
}

/// Finger i's velocity-product terms: beta (rigid motion and weight), gamma2 and gamma3
/// (the deformation's), and its contact torques tau_phic = G^T f (eq. 16).
fn add_velocity_product_terms(
    terms: &mut ModelTerms,
    hand: &HandModel,
    (state_terms, i): (&HandTerms, usize),
) {
    let finger = &hand.fingers[i];
    let n = finger.joint_count();
    let start = finger.first_joint;
    let finger_terms = &state_terms.fingers[i];
    let contact = &state_terms.contacts[i];
    let twist = state_terms.twist;
    let (mut v, mut c, mut out) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
    let rigid_rate = contact.map * twist;
    let (rigid, deformation) =
        map_rate_parts(finger_terms, contact, &state_terms.object_position, &twist);
    quadratic(finger, finger_terms, &rigid_rate, &mut v, &mut c, &mut a);
    inertia_inverse(finger_terms, &rigid, &mut v, &mut out);
    for k in 0..n {
        terms.beta[start + k] = out[k] + a[k] - finger_terms.gravity_torque[k];
    }
    quadratic(
        finger,
        finger_terms,
        &contact.rate_world,
        &mut v,
        &mut c,
        &mut b,
    );
    terms.gamma2.rows_mut(start, n).copy_from_slice(&b);
    let combined = rigid_rate + contact.rate_world;
    quadratic(finger, finger_terms, &combined, &mut v, &mut c, &mut out);
    let mut correction = vec![0.0; n];
    inertia_inverse(finger_terms, &deformation, &mut v, &mut correction);
    for k in 0..n {
        terms.gamma3[start + k] = out[k] - a[k] - b[k] + correction[k];
    }
    finger_terms.jacobian_transpose_times(&contact.force_world, &mut out);
    terms.tau_contact.rows_mut(start, n).copy_from_slice(&out);
}
