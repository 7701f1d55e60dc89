//! `SoftFingerHand`: the plant alone (eqs. 1-19, 35, 38): finger joints with motors, soft
//! fingertips with unilateral contact and the rigid object. The joint torques are inputs held
//! over each communication step (zero-order hold). Co-Simulation and Model Exchange: the
//! continuous states are the plant's [x_f, v_f, x_o, v_o], their derivatives the exact rate of
//! the plant within its contact set, and four event indicators locate contact changes.

use softfinger::plant::{PlantData, PlantModel};
use softfinger::{ContactLaw, Parameters};

use crate::declaration::{
    Boolean, Builder, Capabilities, Declaration, PerFinger, Real, Roles, Values, FINGERS,
};
use crate::unit::{
    BuildError, DataContext, Environment, ModelContext, ModelExchange, StepLimits, StepOutcome,
    Unit,
};
use crate::units::{PlantParameters, MAX_PERIODS_PER_STEP, PLANT_COUNTERS};

/// Durations are resolved exactly to this period / 2^40 (s): the paper's control period.
pub const BASE_PERIOD: f64 = 0.002;

/// Nominal magnitude of the position states (m): the scale of the paper's fingertip offsets
/// and object motion, centimetres. Integrators scale their absolute tolerance by it.
const NOMINAL_POSITION: f64 = 0.01;
/// Nominal magnitude of the velocity states (m/s).
const NOMINAL_VELOCITY: f64 = 0.01;

/// The measurements the hand puts out, shared with the closed loop's declaration.
#[derive(Debug)]
pub struct HandOutputs {
    /// `phi[i]`, motor angle (rad).
    pub angle: PerFinger<Real>,
    /// `phi_dot[i]`, motor velocity (rad/s).
    pub angular_velocity: PerFinger<Real>,
    /// `x_f[i]`, fingertip joint position D phi (m).
    pub finger_position: PerFinger<Real>,
    /// `d[i]`, fingertip deformation (m).
    pub deformation: PerFinger<Real>,
    /// `f_c[i]`, contact force on the object along +x (N).
    pub contact_force: PerFinger<Real>,
    /// `contact[i]`, whether fingertip i touches the object.
    pub contact: PerFinger<Boolean>,
    /// x_o, object position (m).
    pub object_position: Real,
    /// v_o, object velocity (m/s).
    pub object_velocity: Real,
    /// a_o, object acceleration (m/s^2).
    pub object_acceleration: Real,
}

/// Declares the joint torque inputs `tau[i]` (N m), held over a step.
pub fn declare_torques(builder: &mut Builder) -> PerFinger<Real> {
    builder.per_finger(|b, i| {
        b.real(format!("tau[{i}]"), "N.m")
            .describe(format!(
                "Joint torque of the motor of finger {i}, held over the step"
            ))
            .input(0.0)
    })
}

impl HandOutputs {
    /// Declares the plant's outputs; none depends directly on an input.
    pub fn declare(builder: &mut Builder) -> Self {
        HandOutputs {
            object_position: builder
                .real("x_o", "m")
                .describe("Object position along x")
                .output(),
            object_velocity: builder
                .real("v_o", "m/s")
                .describe("Object velocity along x")
                .output(),
            object_acceleration: builder
                .real("a_o", "m/s2")
                .describe("Object acceleration, sum of the contact forces over m_o, eq. (35)")
                .output(),
            finger_position: builder.per_finger(|b, i| {
                b.real(format!("x_f[{i}]"), "m")
                    .describe(format!("Fingertip joint position of finger {i}, x = D phi"))
                    .output()
            }),
            angle: builder.per_finger(|b, i| {
                b.real(format!("phi[{i}]"), "rad")
                    .describe(format!("Motor angle of finger {i}"))
                    .output()
            }),
            angular_velocity: builder.per_finger(|b, i| {
                b.real(format!("phi_dot[{i}]"), "rad/s")
                    .describe(format!("Motor angular velocity of finger {i}"))
                    .output()
            }),
            deformation: builder.per_finger(|b, i| {
                b.real(format!("d[{i}]"), "m")
                    .describe(format!(
                        "Deformation of fingertip {i}, d = x_f - x_o - Delta, eq. (3)"
                    ))
                    .output()
            }),
            contact_force: builder.per_finger(|b, i| {
                b.real(format!("f_c[{i}]"), "N")
                    .describe(format!(
                        "Force of fingertip {i} on the object along +x, eq. (2); 0 when open"
                    ))
                    .output()
            }),
            contact: builder.per_finger(|b, i| {
                b.boolean(format!("contact[{i}]"))
                    .describe(format!(
                        "Whether fingertip {i} touches the object (unilateral contact)"
                    ))
                    .output()
            }),
        }
    }

    /// Writes the outputs of `plant` in `state`.
    pub fn write(&self, plant: &PlantModel, state: &PlantData, values: &mut Values) {
        let (object_position, object_velocity) = plant.object_motion(state);
        values.set_real(self.object_position, object_position);
        values.set_real(self.object_velocity, object_velocity);
        values.set_real(self.object_acceleration, plant.object_acceleration(state));
        for i in 0..plant.finger_count() {
            let (position, velocity) = plant.finger_motion(state, i);
            let transmission = plant.transmission(i);
            values.set_real(self.finger_position[i], position);
            values.set_real(self.angle[i], position / transmission);
            values.set_real(self.angular_velocity[i], velocity / transmission);
            values.set_real(self.deformation[i], plant.deformation_of(state, i).0);
            values.set_real(self.contact_force[i], plant.contact_force(state, i));
            values.set_boolean(self.contact[i], plant.in_contact(state, i));
        }
    }
}

/// What a variable of the hand is, for its Jacobian row (an output) or column (a state or an
/// input); fingers 0-based.
#[derive(Clone, Copy, Debug)]
enum Role {
    ObjectPosition,
    ObjectVelocity,
    ObjectAcceleration,
    FingerPosition(usize),
    FingerVelocity(usize),
    FingerAcceleration(usize),
    Angle(usize),
    AngularVelocity(usize),
    Deformation(usize),
    ContactForce(usize),
    Compression(usize),
    CompressiveForce(usize),
    Torque(usize),
}

/// The hand's variables.
#[derive(Debug)]
pub struct HandVariables {
    plant: PlantParameters,
    /// tau[i], joint torque input (N m).
    torque: PerFinger<Real>,
    outputs: HandOutputs,
    /// v_f[i], fingertip joint velocity D phi_dot (m/s): a continuous state.
    finger_velocity: PerFinger<Real>,
    /// a_f[i], fingertip joint acceleration (m/s^2): the derivative of v_f[i], directly
    /// dependent on tau[i].
    finger_acceleration: PerFinger<Real>,
    /// The contact indicators of fingertip i: its compression (m) and its compressive
    /// spring-damper force (N), in the plant's order (see `PlantModel::contact_indicators`).
    contact_indicators: PerFinger<[Real; 2]>,
    /// The role of every Real variable above.
    roles: Roles<Role>,
}

impl HandVariables {
    /// The role of each Real variable.
    fn assign_roles(&mut self) {
        let outputs = &self.outputs;
        let mut roles = Roles::default();
        roles.assign(outputs.object_position.0, Role::ObjectPosition);
        roles.assign(outputs.object_velocity.0, Role::ObjectVelocity);
        roles.assign(outputs.object_acceleration.0, Role::ObjectAcceleration);
        for i in 0..FINGERS {
            for (handle, role) in [
                (outputs.finger_position[i], Role::FingerPosition(i)),
                (self.finger_velocity[i], Role::FingerVelocity(i)),
                (self.finger_acceleration[i], Role::FingerAcceleration(i)),
                (outputs.angle[i], Role::Angle(i)),
                (outputs.angular_velocity[i], Role::AngularVelocity(i)),
                (outputs.deformation[i], Role::Deformation(i)),
                (outputs.contact_force[i], Role::ContactForce(i)),
                (self.contact_indicators[i][0], Role::Compression(i)),
                (self.contact_indicators[i][1], Role::CompressiveForce(i)),
                (self.torque[i], Role::Torque(i)),
            ] {
                roles.assign(handle.0, role);
            }
        }
        self.roles = roles;
    }

    /// The Jacobian row of the Real output `output` over the augmented state z = [x_f (n), v_f
    /// (n), x_o, v_o, u (n), 1] in the state's contact set, exact: within a contact set every
    /// output is linear in z. With e_k the unit row of entry k and, for fingertip i, side_i = +1
    /// on the left and -1 on the right, the rows are
    /// - x_o, v_o, x_f[i], v_f[i]: e_x_o, e_v_o, e_x_f,i, e_v_f,i;
    /// - phi[i] = x_f,i / D_i, phi_dot[i] = v_f,i / D_i: e_x_f,i / D_i, e_v_f,i / D_i;
    /// - d[i] = x_f,i - x_o - Delta_i (eq. 3): e_x_f,i - e_x_o;
    /// - f_c[i] = K_i d_i + B_i d_i' while touching, 0 while open (eq. 2): the sum of
    ///   K_i (e_x_f,i - e_x_o) and B_i (e_v_f,i - e_v_o), or zero;
    /// - compression[i] = side_i d_i, compressive_force[i] = side_i (K_i d_i + B_i d_i'): side_i
    ///   times the rows of d[i] and of the touching f_c[i], in either contact set;
    /// - a_o and a_f[i], the derivatives of v_o and v_f,i: their rows of the generator M_set of
    ///   z' = M_set z (eqs. 15, 16, 35, 38), which holds the inputs' 1 / m*_i.
    ///
    /// None for anything that is not a Real output.
    fn output_row(&self, model: &HandModel, data: &PlantData, output: u32) -> Option<Vec<f64>> {
        let plant = &model.plant;
        let layout = plant.layout();
        let mut row = vec![0.0; layout.dimension()];
        let generator_row = |row: &mut [f64], index: usize| {
            let generator = plant.generator_in(data);
            for (entry, value) in row.iter_mut().zip(generator.row(index).iter()) {
                *entry = *value;
            }
        };
        let side = |i: usize| model.parameters.object.contacts[i].side.sign();
        match self.roles.of(output)? {
            Role::ObjectPosition => row[layout.object_position()] = 1.0,
            Role::ObjectVelocity => row[layout.object_velocity()] = 1.0,
            Role::ObjectAcceleration => generator_row(&mut row, layout.object_velocity()),
            Role::FingerPosition(i) => row[layout.finger_position(i)] = 1.0,
            Role::FingerVelocity(i) => row[layout.finger_velocity(i)] = 1.0,
            Role::FingerAcceleration(i) => generator_row(&mut row, layout.finger_velocity(i)),
            Role::Angle(i) => row[layout.finger_position(i)] = 1.0 / plant.transmission(i),
            Role::AngularVelocity(i) => {
                row[layout.finger_velocity(i)] = 1.0 / plant.transmission(i)
            }
            Role::Deformation(i) => deformation_row(plant, i, &mut row, 1.0),
            Role::ContactForce(i) if plant.in_contact(data, i) => {
                force_row(plant, i, &mut row, 1.0)
            }
            Role::ContactForce(_) => {}
            Role::Compression(i) => deformation_row(plant, i, &mut row, side(i)),
            Role::CompressiveForce(i) => force_row(plant, i, &mut row, side(i)),
            Role::Torque(_) => return None,
        }
        Some(row)
    }

    /// Holds the torque inputs in the plant state.
    fn hold_torques(&self, plant: &PlantModel, state: &mut PlantData, values: &Values) {
        for (i, &torque) in self.torque.iter().enumerate() {
            plant.set_torque(state, i, values.real(torque));
        }
    }
}

/// `row` <- `scale` times the row of d_i = x_f,i - x_o - Delta_i.
fn deformation_row(plant: &PlantModel, i: usize, row: &mut [f64], scale: f64) {
    let layout = plant.layout();
    row[layout.finger_position(i)] = scale;
    row[layout.object_position()] = -scale;
}

/// `row` <- `scale` times the row of the spring-damper force K_i d_i + B_i d_i'.
fn force_row(plant: &PlantModel, i: usize, row: &mut [f64], scale: f64) {
    let layout = plant.layout();
    let (stiffness, damping) = plant.contact_constants(i);
    deformation_row(plant, i, row, scale * stiffness);
    row[layout.finger_velocity(i)] = scale * damping;
    row[layout.object_velocity()] = -scale * damping;
}

/// v_f[i] and a_f[i], the continuous state and the derivative that are not outputs of the
/// hand's other declarations; a_f[i] depends directly on `torque[i]`.
fn declare_finger_rates(
    builder: &mut Builder,
    torque: &PerFinger<Real>,
) -> (PerFinger<Real>, PerFinger<Real>) {
    let finger_velocity = builder.per_finger(|b, i| {
        b.real(format!("v_f[{i}]"), "m/s")
            .describe(format!("Fingertip joint velocity of finger {i}, D phi_dot"))
            .output()
    });
    let finger_acceleration = builder.per_finger(|b, i| {
        b.real(format!("a_f[{i}]"), "m/s2")
            .describe(format!(
                "Fingertip joint acceleration of finger {i}, (tau/D - f_c) / m*: depends \
                 directly on tau[{i}]"
            ))
            .depends_on(&[torque[i.index].0])
            .output()
    });
    (finger_velocity, finger_acceleration)
}

/// The two event indicators of each fingertip.
fn declare_contact_indicators(builder: &mut Builder) -> PerFinger<[Real; 2]> {
    builder.per_finger(|b, i| {
        [
            b.real(format!("compression[{i}]"), "m")
                .describe(format!(
                    "Compression of fingertip {i}, its deformation toward the object: the \
                     contact can be closed only while it is positive (event indicator)"
                ))
                .output(),
            b.real(format!("compressive_force[{i}]"), "N")
                .describe(format!(
                    "Compressive spring-damper force of fingertip {i}, K d + B d' toward the \
                     object, also while open: the contact stays closed only while it is not \
                     negative (event indicator)"
                ))
                .output(),
        ]
    })
}

/// Number of continuous states: x_f, v_f per finger, x_o, v_o.
const STATES: usize = 2 * FINGERS + 2;

/// The hand's model: the plant with its propagators and the parameters for its initial state.
#[derive(Debug)]
pub struct HandModel {
    plant: PlantModel,
    parameters: Parameters,
}

/// The `SoftFingerHand` unit.
#[derive(Debug)]
pub struct SoftFingerHand;

impl Unit for SoftFingerHand {
    type Configuration = ();
    type Variables = HandVariables;
    type Model = HandModel;
    type Data = PlantData;

    const COUNTERS: &'static [(&'static str, u64)] = &PLANT_COUNTERS;

    fn declare(_: &()) -> (Declaration, HandVariables) {
        let defaults = Parameters::paper_case_a();
        let mut builder = Builder::default();
        let plant = PlantParameters::declare(&mut builder, &defaults);
        let torque = declare_torques(&mut builder);
        let outputs = HandOutputs::declare(&mut builder);
        // Declared last, so the other variables keep their value references.
        let (finger_velocity, finger_acceleration) = declare_finger_rates(&mut builder, &torque);
        let contact_indicators = declare_contact_indicators(&mut builder);
        let mut variables = HandVariables {
            contact_indicators,
            plant,
            torque,
            outputs,
            finger_velocity,
            finger_acceleration,
            roles: Roles::default(),
        };
        variables.assign_roles();
        let declaration = builder
            .finish(
                "SoftFingerHand",
                "Planar two-finger hand with motors, soft fingertips (unilateral spring-damper \
                 contact) and a rigid object: the plant of the soft-fingertip manipulation system",
                "B.-H. Kim, Motion Analysis of Soft-Fingertip Manipulation Tasks: Sec. 4.1, Fig. \
                 3, eqs. (1)-(19), (35), (38)",
            )
            .with_capabilities(Capabilities {
                directional_derivatives: true,
                ..Capabilities::SIMULATION
            });
        (declaration, variables)
    }

    fn build(
        variables: &HandVariables,
        values: &Values,
        _environment: &Environment,
    ) -> Result<HandModel, BuildError> {
        let mut parameters = Parameters::paper_case_a();
        variables.plant.apply(values, &mut parameters);
        let plant = PlantModel::new(&parameters, ContactLaw::Unilateral, BASE_PERIOD)?;
        Ok(HandModel { plant, parameters })
    }

    fn initial_data(model: &HandModel) -> PlantData {
        model.plant.initial_state(&model.parameters)
    }

    /// The plant advances in pieces of at most the base period: its work grows with the step.
    fn step_limits(_model: &HandModel) -> Option<StepLimits> {
        Some(StepLimits {
            period: BASE_PERIOD,
            max_periods: Some(MAX_PERIODS_PER_STEP),
        })
    }

    /// The outputs for the current state and torques (a_f feeds the torque through).
    fn evaluate(model: &ModelContext<Self>, data: &mut DataContext<Self>) {
        let ModelContext { variables, model } = *model;
        let DataContext { data, values, .. } = data;
        variables.hold_torques(&model.plant, data, values);
        variables.outputs.write(&model.plant, data, values);
        let mut rate = [0.0; STATES];
        model.plant.continuous_rate(data, &mut rate);
        let mut indicators = [0.0; 2 * FINGERS];
        model.plant.contact_indicators(data, &mut indicators);
        for (handles, values_of_finger) in variables
            .contact_indicators
            .iter()
            .zip(indicators.chunks(2))
        {
            for (&handle, &value) in handles.iter().zip(values_of_finger) {
                values.set_real(handle, value);
            }
        }
        let layout = model.plant.layout();
        for i in 0..model.plant.finger_count() {
            let (_, velocity) = model.plant.finger_motion(data, i);
            values.set_real(variables.finger_velocity[i], velocity);
            values.set_real(
                variables.finger_acceleration[i],
                rate[layout.finger_velocity(i)],
            );
        }
    }

    fn step(
        model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        step: f64,
    ) -> Result<StepOutcome, String> {
        let ModelContext { variables, model } = *model;
        let DataContext { data, values, .. } = data;
        variables.hold_torques(&model.plant, data, values);
        model
            .plant
            .advance(data, step)
            .map(|()| StepOutcome::Completed)
            .map_err(|e| e.to_string())
    }
    /// The plant's continuous states in its own order, [x_f, v_f, x_o, v_o], each with its
    /// derivative variable, and two contact indicators per fingertip.
    fn model_exchange(variables: &HandVariables) -> Option<ModelExchange> {
        let outputs = &variables.outputs;
        let positions =
            (0..FINGERS).map(|i| (outputs.finger_position[i].0, variables.finger_velocity[i].0));
        let velocities = (0..FINGERS).map(|i| {
            (
                variables.finger_velocity[i].0,
                variables.finger_acceleration[i].0,
            )
        });
        let object = [
            (outputs.object_position.0, outputs.object_velocity.0),
            (outputs.object_velocity.0, outputs.object_acceleration.0),
        ];
        Some(ModelExchange {
            states: positions.chain(velocities).chain(object).collect(),
            event_indicators: variables
                .contact_indicators
                .iter()
                .flatten()
                .map(|handle| handle.0)
                .collect(),
            directional_derivatives: true,
        })
    }

    fn continuous_states(model: &ModelContext<Self>, data: &DataContext<Self>, states: &mut [f64]) {
        let count = model.model.plant.continuous_state_count();
        states.copy_from_slice(&data.data.values()[..count]);
    }

    fn set_continuous_states(
        model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        states: &[f64],
    ) -> Result<(), String> {
        model.model.plant.set_continuous_states(data.data, states);
        Ok(())
    }

    fn derivatives(
        model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        derivatives: &mut [f64],
    ) {
        let ModelContext { variables, model } = *model;
        variables.hold_torques(&model.plant, data.data, &data.values);
        model.plant.continuous_rate(data.data, derivatives);
    }

    fn event_indicators(
        model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        indicators: &mut [f64],
    ) {
        model.model.plant.contact_indicators(data.data, indicators);
    }

    fn nominals(model: &ModelContext<Self>, nominals: &mut [f64]) {
        let layout = model.model.plant.layout();
        nominals.fill(NOMINAL_POSITION);
        for i in 0..FINGERS {
            nominals[layout.finger_velocity(i)] = NOMINAL_VELOCITY;
        }
        nominals[layout.object_velocity()] = NOMINAL_VELOCITY;
    }

    /// Between contact events every Real output is linear in the augmented state z = [x_f, v_f,
    /// x_o, v_o, u = tau / D] (`HandVariables::output_row`), in both interfaces: d output / d
    /// state is the row's entry, d output / d `tau[i]` the entry of u_i over D_i.
    fn partial_derivative(
        model: &ModelContext<Self>,
        data: &DataContext<Self>,
        unknown: u32,
        known: u32,
    ) -> Option<f64> {
        let ModelContext { variables, model } = *model;
        let row = variables.output_row(model, data.data, unknown)?;
        let plant = &model.plant;
        let layout = plant.layout();
        let (index, scale) = match variables.roles.of(known)? {
            Role::ObjectPosition => (layout.object_position(), 1.0),
            Role::ObjectVelocity => (layout.object_velocity(), 1.0),
            Role::FingerPosition(i) => (layout.finger_position(i), 1.0),
            Role::FingerVelocity(i) => (layout.finger_velocity(i), 1.0),
            Role::Torque(i) => (layout.input(i), 1.0 / plant.transmission(i)),
            _ => return None,
        };
        Some(row[index] * scale)
    }

    fn update_discrete_states(model: &ModelContext<Self>, data: &mut DataContext<Self>) {
        model.model.plant.update_contact_set(data.data);
    }
}
