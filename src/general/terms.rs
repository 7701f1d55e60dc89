//! The hand-wide terms shared by the plant and the controller: every finger's and
//! contact's quantities at one state (kinematics, contact maps, deformations and their rates,
//! contact forces, the object's inertia and bias wrench), and the eq. (20) building blocks
//! both evaluate from it (Q(x), I* G^+ x, the split of A_dot nu, the weight wrench).

use nalgebra::{Matrix3, Matrix4, Matrix6, SMatrix, Vector3, Vector4};

use super::dense::{cholesky_in_place, cholesky_solve};
use super::hand::{Finger, HandModel};
use super::kinematics::{contact_map, FingerTerms, VelocityTerms};
use super::scalar::{Arithmetic, Masked, Real};

pub(crate) type Twist<T = f64> = SMatrix<T, 6, 1>;
pub(crate) type ContactMap<T = f64> = SMatrix<T, 4, 6>;

/// Per-contact quantities at one state.
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
#[serde(bound(
    serialize = "T: serde::Serialize, T::Mask: serde::Serialize",
    deserialize = "T: serde::Deserialize<'de>, T::Mask: serde::Deserialize<'de>"
))]
pub(crate) struct ContactTerms<T: Masked = f64> {
    /// Contact frame in the world (columns inward normal, tangent 1, tangent 2).
    pub frame: Matrix3<T>,
    /// A = W R block (4 x 6, world components).
    pub map: ContactMap<T>,
    /// The fingertip centre relative to the object's centre of mass, world (m): A's arm.
    pub arm: Vector3<T>,
    /// G phi_dot and G_dot phi_dot.
    pub velocity: VelocityTerms<T>,
    /// Deformation rate d_dot = G phi_dot - A nu (world components, torsion last).
    pub rate_world: Vector4<T>,
    /// Deformation in the contact frame (m, m, m, rad).
    pub deformation: Vector4<T>,
    /// Its time derivative in the contact frame.
    pub rate: Vector4<T>,
    /// Contact force ON the object, contact frame (N, N, N, N m); zero when open.
    pub force: Vector4<T>,
    /// The same in world components (moment about the normal last).
    pub force_world: Vector4<T>,
    /// Whether the contact is closed (per lane in lanes).
    pub closed: T::Mask,
}

/// An open contact with everything zero (the frame too, until configured).
impl<T: Masked> Default for ContactTerms<T> {
    fn default() -> Self {
        ContactTerms {
            frame: Matrix3::zeros(),
            map: ContactMap::zeros(),
            arm: Vector3::zeros(),
            velocity: VelocityTerms::default(),
            rate_world: Vector4::zeros(),
            deformation: Vector4::zeros(),
            rate: Vector4::zeros(),
            force: Vector4::zeros(),
            force_world: Vector4::zeros(),
            closed: T::Mask::default(),
        }
    }
}

impl<T: Masked> ContactTerms<T> {
    /// A nu from A's parts (the arm r and the normal n) rather than its 4 x 6 product:
    /// [v + omega x r; n . omega].
    #[inline]
    pub fn map_times(&self, twist: &Twist<T>) -> Vector4<T> {
        let omega = Vector3::new(twist[3], twist[4], twist[5]);
        let linear = Vector3::new(twist[0], twist[1], twist[2]) + omega.cross(&self.arm);
        let normal = self.frame.column(0);
        Vector4::new(linear.x, linear.y, linear.z, normal.dot(&omega))
    }

    /// A^T f from A's parts: the wrench about the object's centre of mass of a fingertip force
    /// f (world, the moment about the normal last), [f; r x f + n f_4].
    #[inline]
    pub fn map_transpose_times(&self, force: &Vector4<T>) -> Twist<T> {
        let linear = Vector3::new(force[0], force[1], force[2]);
        let moment = self.arm.cross(&linear) + self.frame.column(0) * force[3];
        Twist::new(linear.x, linear.y, linear.z, moment.x, moment.y, moment.z)
    }
}

/// A state to configure [`HandTerms`] at.
#[derive(Clone, Copy)]
pub(crate) struct Configuration<'a, T: Masked> {
    /// Joint positions phi (rad or m).
    pub joint_positions: &'a [T],
    /// Joint velocities (rad/s or m/s).
    pub joint_velocities: &'a [T],
    /// The object's centre of mass, world (m).
    pub object_position: &'a Vector3<T>,
    /// The object's orientation R_o.
    pub object_rotation: &'a Matrix3<T>,
    /// The object twist [v_o (m/s), omega_o (rad/s)], world.
    pub twist: &'a Twist<T>,
    /// The torsional deformation per fingertip (rad), a plant state.
    pub torsion: &'a [T],
}

/// Everything the plant and the controller evaluate at one state, preallocated.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
#[serde(bound(
    serialize = "T: serde::Serialize, T::Mask: serde::Serialize",
    deserialize = "T: serde::Deserialize<'de>, T::Mask: serde::Deserialize<'de>"
))]
pub(crate) struct HandTerms<T: Masked = f64> {
    pub fingers: Vec<FingerTerms<T>>,
    pub contacts: Vec<ContactTerms<T>>,
    /// phi_dot^T P* phi_dot per joint.
    pub coriolis: Vec<T>,
    pub object_position: Vector3<T>,
    pub object_rotation: Matrix3<T>,
    pub twist: Twist<T>,
    /// S^T M_o S and its Cholesky factor, in the leading n_o x n_o blocks (fixed storage
    /// indexes faster than a dynamic matrix).
    pub object_mass: Matrix6<T>,
    pub object_mass_factor: Matrix6<T>,
    /// Gravity and gyroscopic wrench on the object (world) [m g; -omega x I omega].
    pub bias_wrench: Twist<T>,
    /// Active twist indices.
    pub active: Vec<usize>,
    /// The hand's parameters that the equations take, in this scalar.
    pub constants: PlantConstants<T>,
}

/// The parameters of a hand that enter the plant's equations and may differ between runs
/// that share lanes (a sweep's axes), in the equations' scalar: per lane in lanes, the hand's
/// own values lifted otherwise.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct PlantConstants<T: Arithmetic = f64> {
    /// Each fingertip's K and B, contact frame (N/m, N m/rad; N s/m, N m s/rad).
    pub stiffness: Vec<Matrix4<T>>,
    pub damping: Vec<Matrix4<T>>,
    /// The object's mass (kg), its weight m g (N, world) and its inertia about the centre of
    /// mass in its own frame (kg m^2).
    pub object_mass: T,
    pub weight: Vector3<T>,
    pub object_inertia: Matrix3<T>,
}

impl<T: Arithmetic> PlantConstants<T> {
    /// `hand`'s parameters in this scalar.
    pub fn of(hand: &HandModel) -> PlantConstants<T> {
        PlantConstants {
            stiffness: hand.fingers.iter().map(|f| T::lift(&f.stiffness)).collect(),
            damping: hand.fingers.iter().map(|f| T::lift(&f.damping)).collect(),
            object_mass: T::from(hand.object.mass),
            weight: T::lift(&(hand.gravity * hand.object.mass)),
            object_inertia: T::lift(&hand.object.inertia),
        }
    }
}

/// [m g; -omega x I_w omega]: the object's weight and gyroscopic moment (world).
#[inline]
pub(crate) fn gravity_wrench<T: Real>(
    hand: &HandModel,
    rotation: &Matrix3<T>,
    omega: &Vector3<T>,
) -> Twist<T> {
    let inertia = world_inertia(&T::lift(&hand.object.inertia), rotation);
    weight_and_gyroscopic(
        &T::lift(&(hand.gravity * hand.object.mass)),
        &inertia,
        omega,
    )
}

/// The object's inertia about its centre of mass in world components, R I R^T (kg m^2).
#[inline]
fn world_inertia<T: Arithmetic>(inertia: &Matrix3<T>, rotation: &Matrix3<T>) -> Matrix3<T> {
    rotation * inertia * rotation.transpose()
}

/// [m g; -omega x I_w omega] for the weight `force` and the world inertia `inertia`.
#[inline]
fn weight_and_gyroscopic<T: Arithmetic>(
    force: &Vector3<T>,
    inertia: &Matrix3<T>,
    omega: &Vector3<T>,
) -> Twist<T> {
    let moment = -omega.cross(&(inertia * omega));
    Twist::new(force.x, force.y, force.z, moment.x, moment.y, moment.z)
}

impl<T: Real> HandTerms<T> {
    /// Kinematics, inertias, A, deformations and their rates at the state `at`, the sines of
    /// the joint angles from `angles` (one set per finger), and every finger's generalised
    /// inverse (for a controller).
    pub fn configure(&mut self, hand: &HandModel, at: &Configuration<T>, angles: &mut [T::Bases]) {
        self.configure_state(hand, at, angles);
        self.factor_inverses(hand);
    }

    /// Every finger's factor of the generalised inverse at the configured state.
    pub fn factor_inverses(&mut self, hand: &HandModel) {
        for (finger, (terms, contact)) in hand
            .fingers
            .iter()
            .zip(self.fingers.iter_mut().zip(&self.contacts))
        {
            terms.factor_inverse(finger, &contact.frame);
        }
    }
}

impl<T: Masked> HandTerms<T> {
    pub fn new(hand: &HandModel) -> HandTerms<T> {
        HandTerms {
            fingers: hand.fingers.iter().map(FingerTerms::new).collect(),
            contacts: vec![ContactTerms::default(); hand.fingers.len()],
            coriolis: vec![T::zero(); hand.joint_count()],
            object_position: Vector3::zeros(),
            object_rotation: Matrix3::identity(),
            twist: Twist::zeros(),
            object_mass: Matrix6::zeros(),
            object_mass_factor: Matrix6::zeros(),
            bias_wrench: Twist::zeros(),
            active: hand
                .object_degrees_of_freedom()
                .iter()
                .map(|d| d.twist_index())
                .collect(),
            constants: PlantConstants::of(hand),
        }
    }

    /// Kinematics, inertias, A, deformations and their rates at the state `at`, the sines of
    /// the joint angles from `angles` (one set per finger), without the generalised inverses.
    #[inline(always)]
    pub fn configure_state(
        &mut self,
        hand: &HandModel,
        at: &Configuration<T>,
        angles: &mut [T::Bases],
    ) {
        let Configuration {
            joint_positions: q,
            joint_velocities: qd,
            object_position,
            object_rotation,
            twist,
            torsion,
        } = *at;
        self.object_position = *object_position;
        self.object_rotation = *object_rotation;
        self.twist = *twist;
        for i in 0..hand.fingers.len() {
            self.configure_finger(hand, i, (q, qd, torsion), &mut angles[i]);
        }
        let rotational = world_inertia(&self.constants.object_inertia, object_rotation);
        self.configure_object_inertia(&rotational);
        let omega = Vector3::new(twist[3], twist[4], twist[5]);
        self.bias_wrench = weight_and_gyroscopic(&self.constants.weight, &rotational, &omega);
    }

    /// Finger i's kinematics and velocity pass, and its contact: frame, map A, deformation
    /// and rate (eqs. 1-13), at the joint positions and velocities `q`, `qd` and the
    /// torsions of the configuration, with the object's pose and twist already set.
    #[inline(always)]
    fn configure_finger(
        &mut self,
        hand: &HandModel,
        i: usize,
        (q, qd, torsion): (&[T], &[T], &[T]),
        angles: &mut T::Bases,
    ) {
        let finger = &hand.fingers[i];
        let (object_position, object_rotation) = (&self.object_position, &self.object_rotation);
        let range = finger.first_joint..finger.first_joint + finger.joint_count();
        let terms = &mut self.fingers[i];
        let contact = &mut self.contacts[i];
        contact.frame = finger.contact_frame(object_rotation);
        terms.configure_state(finger, (&q[range.clone()], angles), &hand.gravity);
        contact.velocity =
            terms.velocity_pass(finger, &qd[range.clone()], &mut self.coriolis[range]);
        let normal = contact.frame.column(0).into_owned();
        contact.arm = terms.tip_position - object_position;
        contact.map = contact_map(&contact.arm, &normal);
        contact.rate_world = contact.velocity.tip_velocity - contact.map_times(&self.twist);
        let position = finger.deformation_position(
            &contact.frame,
            &terms.tip_position,
            object_position,
            object_rotation,
        );
        contact.deformation = Vector4::new(position.x, position.y, position.z, torsion[i]);
        let rate = contact.frame.transpose() * contact.rate_world.fixed_rows::<3>(0);
        contact.rate = Vector4::new(rate.x, rate.y, rate.z, contact.rate_world[3]);
    }

    /// The active block of the object's inertia (mass on the translations, the world
    /// rotational inertia `rotational` on the rotations) and its factor.
    #[inline(always)]
    fn configure_object_inertia(&mut self, rotational: &Matrix3<T>) {
        let mass = self.constants.object_mass;
        for (r, &a) in self.active.iter().enumerate() {
            for (c, &b) in self.active.iter().enumerate() {
                self.object_mass[(r, c)] = if a < 3 || b < 3 {
                    if a == b {
                        mass
                    } else {
                        T::zero()
                    }
                } else {
                    rotational[(a - 3, b - 3)]
                };
            }
        }
        // Block diagonal in twist order: sqrt(m) on the translations, the rotations' own
        // factor after them.
        self.object_mass_factor = self.object_mass;
        let translations = self.translation_count();
        for r in 0..translations {
            self.object_mass_factor[(r, r)] = mass.square_root();
        }
        let rotations = self.active.len() - translations;
        let positive = cholesky_in_place(
            &mut self
                .object_mass_factor
                .view_mut((translations, translations), (rotations, rotations)),
        );
        debug_assert!(
            positive,
            "the object inertia is validated positive definite"
        );
    }

    /// How many active DOFs are translations: they come first, in twist order.
    fn translation_count(&self) -> usize {
        self.active.iter().take_while(|&&a| a < 3).count()
    }

    /// Contact forces from the deformations, with the contact set given (`closed`) or, when
    /// None, implied by the state: closed while the normal deformation is compressive and the
    /// normal spring-damper force pushes.
    #[inline(always)]
    pub fn set_forces(&mut self, hand: &HandModel, closed: Option<&[T::Mask]>) {
        for i in 0..hand.fingers.len() {
            let closed = match closed {
                Some(set) => set[i],
                None => self.implied_closed(i),
            };
            let contact = &mut self.contacts[i];
            contact.closed = closed;
            let force = self.constants.stiffness[i] * contact.deformation
                + self.constants.damping[i] * contact.rate;
            contact.force = force.map(|value| T::select(closed, value, T::zero()));
            self.update_world_force(i);
        }
    }

    /// Whether contact i's deformation implies a closed contact: compressive along the normal,
    /// and the normal spring-damper force pushes (no adhesion).
    #[inline]
    pub fn implied_closed(&self, i: usize) -> T::Mask {
        let compressed = self.contacts[i].deformation[0].greater(T::zero());
        T::both(compressed, self.normal_force(i).greater_or_equal(T::zero()))
    }

    /// Finger i's normal spring-damper force K_n d + B_n d_dot (N; the first rows of its K and
    /// B), also while the contact is open.
    #[inline]
    pub fn normal_force(&self, i: usize) -> T {
        let contact = &self.contacts[i];
        let (stiffness, damping) = (&self.constants.stiffness[i], &self.constants.damping[i]);
        stiffness
            .row(0)
            .into_owned()
            .dot(&contact.deformation.transpose())
            + damping.row(0).into_owned().dot(&contact.rate.transpose())
    }

    /// force_world from force.
    pub fn update_world_force(&mut self, i: usize) {
        let contact = &mut self.contacts[i];
        let linear = contact.frame * contact.force.fixed_rows::<3>(0);
        contact.force_world = Vector4::new(linear.x, linear.y, linear.z, contact.force[3]);
    }

    /// Sum of A_i^T f_i: the contact wrench on the object (world, about its centre of mass).
    pub fn contact_wrench(&self) -> Twist<T> {
        self.contacts.iter().fold(Twist::zeros(), |sum, c| {
            sum + c.map_transpose_times(&c.force_world)
        })
    }

    /// Active object acceleration M_a^-1 S^T (contact + gravity + gyroscopic wrench).
    #[inline(always)]
    pub fn object_acceleration(&self, out: &mut [T]) {
        let wrench = self.contact_wrench() + self.bias_wrench;
        for (r, &a) in self.active.iter().enumerate() {
            out[r] = wrench[a];
        }
        // The mass matrix is block diagonal (see `configure`).
        let translations = self.translation_count();
        for value in &mut out[..translations] {
            *value /= self.object_mass[(0, 0)];
        }
        let rotations = self.active.len() - translations;
        cholesky_solve(
            &self
                .object_mass_factor
                .view((translations, translations), (rotations, rotations)),
            &mut out[translations..translations + rotations],
        );
    }

    /// The full twist from active components.
    pub fn expand(&self, active: &[T]) -> Twist<T> {
        let mut twist = Twist::zeros();
        for (r, &a) in self.active.iter().enumerate() {
            twist[a] = active[r];
        }
        twist
    }
}

/// Q_i(x) = x^T P*_phifff x (eq. 19) for finger i: I* H(x, x) + C(G^+ x), with
/// H(x, x) = -G^+ G_dot(G^+ x) G^+ x, the Hessian term of eq. (14). Writes n_i values.
pub(crate) fn quadratic(
    finger: &Finger,
    terms: &FingerTerms,
    x: &Vector4<f64>,
    velocity: &mut [f64],
    coriolis: &mut [f64],
    out: &mut [f64],
) {
    let tip_bias = velocity_products(finger, terms, x, velocity, coriolis);
    // out = c - I* G^+ bias
    inertia_inverse(terms, &tip_bias, velocity, out);
    for (value, c) in out.iter_mut().zip(coriolis.iter()) {
        *value = c - *value;
    }
}

/// The velocity pass behind Q_i(x): writes C(G^+ x) into `coriolis` (n_i values) and returns
/// G_dot(G^+ x) G^+ x; `velocity` holds n_i.
pub(crate) fn velocity_products(
    finger: &Finger,
    terms: &FingerTerms,
    x: &Vector4<f64>,
    velocity: &mut [f64],
    coriolis: &mut [f64],
) -> Vector4<f64> {
    let n = finger.joint_count();
    terms.pseudo_inverse(x, velocity);
    terms
        .velocity_pass(finger, &velocity[..n], coriolis)
        .tip_bias
}

/// out = I* G^+ x for finger i.
pub(crate) fn inertia_inverse(
    terms: &FingerTerms,
    x: &Vector4<f64>,
    scratch: &mut [f64],
    out: &mut [f64],
) {
    terms.pseudo_inverse(x, scratch);
    terms.mass_times(scratch, out);
}

/// The velocity-product acceleration of the object's point at the fingertip, split into the
/// part of the rigid motion (beta) and the part of the deformation rate (gamma3):
/// A_dot nu = [omega x (omega x r); 0] + [omega x d_dot; 0].
pub(crate) fn map_rate_parts(
    terms: &FingerTerms,
    contact: &ContactTerms,
    object_position: &Vector3<f64>,
    twist: &Twist,
) -> (Vector4<f64>, Vector4<f64>) {
    let omega = Vector3::new(twist[3], twist[4], twist[5]);
    let arm = terms.tip_position - object_position;
    let rigid = omega.cross(&omega.cross(&arm));
    let deformation = omega.cross(&contact.rate_world.fixed_rows::<3>(0).into_owned());
    (
        Vector4::new(rigid.x, rigid.y, rigid.z, 0.0),
        Vector4::new(deformation.x, deformation.y, deformation.z, 0.0),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The products from A's parts are A's own 4 x 6 products.
    #[test]
    fn the_contact_maps_products_from_its_parts_are_the_matrix_products() {
        let tip = Vector3::new(0.031, -0.012, 0.047);
        let object = Vector3::new(0.002, 0.005, 0.040);
        let normal = Vector3::new(0.6, -0.48, 0.64);
        let mut contact = ContactTerms::<f64>::default();
        contact.frame.set_column(0, &normal);
        contact.arm = tip - object;
        contact.map = contact_map(&contact.arm, &normal);
        let twist = Twist::new(0.3, -1.1, 0.7, 2.9, -0.4, 1.3);
        let force = Vector4::new(-1.7, 0.2, 3.1, 0.05);
        let velocity = contact.map_times(&twist) - contact.map * twist;
        let wrench = contact.map_transpose_times(&force) - contact.map.transpose() * force;
        assert!(velocity.amax() < 1e-15, "A nu differs by {velocity}");
        assert!(wrench.amax() < 1e-15, "A^T f differs by {wrench}");
    }
}
