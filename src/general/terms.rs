//! The object-space model of eq. (20): alpha (eq. 21), beta (the velocity-product and gravity
//! terms), tau_phic (eq. 16) and gamma1..3 (eqs. 27-32), per finger block, and the hand-wide
//! workspace shared by the plant and the controller.

use nalgebra::{DMatrix, DVector, Matrix3, SMatrix, Vector3, Vector4};

use super::dense::{cholesky_in_place, cholesky_solve};
use super::hand::{
    contact_map, contact_map_rate, Finger, FingerWork, Hand, Inverse, VelocityTerms,
};
use super::plant::GeneralPlant;

pub(crate) type Twist = SMatrix<f64, 6, 1>;
pub(crate) type ContactMap = SMatrix<f64, 4, 6>;

/// Per-contact quantities at one state.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct ContactWork {
    /// Contact frame in the world (columns inward normal, tangent 1, tangent 2).
    pub frame: Matrix3<f64>,
    /// A = W R block (4 x 6, world components).
    pub map: ContactMap,
    /// G phi_dot and G_dot phi_dot.
    pub velocity: VelocityTerms,
    /// Deformation rate d_dot = G phi_dot - A nu (world components, torsion last).
    pub rate_world: Vector4<f64>,
    /// Deformation in the contact frame (m, m, m, rad).
    pub deformation: Vector4<f64>,
    /// Its time derivative in the contact frame.
    pub rate: Vector4<f64>,
    /// Contact force ON the object, contact frame (N, N, N, N m); zero when open.
    pub force: Vector4<f64>,
    /// The same in world components (moment about the normal last).
    pub force_world: Vector4<f64>,
    pub closed: bool,
}

/// Everything the plant and the controller evaluate at one state, preallocated.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct HandWork {
    pub fingers: Vec<FingerWork>,
    pub contacts: Vec<ContactWork>,
    /// phi_dot^T P* phi_dot per joint.
    pub coriolis: Vec<f64>,
    pub object_position: Vector3<f64>,
    pub object_rotation: Matrix3<f64>,
    pub twist: Twist,
    /// S^T M_o S and its Cholesky factor.
    pub object_mass: DMatrix<f64>,
    pub object_mass_factor: DMatrix<f64>,
    /// Gravity and gyroscopic wrench on the object (world) [m g; -omega x I omega].
    pub bias_wrench: Twist,
    /// Active twist indices.
    pub active: Vec<usize>,
}

/// [m g; -omega x I_w omega]: the object's weight and gyroscopic moment (world).
pub(crate) fn gravity_wrench(hand: &Hand, rotation: &Matrix3<f64>, omega: &Vector3<f64>) -> Twist {
    let inertia = rotation * hand.object.inertia * rotation.transpose();
    let force = hand.gravity * hand.object.mass;
    let moment = -omega.cross(&(inertia * omega));
    Twist::new(force.x, force.y, force.z, moment.x, moment.y, moment.z)
}

impl HandWork {
    pub fn new(hand: &Hand) -> HandWork {
        let n_o = hand.object_degrees_of_freedom().len();
        HandWork {
            fingers: hand.fingers.iter().map(FingerWork::new).collect(),
            contacts: vec![ContactWork::default(); hand.fingers.len()],
            coriolis: vec![0.0; hand.joint_count()],
            object_position: Vector3::zeros(),
            object_rotation: Matrix3::identity(),
            twist: Twist::zeros(),
            object_mass: DMatrix::zeros(n_o, n_o),
            object_mass_factor: DMatrix::zeros(n_o, n_o),
            bias_wrench: Twist::zeros(),
            active: hand
                .object_degrees_of_freedom()
                .iter()
                .map(|d| d.twist_index())
                .collect(),
        }
    }

    /// Kinematics, inertias, A, deformations and their rates at a state. `torsion` is the
    /// torsional deformation per fingertip (rad), a plant state.
    #[allow(clippy::too_many_arguments)]
    pub fn configure(
        &mut self,
        hand: &Hand,
        q: &[f64],
        qd: &[f64],
        object_position: &Vector3<f64>,
        object_rotation: &Matrix3<f64>,
        twist: &Twist,
        torsion: &[f64],
        inverse: Inverse,
    ) {
        self.object_position = *object_position;
        self.object_rotation = *object_rotation;
        self.twist = *twist;
        for (i, finger) in hand.fingers.iter().enumerate() {
            let range = finger.first_joint..finger.first_joint + finger.joint_count();
            let work = &mut self.fingers[i];
            let contact = &mut self.contacts[i];
            contact.frame = finger.contact_frame(object_rotation);
            work.configure(
                finger,
                &q[range.clone()],
                &hand.gravity,
                &contact.frame,
                inverse,
            );
            contact.velocity =
                work.velocity_pass(finger, &qd[range.clone()], &mut self.coriolis[range]);
            let normal = contact.frame.column(0).into_owned();
            contact.map = contact_map(&work.tip_position, object_position, &normal);
            contact.rate_world = contact.velocity.tip_velocity - contact.map * twist;
            let position =
                finger.deformation_position(&work.tip_position, object_position, object_rotation);
            contact.deformation = Vector4::new(position.x, position.y, position.z, torsion[i]);
            let rate = contact.frame.transpose() * contact.rate_world.fixed_rows::<3>(0);
            contact.rate = Vector4::new(rate.x, rate.y, rate.z, contact.rate_world[3]);
        }
        let rotational = object_rotation * hand.object.inertia * object_rotation.transpose();
        for (r, &a) in self.active.iter().enumerate() {
            for (c, &b) in self.active.iter().enumerate() {
                self.object_mass[(r, c)] = if a < 3 || b < 3 {
                    if a == b {
                        hand.object.mass
                    } else {
                        0.0
                    }
                } else {
                    rotational[(a - 3, b - 3)]
                };
            }
        }
        self.object_mass_factor.copy_from(&self.object_mass);
        let positive = cholesky_in_place(&mut self.object_mass_factor);
        debug_assert!(
            positive,
            "the object inertia is validated positive definite"
        );
        let omega = Vector3::new(twist[3], twist[4], twist[5]);
        self.bias_wrench = gravity_wrench(hand, object_rotation, &omega);
    }

    /// Takes over another workspace of the same hand, without allocating.
    pub fn copy_from(&mut self, other: &HandWork) {
        self.fingers.clone_from_slice(&other.fingers);
        self.contacts.clone_from_slice(&other.contacts);
        self.coriolis.copy_from_slice(&other.coriolis);
        self.object_position = other.object_position;
        self.object_rotation = other.object_rotation;
        self.twist = other.twist;
        self.object_mass.copy_from(&other.object_mass);
        self.object_mass_factor.copy_from(&other.object_mass_factor);
        self.bias_wrench = other.bias_wrench;
    }

    /// Contact forces from the deformations, with the contact set given (`closed`) or, when
    /// None, implied by the state: closed while the normal deformation is compressive and the
    /// normal spring-damper force pushes.
    pub fn set_forces(&mut self, hand: &Hand, closed: Option<&[bool]>) {
        for (i, finger) in hand.fingers.iter().enumerate() {
            let closed = match closed {
                Some(set) => set[i],
                None => self.implied_closed(hand, i),
            };
            let contact = &mut self.contacts[i];
            contact.closed = closed;
            let force = finger.stiffness * contact.deformation + finger.damping * contact.rate;
            contact.force = if contact.closed {
                force
            } else {
                Vector4::zeros()
            };
            self.update_world_force(i);
        }
    }

    /// Whether contact i's deformation implies a closed contact: compressive along the normal,
    /// and the normal spring-damper force pushes (no adhesion).
    pub fn implied_closed(&self, hand: &Hand, i: usize) -> bool {
        let (finger, contact) = (&hand.fingers[i], &self.contacts[i]);
        let normal_force = finger
            .stiffness
            .row(0)
            .dot(&contact.deformation.transpose())
            + finger.damping.row(0).dot(&contact.rate.transpose());
        contact.deformation[0] > 0.0 && normal_force >= 0.0
    }

    /// force_world from force.
    pub fn update_world_force(&mut self, i: usize) {
        let contact = &mut self.contacts[i];
        let linear = contact.frame * contact.force.fixed_rows::<3>(0);
        contact.force_world = Vector4::new(linear.x, linear.y, linear.z, contact.force[3]);
    }

    /// Sum of A_i^T f_i: the contact wrench on the object (world, about its centre of mass).
    pub fn contact_wrench(&self) -> Twist {
        self.contacts.iter().fold(Twist::zeros(), |sum, c| {
            sum + c.map.transpose() * c.force_world
        })
    }

    /// Active object acceleration M_a^-1 S^T (contact + gravity + gyroscopic wrench).
    pub fn object_acceleration(&self, out: &mut [f64]) {
        let wrench = self.contact_wrench() + self.bias_wrench;
        for (r, &a) in self.active.iter().enumerate() {
            out[r] = wrench[a];
        }
        cholesky_solve(&self.object_mass_factor, out);
    }

    /// The full twist from active components.
    pub fn expand(&self, active: &[f64]) -> Twist {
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
    work: &FingerWork,
    x: &Vector4<f64>,
    velocity: &mut [f64],
    coriolis: &mut [f64],
    out: &mut [f64],
) {
    let n = finger.joint_count();
    work.pseudo_inverse(x, velocity);
    let terms = work.velocity_pass(finger, &velocity[..n], coriolis);
    // out = c - I* G^+ bias
    work.pseudo_inverse(&terms.tip_bias, velocity);
    work.mass_times(&velocity[..n], out);
    for k in 0..n {
        out[k] = coriolis[k] - out[k];
    }
}

/// out = I* G^+ x for finger i.
pub(crate) fn inertia_inverse(
    work: &FingerWork,
    x: &Vector4<f64>,
    scratch: &mut [f64],
    out: &mut [f64],
) {
    work.pseudo_inverse(x, scratch);
    work.mass_times(scratch, out);
}

/// The velocity-product acceleration of the object's point at the fingertip, split into the
/// part of the rigid motion (beta) and the part of the deformation rate (gamma3):
/// A_dot nu = [omega x (omega x r); 0] + [omega x d_dot; 0].
pub(crate) fn map_rate_parts(
    work: &FingerWork,
    contact: &ContactWork,
    object_position: &Vector3<f64>,
    twist: &Twist,
) -> (Vector4<f64>, Vector4<f64>) {
    let omega = Vector3::new(twist[3], twist[4], twist[5]);
    let arm = work.tip_position - object_position;
    let rigid = omega.cross(&omega.cross(&arm));
    let deformation = omega.cross(&contact.rate_world.fixed_rows::<3>(0).into_owned());
    (
        Vector4::new(rigid.x, rigid.y, rigid.z, 0.0),
        Vector4::new(deformation.x, deformation.y, deformation.z, 0.0),
    )
}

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
pub fn model_terms(hand: &Hand, plant: &GeneralPlant) -> ModelTerms {
    let (work, joint_accelerations, object_acceleration) = plant.evaluate(hand);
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
    let twist = work.twist;
    let acceleration = work.expand(&object_acceleration);
    for (i, finger) in hand.fingers.iter().enumerate() {
        let n = finger.joint_count();
        let range = finger.first_joint..finger.first_joint + n;
        let fw = &work.fingers[i];
        let contact = &work.contacts[i];
        let (mut v, mut c, mut out) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
        // d_ddot from the dynamics: u_ddot = G phi_ddot + G_dot phi_dot.
        let mut tip_acceleration = contact.velocity.tip_bias;
        for k in 0..n {
            for row in 0..4 {
                tip_acceleration[row] +=
                    fw.jacobian[(row, k)] * joint_accelerations[range.start + k];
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
        let deformation_acceleration =
            tip_acceleration - contact.map * acceleration - rate_map * twist;
        terms
            .deformation_rate
            .fixed_rows_mut::<4>(4 * i)
            .copy_from(&contact.rate_world);
        terms
            .deformation_acceleration
            .fixed_rows_mut::<4>(4 * i)
            .copy_from(&deformation_acceleration);
        inertia_inverse(fw, &deformation_acceleration, &mut v, &mut out);
        terms.gamma1.rows_mut(range.start, n).copy_from_slice(&out);
        // alpha columns.
        for (column, &index) in work.active.iter().enumerate() {
            let x = contact.map.column(index).into_owned();
            inertia_inverse(fw, &x, &mut v, &mut out);
            for k in 0..n {
                terms.alpha[(range.start + k, column)] = out[k];
            }
        }
        let rigid_rate = contact.map * twist;
        let (rigid, deformation) = map_rate_parts(fw, contact, &work.object_position, &twist);
        quadratic(finger, fw, &rigid_rate, &mut v, &mut c, &mut a);
        inertia_inverse(fw, &rigid, &mut v, &mut out);
        for k in 0..n {
            terms.beta[range.start + k] = out[k] + a[k] - fw.gravity_torque[k];
        }
        quadratic(finger, fw, &contact.rate_world, &mut v, &mut c, &mut b);
        terms.gamma2.rows_mut(range.start, n).copy_from_slice(&b);
        quadratic(
            finger,
            fw,
            &(rigid_rate + contact.rate_world),
            &mut v,
            &mut c,
            &mut out,
        );
        let mut correction = vec![0.0; n];
        inertia_inverse(fw, &deformation, &mut v, &mut correction);
        for k in 0..n {
            terms.gamma3[range.start + k] = out[k] - a[k] - b[k] + correction[k];
        }
        fw.jacobian_transpose_times(&contact.force_world, &mut out);
        terms
            .tau_contact
            .rows_mut(range.start, n)
            .copy_from_slice(&out);
    }
    terms
}

/// The generalised eq. (34): contact forces that give a required object wrench (least
/// norm, through the grasp map) plus internal forces in the grasp map's null space with the
/// configured mean normal magnitude. Preallocated; contact-frame forces.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct GraspSolver {
    /// (finger, direction) of each column of the grasp map: the active contact directions.
    columns: Vec<(usize, usize)>,
    /// Grasp map S^T A^T T restricted to the active directions (n_o x m_c).
    map: DMatrix<f64>,
    gram_factor: DMatrix<f64>,
    pub gram_ok: bool,
    buffer: DVector<f64>,
    small: DVector<f64>,
    forces: Vec<Vector4<f64>>,
}

impl GraspSolver {
    pub fn new(hand: &Hand) -> GraspSolver {
        let columns: Vec<(usize, usize)> = hand
            .fingers
            .iter()
            .enumerate()
            .flat_map(|(i, f)| (0..4).filter(move |&d| f.active[d]).map(move |d| (i, d)))
            .collect();
        let n_o = hand.object_degrees_of_freedom().len();
        let m = columns.len();
        GraspSolver {
            columns,
            map: DMatrix::zeros(n_o, m),
            gram_factor: DMatrix::zeros(n_o, n_o),
            gram_ok: false,
            buffer: DVector::zeros(m),
            small: DVector::zeros(n_o),
            forces: vec![Vector4::zeros(); hand.fingers.len()],
        }
    }

    /// The grasp map for fingertip centres `centres` and the object pose.
    pub fn set_geometry(
        &mut self,
        hand: &Hand,
        centres: &[Vector3<f64>],
        object_position: &Vector3<f64>,
        object_rotation: &Matrix3<f64>,
    ) {
        // One contact map per finger; a column is the wrench of a unit force along one active
        // direction of its contact frame.
        let mut finger_map = None;
        for (column, &(i, d)) in self.columns.iter().enumerate() {
            let (map, frame) = match finger_map {
                Some((finger, map, frame)) if finger == i => (map, frame),
                _ => {
                    let frame = hand.fingers[i].contact_frame(object_rotation);
                    let map =
                        contact_map(&centres[i], object_position, &frame.column(0).into_owned());
                    finger_map = Some((i, map, frame));
                    (map, frame)
                }
            };
            let mut direction = Vector4::zeros();
            if d < 3 {
                direction.fixed_rows_mut::<3>(0).copy_from(&frame.column(d));
            } else {
                direction[3] = 1.0;
            }
            let wrench = map.tr_mul(&direction);
            for (r, dof) in hand.object_degrees_of_freedom().iter().enumerate() {
                self.map[(r, column)] = wrench[dof.twist_index()];
            }
        }
        let n_o = self.map.nrows();
        for r in 0..n_o {
            for c in 0..=r {
                let value = self.map.row(r).dot(&self.map.row(c));
                self.gram_factor[(r, c)] = value;
                self.gram_factor[(c, r)] = value;
            }
        }
        let largest = (0..n_o)
            .map(|k| self.gram_factor[(k, k)])
            .fold(0.0, f64::max);
        self.gram_ok = cholesky_in_place(&mut self.gram_factor)
            && (0..n_o).all(|k| self.gram_factor[(k, k)].powi(2) > 1e-12 * largest);
    }

    /// buffer <- G_o^T (G_o G_o^T)^-1 small
    fn least_norm(&mut self) {
        cholesky_solve(&self.gram_factor, self.small.as_mut_slice());
        self.buffer.gemv_tr(1.0, &self.map, &self.small, 0.0);
    }

    /// Removes the grasp map's range from a force vector in `buffer`: buffer <- N buffer.
    fn project_null(&mut self) {
        self.small.gemv(1.0, &self.map, &self.buffer, 0.0);
        cholesky_solve(&self.gram_factor, self.small.as_mut_slice());
        self.buffer.gemv_tr(-1.0, &self.map, &self.small, 1.0);
    }

    /// The internal force direction: squeezing along every normal, projected onto the null
    /// space, scaled to the configured mean normal component; into `forces`.
    fn internal(&mut self, hand: &Hand) {
        for f in self.forces.iter_mut() {
            *f = Vector4::zeros();
        }
        if !self.gram_ok {
            return;
        }
        for (k, &(_, d)) in self.columns.iter().enumerate() {
            self.buffer[k] = if d == 0 { 1.0 } else { 0.0 };
        }
        self.project_null();
        let normals: f64 = self
            .columns
            .iter()
            .zip(&self.buffer)
            .filter(|((_, d), _)| *d == 0)
            .map(|(_, v)| v)
            .sum::<f64>()
            / hand.fingers.len() as f64;
        if normals <= 1e-9 {
            return;
        }
        let scale = hand.settings.internal_force / normals;
        for (k, &(i, d)) in self.columns.iter().enumerate() {
            self.forces[i][d] = scale * self.buffer[k];
        }
    }

    /// Contact forces (contact frame, per finger) for a required active wrench.
    pub fn desired_forces(&mut self, hand: &Hand, required: &Twist) -> &[Vector4<f64>] {
        self.internal(hand);
        if self.gram_ok {
            for (r, dof) in hand.object_degrees_of_freedom().iter().enumerate() {
                self.small[r] = required[dof.twist_index()];
            }
            self.least_norm();
            for (k, &(i, d)) in self.columns.iter().enumerate() {
                self.forces[i][d] += self.buffer[k];
            }
        }
        &self.forces
    }

    /// The null-space projection of contact-frame forces given per finger, in place.
    pub fn project_internal(&mut self, forces: &mut [Vector4<f64>]) {
        if !self.gram_ok {
            return;
        }
        for (k, &(i, d)) in self.columns.iter().enumerate() {
            self.buffer[k] = forces[i][d];
        }
        self.project_null();
        for (k, &(i, d)) in self.columns.iter().enumerate() {
            forces[i][d] = self.buffer[k];
        }
    }
}
