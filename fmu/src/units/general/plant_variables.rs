//! The variables of a hand file's plant unit: declared in value-reference order, and the role
//! of each Real variable in the plant's outputs (the slot of `PlantOutputs` it reads) and
//! among the knowns of its directional derivatives (the direction it seeds).

use softfinger::general::{HandModel, PlantOutputs};

use crate::declaration::{Boolean, Builder, Real, Roles, Values};

use super::variables::{
    contact_vectors, coordinate_outputs, joint_name, object_vector, rate_unit, sized,
    torque_signals, Direction, HandConfiguration, HandParameters, JointSignals, ObjectSignals,
    AXES, DEFORMATION_UNITS, FORCE_UNITS, QUATERNION,
};

/// The plant's variables.
#[derive(Debug)]
pub struct PlantVariables {
    pub(super) configuration: &'static HandConfiguration,
    pub(super) parameters: HandParameters,
    /// Generalised force per joint (N m or N).
    pub(super) torque: Vec<Real>,
    pub(super) joints: JointSignals,
    pub(super) object: ObjectSignals,
    /// Active object coordinates (m or rad).
    coordinates: Vec<Real>,
    contacts: ContactOutputs,
    /// The derivatives of the continuous states that are not states themselves.
    rates: StateRates,
    /// Per fingertip: its normal compression d_n (m) and normal spring-damper force (N), the
    /// event indicators (see `HandData::contact_indicators`).
    pub(super) contact_indicators: Vec<[Real; 2]>,
    /// The continuous states and their derivatives, in the plant's state-vector order.
    pub(super) states: Vec<(Real, Real)>,
    /// Every Real output with the slot of `PlantOutputs` it shows, in the order they are
    /// written (a variable that is both a state and a derivative comes twice).
    slots: Vec<(Real, Slot)>,
    /// The slot of each Real output: the first it has in `slots`.
    output_roles: Roles<Slot>,
    /// The direction each known (a continuous state or a torque input) seeds.
    known_roles: Roles<Known>,
}

/// Per fingertip, the contact outputs.
#[derive(Debug)]
struct ContactOutputs {
    /// Contact force on the object, contact frame [normal, t1, t2 (N), moment (N m)].
    force: Vec<[Real; 4]>,
    /// Deformation, contact frame (m, m, m, rad).
    deformation: Vec<[Real; 4]>,
    /// Whether the fingertip touches the object.
    touching: Vec<Boolean>,
}

/// Outputs declared for Model Exchange (in both interfaces): the rates of the states whose
/// rates are not states themselves.
#[derive(Debug)]
struct StateRates {
    /// phi_ddot per joint (rad/s^2 or m/s^2), depending directly on its finger's torques.
    joint_acceleration: Vec<Real>,
    /// q_o_dot (1/s).
    orientation_rate: [Real; 4],
    /// v_o_dot (m/s^2), world frame.
    acceleration: [Real; 3],
    /// omega_o_dot (rad/s^2), world frame.
    angular_acceleration: [Real; 3],
    /// Deformation rate per fingertip, contact frame (m/s, m/s, m/s, rad/s): the last is the
    /// rate of the torsion state.
    deformation_rate: Vec<[Real; 4]>,
}

/// Where a Real output's value is in `PlantOutputs` (fingers and components 0-based).
#[derive(Clone, Copy, Debug)]
enum Slot {
    State(usize),
    Rate(usize),
    Deformation(usize, usize),
    DeformationRate(usize, usize),
    ContactForce(usize, usize),
    Indicator(usize, usize),
    Coordinate(usize),
}

/// What a known of the directional derivatives seeds: state k of the state vector or the
/// torque of joint j.
#[derive(Clone, Copy, Debug)]
enum Known {
    State(usize),
    Torque(usize),
}

impl Slot {
    /// The slot's value in `outputs`.
    fn read(self, outputs: &PlantOutputs) -> f64 {
        match self {
            Slot::State(k) => outputs.state[k],
            Slot::Rate(k) => outputs.rate[k],
            Slot::Deformation(i, k) => outputs.deformation[i][k],
            Slot::DeformationRate(i, k) => outputs.deformation_rate[i][k],
            Slot::ContactForce(i, k) => outputs.contact_force[i][k],
            Slot::Indicator(i, k) => outputs.indicators[i][k],
            Slot::Coordinate(r) => outputs.coordinates[r],
        }
    }
}

impl ContactOutputs {
    fn declare(builder: &mut Builder, hand: &HandModel) -> Self {
        let force = contact_vectors(
            builder,
            hand,
            Direction::Output,
            ("contact_force", FORCE_UNITS),
            &|i, axis| {
                format!(
                    "Contact force on the object (contact frame, eq. 2; 0 when open) of \
                     fingertip {i}, {axis}"
                )
            },
        );
        let deformation = contact_vectors(
            builder,
            hand,
            Direction::Output,
            ("deformation", DEFORMATION_UNITS),
            &|i, axis| format!("Deformation d_f (contact frame, eq. 3) of fingertip {i}, {axis}"),
        );
        let touching = (1..=hand.finger_count())
            .map(|i| {
                builder
                    .boolean(format!("finger[{i}].contact"))
                    .describe(format!(
                        "Whether fingertip {i} touches the object (unilateral contact)"
                    ))
                    .output()
            })
            .collect();
        ContactOutputs {
            force,
            deformation,
            touching,
        }
    }
}

impl StateRates {
    /// Declares them after every other variable, so that those keep their value references.
    fn declare(builder: &mut Builder, hand: &HandModel, torque: &[Real]) -> Self {
        let joint_acceleration = joint_accelerations(builder, hand, torque);
        let mut vector = |name: &str, unit: &'static str, text: &str, components: &[&str]| {
            let start = [0.0; 4];
            object_vector(
                builder,
                Direction::Output,
                (name, unit, text),
                components,
                &start,
            )
        };
        let orientation_rate = vector(
            "orientation_rate",
            "1/s",
            "Rate of the object orientation quaternion, component",
            &QUATERNION,
        );
        let acceleration = vector(
            "acceleration",
            "m/s2",
            "Object linear acceleration, world",
            &AXES,
        );
        let angular_acceleration = vector(
            "angular_acceleration",
            "rad/s2",
            "Object angular acceleration about world",
            &AXES,
        );
        let deformation_units = DEFORMATION_UNITS.map(rate_unit);
        let deformation_rate = contact_vectors(
            builder,
            hand,
            Direction::Output,
            ("deformation_rate", deformation_units),
            &|i, axis| format!("Rate of the deformation of fingertip {i} (contact frame), {axis}"),
        );
        StateRates {
            joint_acceleration,
            orientation_rate: sized(orientation_rate),
            acceleration: sized(acceleration),
            angular_acceleration: sized(angular_acceleration),
            deformation_rate,
        }
    }
}

/// phi_ddot per joint, each depending directly on its finger's torques.
fn joint_accelerations(builder: &mut Builder, hand: &HandModel, torque: &[Real]) -> Vec<Real> {
    let joints = hand.joints();
    (0..joints.len())
        .map(|j| {
            // The joint's finger is one-based, as in its name.
            let finger = hand.finger_joint_range(joints[j].finger - 1);
            let torques: Vec<u32> = torque[finger].iter().map(|handle| handle.0).collect();
            let name = joint_name(hand, j);
            builder
                .real(
                    format!("{name}.phi_ddot"),
                    rate_unit(rate_unit(joints[j].unit())),
                )
                .describe(format!(
                    "Acceleration of {name}: depends directly on its finger's torques"
                ))
                .depends_on(&torques)
                .output()
        })
        .collect()
}

/// The event indicators of each fingertip, declared after the rates.
fn declare_contact_indicators(builder: &mut Builder, hand: &HandModel) -> Vec<[Real; 2]> {
    (1..=hand.finger_count())
        .map(|i| {
            [
                builder
                    .real(format!("finger[{i}].compression"), "m")
                    .describe(format!(
                        "Normal deformation of fingertip {i} into the object: the contact can \
                         be closed only while it is positive (event indicator)"
                    ))
                    .output(),
                builder
                    .real(format!("finger[{i}].compressive_force"), "N")
                    .describe(format!(
                        "Normal spring-damper force of fingertip {i}, first rows of K d + B \
                         d_dot, also while open: the contact stays closed only while it is not \
                         negative (event indicator)"
                    ))
                    .output(),
            ]
        })
        .collect()
}

impl PlantVariables {
    /// Declares every variable in value-reference order (the rates and indicators last, so
    /// that the others keep their value references), then the roles.
    pub(super) fn declare(
        builder: &mut Builder,
        configuration: &'static HandConfiguration,
    ) -> PlantVariables {
        let hand = &configuration.hand;
        let parameters = HandParameters::declare(builder, configuration, false);
        let torque = torque_signals(builder, hand, Direction::Input, &[]);
        let joints = JointSignals::declare(builder, hand, Direction::Output);
        let object = ObjectSignals::declare(builder, hand, Direction::Output);
        let coordinates = coordinate_outputs(builder, hand, "object", "Object coordinate");
        let contacts = ContactOutputs::declare(builder, hand);
        let rates = StateRates::declare(builder, hand, &torque);
        let contact_indicators = declare_contact_indicators(builder, hand);
        let mut variables = PlantVariables {
            configuration,
            parameters,
            torque,
            joints,
            object,
            coordinates,
            contacts,
            rates,
            contact_indicators,
            states: Vec::new(),
            slots: Vec::new(),
            output_roles: Roles::default(),
            known_roles: Roles::default(),
        };
        variables.states = variables.continuous_states();
        variables.slots = variables.slots();
        variables.assign_roles();
        variables
    }

    /// The continuous states in the order of the plant's state vector [phi, phi_dot, p_o, q_o,
    /// v_o, omega_o, psi] (`HandData::state_values`), each with its derivative.
    fn continuous_states(&self) -> Vec<(Real, Real)> {
        let (joints, object, rates) = (&self.joints, &self.object, &self.rates);
        let pairs = |states: &[Real], derivatives: &[Real]| -> Vec<(Real, Real)> {
            states
                .iter()
                .copied()
                .zip(derivatives.iter().copied())
                .collect()
        };
        let torsion: Vec<Real> = self.contacts.deformation.iter().map(|d| d[3]).collect();
        let torsion_rate: Vec<Real> = rates.deformation_rate.iter().map(|d| d[3]).collect();
        [
            pairs(&joints.position, &joints.velocity),
            pairs(&joints.velocity, &rates.joint_acceleration),
            pairs(&object.position, &object.velocity),
            pairs(&object.orientation, &rates.orientation_rate),
            pairs(&object.velocity, &rates.acceleration),
            pairs(&object.angular_velocity, &rates.angular_acceleration),
            pairs(&torsion, &torsion_rate),
        ]
        .concat()
    }

    /// Every Real output with its slot: the states and their derivatives, then per fingertip
    /// its deformation, deformation rate, contact force and indicators, then the coordinates.
    fn slots(&self) -> Vec<(Real, Slot)> {
        let mut slots = Vec::new();
        for (k, &(state, derivative)) in self.states.iter().enumerate() {
            slots.extend([(state, Slot::State(k)), (derivative, Slot::Rate(k))]);
        }
        for i in 0..self.contacts.deformation.len() {
            for k in 0..4 {
                slots.extend([
                    (self.contacts.deformation[i][k], Slot::Deformation(i, k)),
                    (
                        self.rates.deformation_rate[i][k],
                        Slot::DeformationRate(i, k),
                    ),
                    (self.contacts.force[i][k], Slot::ContactForce(i, k)),
                ]);
            }
            for (k, &handle) in self.contact_indicators[i].iter().enumerate() {
                slots.push((handle, Slot::Indicator(i, k)));
            }
        }
        for (r, &handle) in self.coordinates.iter().enumerate() {
            slots.push((handle, Slot::Coordinate(r)));
        }
        slots
    }

    /// Each output's first slot (assigned from the last, so the first stays), and the knowns.
    fn assign_roles(&mut self) {
        for &(handle, slot) in self.slots.iter().rev() {
            self.output_roles.assign(handle.0, slot);
        }
        for (j, handle) in self.torque.iter().enumerate() {
            self.known_roles.assign(handle.0, Known::Torque(j));
        }
        for (k, &(state, _)) in self.states.iter().enumerate().rev() {
            self.known_roles.assign(state.0, Known::State(k));
        }
    }

    /// Writes every Real output's value in `outputs`.
    pub(super) fn write_outputs(&self, outputs: &PlantOutputs, values: &mut Values) {
        for &(handle, slot) in &self.slots {
            values.set_real(handle, slot.read(outputs));
        }
    }

    /// Writes the contact flags `touching(i)` of the fingertips (0-based).
    pub(super) fn write_contacts(&self, values: &mut Values, touching: impl Fn(usize) -> bool) {
        for (i, &handle) in self.contacts.touching.iter().enumerate() {
            values.set_boolean(handle, touching(i));
        }
    }

    /// Adds the seed `direction` of the known `known` to the state and torque directions; none
    /// for a variable that is not a known.
    pub(super) fn seed(
        &self,
        known: u32,
        direction: f64,
        (state, torque): (&mut [f64], &mut [f64]),
    ) -> Option<()> {
        match self.known_roles.of(known)? {
            Known::State(k) => state[k] += direction,
            Known::Torque(j) => torque[j] += direction,
        }
        Some(())
    }

    /// The value of the Real output `unknown` in `outputs`; none for anything else.
    pub(super) fn output(&self, unknown: u32, outputs: &PlantOutputs) -> Option<f64> {
        Some(self.output_roles.of(unknown)?.read(outputs))
    }
}
