//! The finger's velocity pass: the link motions at zero joint acceleration, from the base
//! outwards, with the velocity-product forces phi_dot^T P* phi_dot and the fingertip's G
//! phi_dot and G_dot phi_dot (eqs. 7-12, 19).

use nalgebra::{Vector3, Vector4};

use super::{FingerTerms, VelocityTerms, MAX_FINGER_JOINTS};
use crate::general::dense::product;
use crate::general::hand::Finger;
use crate::general::joint::JointKind;
use crate::general::scalar::Arithmetic;

impl<T: Arithmetic> FingerTerms<T> {
    /// One forward pass at joint velocities `qd` (with zero joint acceleration): fills
    /// `coriolis` (phi_dot^T P* phi_dot, length n) and returns G phi_dot and G_dot phi_dot.
    #[inline(always)]
    pub fn velocity_pass(&self, finger: &Finger, qd: &[T], coriolis: &mut [T]) -> VelocityTerms<T> {
        // One copy per joint count, so that the loops have fixed bounds and unroll.
        match self.joint_count {
            1 => self.velocity_pass_joints::<1>(finger, qd, coriolis),
            2 => self.velocity_pass_joints::<2>(finger, qd, coriolis),
            3 => self.velocity_pass_joints::<3>(finger, qd, coriolis),
            _ => self.velocity_pass_joints::<MAX_FINGER_JOINTS>(finger, qd, coriolis),
        }
    }

    /// [`FingerTerms::velocity_pass`] for a finger of `N` joints.
    #[inline(always)]
    fn velocity_pass_joints<const N: usize>(
        &self,
        finger: &Finger,
        qd: &[T],
        coriolis: &mut [T],
    ) -> VelocityTerms<T> {
        let (joints, qd, coriolis) = (&finger.joints[..N], &qd[..N], &mut coriolis[..N]);
        let mut motion = LinkMotion::at_rest();
        let mut previous: Vector3<T> = T::lift(&finger.base_position);
        coriolis.fill(T::zero());
        for (j, joint) in joints.iter().enumerate() {
            let origin = motion.point(&(self.origin[j] - previous));
            let axis_rate = self.axis[j] * qd[j];
            motion.through_joint(
                joint.kind,
                origin,
                &axis_rate,
                (&self.origin[j], &self.position[j]),
            );
            previous = self.position[j];
            self.add_link_forces(j, T::from(joint.mass), &motion, coriolis);
        }
        let (tip_linear_velocity, tip_linear_bias) = motion.point(&(self.tip_position - previous));
        VelocityTerms {
            tip_velocity: Vector4::new(
                tip_linear_velocity.x,
                tip_linear_velocity.y,
                tip_linear_velocity.z,
                self.tip_axis.dot(&motion.omega),
            ),
            // (d/dt of the tip axis) . omega = (omega x a) . omega = 0.
            tip_bias: Vector4::new(
                tip_linear_bias.x,
                tip_linear_bias.y,
                tip_linear_bias.z,
                self.tip_axis.dot(&motion.alpha),
            ),
        }
    }

    /// Adds link j's velocity-product forces (its centre of mass's acceleration and its
    /// gyroscopic moment at zero joint acceleration) to the joints that move it.
    #[inline(always)]
    fn add_link_forces(&self, j: usize, mass: T, motion: &LinkMotion<T>, coriolis: &mut [T]) {
        let (_, com_acceleration) = motion.point(&(self.center_of_mass[j] - self.position[j]));
        let inertia = &self.inertia_world[j];
        let moment =
            product(inertia, &motion.alpha) + motion.omega.cross(&product(inertia, &motion.omega));
        // `0..j + 1`: see the mass matrix's loops in `joint_space_inertia`.
        for k in 0..j + 1 {
            coriolis[k] += mass * self.linear_jacobian[j][k].dot(&com_acceleration)
                + self.angular_jacobian[j][k].dot(&moment);
        }
    }
}

/// A link's angular velocity and acceleration (rad/s, rad/s^2) and the linear velocity and
/// acceleration (m/s, m/s^2) of its joint's position, at zero joint acceleration.
#[derive(Clone, Copy)]
struct LinkMotion<T: Arithmetic> {
    omega: Vector3<T>,
    alpha: Vector3<T>,
    velocity: Vector3<T>,
    acceleration: Vector3<T>,
}

impl<T: Arithmetic> LinkMotion<T> {
    /// The fixed base.
    #[inline(always)]
    fn at_rest() -> LinkMotion<T> {
        LinkMotion {
            omega: Vector3::zeros(),
            alpha: Vector3::zeros(),
            velocity: Vector3::zeros(),
            acceleration: Vector3::zeros(),
        }
    }

    /// Velocity and acceleration of the point `arm` (m) away on the same link.
    #[inline(always)]
    fn point(&self, arm: &Vector3<T>) -> (Vector3<T>, Vector3<T>) {
        (
            self.velocity + self.omega.cross(arm),
            self.acceleration + self.alpha.cross(arm) + self.omega.cross(&self.omega.cross(arm)),
        )
    }

    /// Through a joint of `kind` at `origin` (its velocity and acceleration there) turning or
    /// sliding at `axis_rate` (the axis times the joint velocity) to the next link, whose
    /// joint position is `position` ((origin, position) of the joint, m).
    #[inline(always)]
    fn through_joint(
        &mut self,
        kind: JointKind,
        (origin_velocity, origin_acceleration): (Vector3<T>, Vector3<T>),
        axis_rate: &Vector3<T>,
        (origin, position): (&Vector3<T>, &Vector3<T>),
    ) {
        match kind {
            JointKind::Revolute => {
                self.alpha += self.omega.cross(axis_rate);
                self.omega += axis_rate;
                self.velocity = origin_velocity;
                self.acceleration = origin_acceleration;
            }
            JointKind::Prismatic => {
                let slide = position - origin;
                self.velocity = origin_velocity + self.omega.cross(&slide) + axis_rate;
                self.acceleration = origin_acceleration
                    + self.alpha.cross(&slide)
                    + self.omega.cross(&self.omega.cross(&slide))
                    + self.omega.cross(axis_rate) * T::from(2.0);
            }
        }
    }
}
