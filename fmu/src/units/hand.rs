//! `SoftFingerHand`: the plant alone (eqs. 1-19, 35, 38): finger joints with motors, soft
//! fingertips with unilateral contact and the rigid object. The joint torques are inputs held
//! over each communication step (zero-order hold).

use softfinger::plant::{PlantModel, PlantState};
use softfinger::{ContactLaw, Parameters};

use crate::declaration::{Boolean, Builder, Declaration, PerFinger, Real, Values};
use crate::unit::{BuildError, Environment, StepLimits, StepOutcome, Unit};
use crate::units::{PlantParameters, MAX_PERIODS_PER_STEP, PLANT_COUNTERS};

/// Durations are resolved exactly to this period / 2^40 (s): the paper's control period.
pub const BASE_PERIOD: f64 = 0.002;

/// The measurements the hand puts out, shared with the closed loop's declaration.
#[derive(Debug)]
pub struct HandOutputs {
    /// phi[i], motor angle (rad).
    pub angle: PerFinger<Real>,
    /// phi_dot[i], motor velocity (rad/s).
    pub angular_velocity: PerFinger<Real>,
    /// x_f[i], fingertip joint position D phi (m).
    pub finger_position: PerFinger<Real>,
    /// d[i], fingertip deformation (m).
    pub deformation: PerFinger<Real>,
    /// f_c[i], contact force on the object along +x (N).
    pub contact_force: PerFinger<Real>,
    /// contact[i], whether fingertip i touches the object.
    pub contact: PerFinger<Boolean>,
    /// x_o, object position (m).
    pub object_position: Real,
    /// v_o, object velocity (m/s).
    pub object_velocity: Real,
    /// a_o, object acceleration (m/s^2).
    pub object_acceleration: Real,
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
    pub fn write(&self, plant: &PlantModel, state: &PlantState, values: &mut Values) {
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

/// The hand's variables.
#[derive(Debug)]
pub struct HandVariables {
    plant: PlantParameters,
    /// tau[i], joint torque input (N m).
    torque: PerFinger<Real>,
    outputs: HandOutputs,
}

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
    type Data = PlantState;

    const COUNTERS: &'static [(&'static str, u64)] = &PLANT_COUNTERS;

    fn declare(_: &()) -> (Declaration, HandVariables) {
        let defaults = Parameters::paper_case_a();
        let mut builder = Builder::default();
        let variables = HandVariables {
            plant: PlantParameters::declare(&mut builder, &defaults),
            torque: builder.per_finger(|b, i| {
                b.real(format!("tau[{i}]"), "N.m")
                    .describe(format!(
                        "Joint torque of the motor of finger {i}, held over the step"
                    ))
                    .input(0.0)
            }),
            outputs: HandOutputs::declare(&mut builder),
        };
        let declaration = builder.finish(
            "SoftFingerHand",
            "Planar two-finger hand with motors, soft fingertips (unilateral spring-damper \
             contact) and a rigid object: the plant of the soft-fingertip manipulation system",
            "B.-H. Kim, Motion Analysis of Soft-Fingertip Manipulation Tasks: Sec. 4.1, Fig. 3, \
             eqs. (1)-(19), (35), (38)",
        );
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

    fn initial_data(model: &HandModel) -> PlantState {
        model.plant.initial_state(&model.parameters)
    }

    /// The plant advances in pieces of at most the base period: its work grows with the step.
    fn step_limits(_model: &HandModel) -> Option<StepLimits> {
        Some(StepLimits {
            period: BASE_PERIOD,
            max_periods: Some(MAX_PERIODS_PER_STEP),
        })
    }

    fn evaluate(
        variables: &HandVariables,
        model: &HandModel,
        data: &mut PlantState,
        values: &mut Values,
        _time: f64,
    ) {
        variables.outputs.write(&model.plant, data, values);
    }

    fn step(
        variables: &HandVariables,
        model: &HandModel,
        data: &mut PlantState,
        values: &Values,
        _time: f64,
        step: f64,
    ) -> Result<StepOutcome, String> {
        for (i, &torque) in variables.torque.iter().enumerate() {
            model.plant.set_torque(data, i, values.real(torque));
        }
        model
            .plant
            .advance(data, step)
            .map(|()| StepOutcome::Completed)
            .map_err(|e| e.to_string())
    }
}
