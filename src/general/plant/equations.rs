//! The general plant's equations of motion at one state: the terms configured there, the
//! joint and object accelerations (eq. 15 and Newton-Euler), the state's time derivative, and
//! the object's coordinates; in any scalar (f64 and dual numbers), so that the integrator and
//! the exact output derivatives evaluate the same equations.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

use super::data::{ContactSet, HandData, Layout};
use crate::general::error::{ensure_count, ensure_length, GeneralError};
use crate::general::hand::HandModel;
use crate::general::kinematics::UNSET_ANGLES;
use crate::general::object::ObjectPose;
use crate::general::scalar::{Arithmetic, Masked, Real};
use crate::general::terms::{Configuration, HandTerms, Twist};

/// The object's pose in a state vector.
pub(super) fn pose<T: Real>(state: &[T], layout: Layout) -> (Vector3<T>, UnitQuaternion<T>) {
    let p = layout.position();
    let o = layout.orientation();
    (
        Vector3::new(state[p], state[p + 1], state[p + 2]),
        UnitQuaternion::new_unchecked(Quaternion::new(
            state[o],
            state[o + 1],
            state[o + 2],
            state[o + 3],
        )),
    )
}

/// Normalises the orientation quaternion of a state vector (where its norm is positive).
#[inline]
pub(crate) fn normalise<T: Masked>(state: &mut [T], layout: Layout) {
    let o = layout.orientation();
    let norm = (0..4)
        .fold(T::zero(), |sum, k| sum + state[o + k] * state[o + k])
        .square_root();
    let positive = norm.greater(T::zero());
    for k in 0..4 {
        state[o + k] = T::select(positive, state[o + k] / norm, state[o + k]);
    }
}

/// The rotation matrix of the unit quaternion (w, x, y, z) = (w, i, j, k), by nalgebra's
/// formula (`UnitQuaternion::to_rotation_matrix`), in any arithmetic.
#[inline]
fn rotation_matrix<T: Arithmetic>([w, i, j, k]: [T; 4]) -> Matrix3<T> {
    let two = T::from(2.0);
    let (ww, ii, jj, kk) = (w * w, i * i, j * j, k * k);
    let (ij, wk, wj) = (i * j * two, w * k * two, w * j * two);
    let (ik, jk, wi) = (i * k * two, j * k * two, w * i * two);
    Matrix3::new(
        ww + ii - jj - kk,
        ij - wk,
        wj + ik,
        wk + ij,
        ww - ii + jj - kk,
        jk - wi,
        ik - wj,
        wi + jk,
        ww - ii - jj + kk,
    )
}

/// The quaternion product a b of (w, x, y, z) quadruples, by nalgebra's formula.
#[inline]
fn quaternion_product<T: Arithmetic>([aw, ai, aj, ak]: [T; 4], [bw, bi, bj, bk]: [T; 4]) -> [T; 4] {
    [
        aw * bw - ai * bi - aj * bj - ak * bk,
        aw * bi + ai * bw + aj * bk - ak * bj,
        aw * bj - ai * bk + aj * bw + ak * bi,
        aw * bk + ai * bj - aj * bi + ak * bw,
    ]
}

/// Configures `terms` at the state vector `state`, the joint angles' sines from `angles`
/// (without the generalised inverses).
#[inline(always)]
pub(crate) fn configure<T: Masked>(
    (terms, angles): (&mut HandTerms<T>, &mut [T::Bases]),
    hand: &HandModel,
    layout: Layout,
    state: &[T],
) {
    let o = layout.orientation();
    let p = layout.position();
    let position = Vector3::new(state[p], state[p + 1], state[p + 2]);
    let rotation = rotation_matrix([state[o], state[o + 1], state[o + 2], state[o + 3]]);
    let twist = Twist::from_column_slice(&state[layout.twist()..layout.twist() + 6]);
    let at = Configuration {
        joint_positions: &state[..layout.joints],
        joint_velocities: &state[layout.velocity()..layout.velocity() + layout.joints],
        object_position: &position,
        object_rotation: &rotation,
        twist: &twist,
        torsion: &state[layout.torsion()..layout.torsion() + layout.fingers],
    };
    terms.configure_state(hand, &at, angles);
}

/// Joint accelerations I*^-1 (tau + tau_gravity - P* terms - G^T T_fc) per finger and the
/// active object accelerations.
#[inline(always)]
pub(crate) fn dynamics<T: Masked>(
    hand: &HandModel,
    terms: &HandTerms<T>,
    torques: &[T],
    accelerations: &mut [T],
    object: &mut [T],
) {
    for (i, finger) in hand.fingers.iter().enumerate() {
        let n = finger.joint_count();
        let start = finger.first_joint;
        let finger_terms = &terms.fingers[i];
        let contact = &terms.contacts[i];
        let out = &mut accelerations[start..start + n];
        finger_terms.jacobian_transpose_times(&contact.force_world, out);
        for k in 0..n {
            out[k] = torques[start + k] + finger_terms.gravity_torque[k]
                - terms.coriolis[start + k]
                - out[k];
        }
        finger_terms.mass_solve(out);
    }
    terms.object_acceleration(object);
}

/// Writes to `out` the time derivative of the state `values` from the workspace configured
/// there, the joint accelerations and the active object accelerations.
#[inline(always)]
pub(crate) fn write_rate<T: Masked>(
    layout: Layout,
    terms: &HandTerms<T>,
    values: &[T],
    accelerations: &[T],
    object_acceleration: &[T],
    out: &mut [T],
) {
    let n = layout.joints;
    for j in 0..n {
        out[j] = values[layout.velocity() + j];
        out[layout.velocity() + j] = accelerations[j];
    }
    let twist = terms.twist;
    for a in 0..3 {
        out[layout.position() + a] = twist[a];
    }
    let o = layout.orientation();
    let q = [values[o], values[o + 1], values[o + 2], values[o + 3]];
    let rate = quaternion_product([T::zero(), twist[3], twist[4], twist[5]], q);
    for k in 0..4 {
        out[o + k] = rate[k] * T::from(0.5);
    }
    let acceleration = terms.expand(object_acceleration);
    for a in 0..6 {
        out[layout.twist() + a] = acceleration[a];
    }
    for (i, contact) in terms.contacts.iter().enumerate() {
        out[layout.torsion() + i] = contact.rate_world[3];
    }
}

/// All six object coordinates: position (m) and the rotation vector of R R(0)^T (rad).
pub(crate) fn object_coordinates_full(hand: &HandModel, pose: &ObjectPose) -> [f64; 6] {
    coordinates_at(hand, &Vector3::from(pose.position), &pose.rotation())
}

/// [`object_coordinates_full`] of a pose in any scalar.
pub(super) fn coordinates_at<T: Real>(
    hand: &HandModel,
    position: &Vector3<T>,
    rotation: &UnitQuaternion<T>,
) -> [T; 6] {
    let relative = rotation * hand.initial.object_rotation.inverse().cast::<T>();
    let mut vector = relative.scaled_axis();
    if relative.imag() == Vector3::zeros() {
        // At no rotation the vector is zero, but not its derivative: 2 v / |w| to first order.
        let sign = if relative.w < T::zero() {
            -T::one()
        } else {
            T::one()
        };
        vector += relative.imag() * (T::from(2.0) * sign / relative.w.abs());
    }
    [
        position.x, position.y, position.z, vector.x, vector.y, vector.z,
    ]
}

impl HandData {
    /// The equations of motion: writes to `rate` the time derivative of the state `values`
    /// (the layout of [`HandData::state_values`]) with the joint forces `torques` (N m or N)
    /// held and the contact set `closed` imposed, in terms of its own: the plant's state,
    /// torques and contact set are left as they were (allocates; for linearising the plant).
    pub fn state_derivative(
        &mut self,
        hand: &HandModel,
        values: &[f64],
        torques: &[f64],
        closed: &[bool],
        rate: &mut [f64],
    ) -> Result<(), GeneralError> {
        let layout = self.layout;
        ensure_length("plant state", values, layout.dimension())?;
        ensure_length("joint torques", torques, layout.joints)?;
        ensure_count("contact set", closed.len(), layout.fingers)?;
        ensure_count("state derivative", rate.len(), layout.dimension())?;
        let mut terms = HandTerms::new(hand);
        configure((&mut terms, &mut self.angles), hand, layout, values);
        terms.set_forces(hand, Some(closed));
        let mut accelerations = vec![0.0; layout.joints];
        let mut object = vec![0.0; hand.object_degrees_of_freedom().len()];
        dynamics(hand, &terms, torques, &mut accelerations, &mut object);
        write_rate(layout, &terms, values, &accelerations, &object, rate);
        // The state's terms again, from the angles' sines as they are now.
        self.forward(hand, ContactSet::Frozen);
        Ok(())
    }

    /// The terms (with the generalised inverses), joint accelerations and active object
    /// accelerations at the current state with the held torques and the current contact set
    /// (allocates; for [`crate::general::model_terms`]).
    pub(crate) fn evaluate(&self, hand: &HandModel) -> (HandTerms, Vec<f64>, Vec<f64>) {
        let mut terms = HandTerms::new(hand);
        configure(
            (&mut terms, &mut vec![UNSET_ANGLES; hand.finger_count()]),
            hand,
            self.layout,
            self.state.as_slice(),
        );
        terms.factor_inverses(hand);
        terms.set_forces(hand, Some(&self.closed));
        let mut accelerations = vec![0.0; self.layout.joints];
        let mut object = vec![0.0; hand.object_degrees_of_freedom().len()];
        dynamics(hand, &terms, &self.torques, &mut accelerations, &mut object);
        (terms, accelerations, object)
    }
}
