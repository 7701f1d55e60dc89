//! `SoftFingerController`: the dynamic manipulation controller of eq. (33) as a sampled unit.
//!
//! It samples at its own instants k T_c (counted from the start time), whatever communication
//! step the master uses, and holds tau in between. At a sample instant the outputs follow the
//! inputs set at that instant (direct feedthrough), computed from the memory as it was before
//! the sample, so repeated gets give the same values; the memory is committed once, when the
//! step leaves that instant. Sample instants strictly inside a communication step use the
//! inputs held from the step's start.

use serde::{Deserialize, Serialize};
use softfinger::controller::derivative::SampleInput;
use softfinger::controller::{ControllerModel, ControllerState, Measurement};
use softfinger::trajectory::Reference;
use softfinger::Parameters;

use crate::declaration::{
    Boolean, Builder, Capabilities, Declaration, PerFinger, Real, Roles, Values, FINGERS,
};
use crate::unit::{
    BuildError, DataContext, Environment, ModelContext, StepLimits, StepOutcome, Unit,
    SHORTEST_STEP,
};
use crate::units::{ContactParameters, ControlParameters, FingerParameters, MAX_PERIODS_PER_STEP};

/// A time counts as sample instant k when it is within this share of T_c of k T_c.
const INSTANT_TOLERANCE: f64 = 1e-9;

/// The measured inputs of eq. (33).
#[derive(Debug)]
struct MeasurementInputs {
    /// x_o, measured object position (m).
    object_position: Real,
    /// v_o, measured object velocity (m/s).
    object_velocity: Real,
    /// phi_dot[i], measured motor velocity (rad/s).
    angular_velocity: PerFinger<Real>,
    /// f_c[i], measured contact force on the object (N).
    contact_force: PerFinger<Real>,
    /// contact[i], whether fingertip i touches the object.
    in_contact: PerFinger<Boolean>,
}

/// The desired object motion, inputs of eq. (33).
#[derive(Debug)]
struct ReferenceInputs {
    /// x_d, desired object position (m).
    position: Real,
    /// v_d, desired object velocity (m/s).
    velocity: Real,
    /// a_d, desired object acceleration (m/s^2).
    acceleration: Real,
}

/// What the controller puts out, held from one sample to the next.
#[derive(Debug)]
struct CommandOutputs {
    /// tau[i], commanded joint torque (N m).
    torque: PerFinger<Real>,
    /// tau_gamma[i], gamma compensation inside tau (N m).
    tau_gamma: PerFinger<Real>,
    /// e_o, tracking error x_d - x_o at the latest sample (m).
    tracking_error: Real,
}

/// What a variable of the controller is to its partial derivatives: an output of eq. (33) (an
/// unknown) or the input of eq. (33) it feeds (a known); fingers 0-based.
#[derive(Clone, Copy, Debug)]
enum Role {
    Output(Output),
    Input(SampleInput),
}

/// An output of eq. (33).
#[derive(Clone, Copy, Debug)]
enum Output {
    Torque(usize),
    TauGamma(usize),
    TrackingError,
}

/// The controller's variables.
#[derive(Debug)]
pub struct ControllerVariables {
    contact: ContactParameters,
    fingers: FingerParameters,
    control: ControlParameters,
    measurement: MeasurementInputs,
    reference: ReferenceInputs,
    command: CommandOutputs,
    /// The role of every Real input and output.
    roles: Roles<Role>,
}

/// The controller and the fingers' transmissions D_i (m/rad) to turn phi_dot into fingertip
/// velocities.
#[derive(Debug)]
pub struct ControllerUnitModel {
    controller: ControllerModel,
    transmission: PerFinger<f64>,
}

/// What the controller puts out from one sample until the next.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct HeldOutputs {
    /// tau[i] (N m).
    torque: PerFinger<f64>,
    /// tau_gamma[i] (N m).
    tau_gamma: PerFinger<f64>,
    /// e_o (m).
    tracking_error: f64,
}

/// The controller's state between communication points.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerData {
    /// Memory after the latest committed sample.
    memory: ControllerState,
    /// Index k of the latest committed sample; none before the first.
    committed_sample: Option<u64>,
    /// Outputs of the latest committed sample.
    held: HeldOutputs,
}

impl ControllerUnitModel {
    /// The sample index k when `time` (s) is a sample instant k T_c.
    fn sample_instant(&self, time: f64) -> Option<u64> {
        let period = self.controller.period();
        let index = (time / period).round();
        let on_instant = (time - index * period).abs() <= INSTANT_TOLERANCE * period;
        (on_instant && index >= 0.0).then_some(index as u64)
    }

    /// Eq. (33) for the inputs in `values`, updating `memory`.
    fn sample(
        &self,
        variables: &ControllerVariables,
        memory: &mut ControllerState,
        values: &Values,
    ) -> HeldOutputs {
        let inputs = &variables.measurement;
        let finger_velocity: PerFinger<f64> =
            std::array::from_fn(|i| self.transmission[i] * values.real(inputs.angular_velocity[i]));
        let contact_force: PerFinger<f64> =
            std::array::from_fn(|i| values.real(inputs.contact_force[i]));
        let in_contact = inputs.contact_flags(values);
        let measurement = Measurement {
            object_position: values.real(inputs.object_position),
            object_velocity: values.real(inputs.object_velocity),
            finger_velocity: &finger_velocity,
            contact_force: &contact_force,
            in_contact: &in_contact,
        };
        let reference = Reference {
            position: values.real(variables.reference.position),
            velocity: values.real(variables.reference.velocity),
            acceleration: values.real(variables.reference.acceleration),
        };
        let mut held = HeldOutputs::default();
        let output = self.controller.compute(
            memory,
            &measurement,
            &reference,
            &mut held.torque,
            &mut held.tau_gamma,
        );
        held.tracking_error = output.tracking_error;
        held
    }

    /// d(the input of eq. (33) that a Real input feeds) / d(that Real input): D_j for
    /// phi_dot[j] (the controller reads D_j phi_dot_j), 1 for the others.
    fn input_scale(&self, input: SampleInput) -> f64 {
        match input {
            SampleInput::FingerVelocity(j) => self.transmission[j],
            _ => 1.0,
        }
    }

    /// Whether `time` (s) is a sample instant whose sample is not committed yet: the outputs
    /// then follow the inputs.
    fn sampling(&self, data: &ControllerData, time: f64) -> bool {
        self.sample_instant(time)
            .is_some_and(|index| data.committed_sample != Some(index))
    }

    /// Takes sample `index` with the inputs in `values` and keeps it.
    fn commit(
        &self,
        variables: &ControllerVariables,
        data: &mut ControllerData,
        values: &Values,
        index: u64,
    ) {
        data.held = self.sample(variables, &mut data.memory, values);
        data.committed_sample = Some(index);
    }
}

impl MeasurementInputs {
    fn declare(builder: &mut Builder) -> Self {
        MeasurementInputs {
            object_position: builder
                .real("x_o", "m")
                .describe("Measured object position")
                .input(0.0),
            object_velocity: builder
                .real("v_o", "m/s")
                .describe("Measured object velocity")
                .input(0.0),
            angular_velocity: builder.per_finger(|b, i| {
                b.real(format!("phi_dot[{i}]"), "rad/s")
                    .describe(format!("Measured motor angular velocity of finger {i}"))
                    .input(0.0)
            }),
            contact_force: builder.per_finger(|b, i| {
                b.real(format!("f_c[{i}]"), "N")
                    .describe(format!(
                        "Measured force of fingertip {i} on the object along +x"
                    ))
                    .input(0.0)
            }),
            in_contact: builder.per_finger(|b, i| {
                b.boolean(format!("contact[{i}]"))
                    .describe(format!("Whether fingertip {i} touches the object"))
                    .input(false)
            }),
        }
    }

    /// The contact flags as set.
    fn contact_flags(&self, values: &Values) -> PerFinger<bool> {
        std::array::from_fn(|i| values.boolean(self.in_contact[i]))
    }
}

impl ReferenceInputs {
    fn declare(builder: &mut Builder) -> Self {
        ReferenceInputs {
            position: builder
                .real("x_d", "m")
                .describe("Desired object position")
                .input(0.0),
            velocity: builder
                .real("v_d", "m/s")
                .describe("Desired object velocity")
                .input(0.0),
            acceleration: builder
                .real("a_d", "m/s2")
                .describe("Desired object acceleration")
                .input(0.0),
        }
    }
}

impl CommandOutputs {
    /// Declares the outputs, tau and tau_gamma depending on every input declared before them.
    fn declare(builder: &mut Builder, reference: &ReferenceInputs, object_position: Real) -> Self {
        let inputs = builder.inputs();
        CommandOutputs {
            torque: builder.per_finger(|b, i| {
                b.real(format!("tau[{i}]"), "N.m")
                    .describe(format!(
                        "Joint torque command for finger {i}, eq. (33), held over T_c"
                    ))
                    .depends_on(&inputs)
                    .output()
            }),
            tau_gamma: builder.per_finger(|b, i| {
                b.real(format!("tau_gamma[{i}]"), "N.m")
                    .describe(format!(
                        "Gamma compensation contained in tau[{i}] (per gamma_mode)"
                    ))
                    .depends_on(&inputs)
                    .output()
            }),
            tracking_error: builder
                .real("e_o", "m")
                .describe("Tracking error x_d - x_o at the latest sample")
                .depends_on(&[reference.position.0, object_position.0])
                .output(),
        }
    }

    /// Writes `held`.
    fn write(&self, held: &HeldOutputs, values: &mut Values) {
        for i in 0..FINGERS {
            values.set_real(self.torque[i], held.torque[i]);
            values.set_real(self.tau_gamma[i], held.tau_gamma[i]);
        }
        values.set_real(self.tracking_error, held.tracking_error);
    }
}

impl ControllerVariables {
    /// The role of each Real input and output.
    fn roles(&self) -> Roles<Role> {
        let (measurement, reference) = (&self.measurement, &self.reference);
        let command = &self.command;
        let mut roles = Roles::default();
        for (handle, input) in [
            (measurement.object_position, SampleInput::ObjectPosition),
            (measurement.object_velocity, SampleInput::ObjectVelocity),
            (reference.position, SampleInput::DesiredPosition),
            (reference.velocity, SampleInput::DesiredVelocity),
            (reference.acceleration, SampleInput::DesiredAcceleration),
        ] {
            roles.assign(handle.0, Role::Input(input));
        }
        roles.assign(
            command.tracking_error.0,
            Role::Output(Output::TrackingError),
        );
        for i in 0..FINGERS {
            for (handle, role) in [
                (
                    measurement.angular_velocity[i],
                    Role::Input(SampleInput::FingerVelocity(i)),
                ),
                (
                    measurement.contact_force[i],
                    Role::Input(SampleInput::ContactForce(i)),
                ),
                (command.torque[i], Role::Output(Output::Torque(i))),
                (command.tau_gamma[i], Role::Output(Output::TauGamma(i))),
            ] {
                roles.assign(handle.0, role);
            }
        }
        roles
    }
}

/// The `SoftFingerController` unit.
#[derive(Debug)]
pub struct SoftFingerController;

impl Unit for SoftFingerController {
    type Configuration = ();
    type Variables = ControllerVariables;
    type Model = ControllerUnitModel;
    type Data = ControllerData;

    const COUNTERS: &'static [(&'static str, u64)] = &[("committed_sample", u64::MAX)];

    fn declare(_: &()) -> (Declaration, ControllerVariables) {
        let defaults = Parameters::paper_case_a();
        let mut builder = Builder::default();
        let contact = ContactParameters::declare(&mut builder, &defaults);
        let fingers = FingerParameters::declare(&mut builder, &defaults);
        let control = ControlParameters::declare(&mut builder, &defaults);
        let measurement = MeasurementInputs::declare(&mut builder);
        let reference = ReferenceInputs::declare(&mut builder);
        let command =
            CommandOutputs::declare(&mut builder, &reference, measurement.object_position);
        let mut variables = ControllerVariables {
            contact,
            fingers,
            control,
            measurement,
            reference,
            command,
            roles: Roles::default(),
        };
        variables.roles = variables.roles();
        let declaration = builder
            .finish(
                "SoftFingerController",
                "Dynamic manipulation controller of eq. (33), sampled every T_c with zero-order \
                 hold on tau, with the gamma compensation selected by gamma_mode",
                "B.-H. Kim, Motion Analysis of Soft-Fingertip Manipulation Tasks: Sec. 3, eqs. \
                 (20)-(34), Fig. 2 (controller)",
            )
            .with_capabilities(Capabilities {
                directional_derivatives: true,
                ..Capabilities::SIMULATION
            });
        (declaration, variables)
    }

    fn build(
        variables: &ControllerVariables,
        values: &Values,
        _environment: &Environment,
    ) -> Result<ControllerUnitModel, BuildError> {
        let mut parameters = Parameters::paper_case_a();
        variables.contact.apply(values, &mut parameters);
        variables.fingers.apply(values, &mut parameters);
        variables.control.apply(values, &mut parameters)?;
        parameters.validate()?;
        Ok(ControllerUnitModel {
            controller: ControllerModel::new(&parameters),
            transmission: std::array::from_fn(|i| parameters.fingers[i].transmission),
        })
    }

    fn initial_data(model: &ControllerUnitModel) -> ControllerData {
        ControllerData {
            memory: model.controller.initial_state(),
            committed_sample: None,
            held: HeldOutputs::default(),
        }
    }

    fn step_limits(model: &ControllerUnitModel) -> Option<StepLimits> {
        Some(StepLimits {
            period: model.controller.period(),
            max_periods: Some(MAX_PERIODS_PER_STEP),
        })
    }

    /// With a committed sample, so that a restored one is checked.
    fn reference_data(model: &ControllerUnitModel) -> ControllerData {
        ControllerData {
            committed_sample: Some(0),
            ..Self::initial_data(model)
        }
    }

    /// The committed sample is not after `time`.
    fn check_data(
        model: &ControllerUnitModel,
        data: &ControllerData,
        time: f64,
    ) -> Result<(), String> {
        let period = model.controller.period();
        match data.committed_sample {
            Some(index) if index as f64 * period > time + SHORTEST_STEP * period => Err(format!(
                "its committed sample {index} lies after the time {time} s"
            )),
            _ => Ok(()),
        }
    }

    fn evaluate(model: &ModelContext<Self>, data: &mut DataContext<Self>) {
        let ModelContext { variables, model } = *model;
        let DataContext { data, values, time } = data;
        let held = match model.sample_instant(*time) {
            Some(index) if data.committed_sample != Some(index) => {
                let mut memory = data.memory.clone();
                model.sample(variables, &mut memory, values)
            }
            _ => data.held,
        };
        variables.command.write(&held, values);
    }

    /// At a sample instant not yet committed the outputs are eq. (33) of the inputs set now:
    /// the partials are its exact Jacobian (`ControllerModel::sample_partials`, derived there),
    /// with the Boolean contact flags as set. Anywhere else the outputs hold the latest sample
    /// and do not depend on the inputs: every partial is 0.
    fn partial_derivative(
        model: &ModelContext<Self>,
        data: &DataContext<Self>,
        unknown: u32,
        known: u32,
    ) -> Option<f64> {
        let ModelContext { variables, model } = *model;
        let roles = &variables.roles;
        let (Some(Role::Output(output)), Some(Role::Input(input))) =
            (roles.of(unknown), roles.of(known))
        else {
            return None;
        };
        if !model.sampling(data.data, data.time) {
            return Some(0.0);
        }
        let in_contact = variables.measurement.contact_flags(&data.values);
        let (mut torque, mut tau_gamma) = ([0.0; FINGERS], [0.0; FINGERS]);
        let tracking_error = model.controller.sample_partials(
            &data.data.memory,
            &in_contact,
            input,
            &mut torque,
            &mut tau_gamma,
        );
        let partial = match output {
            Output::Torque(i) => torque[i],
            Output::TauGamma(i) => tau_gamma[i],
            Output::TrackingError => tracking_error,
        };
        Some(partial * model.input_scale(input))
    }

    fn step(
        model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        step: f64,
    ) -> Result<StepOutcome, String> {
        let ModelContext { variables, model } = *model;
        let DataContext { data, values, time } = data;
        let time = *time;
        let mut index = match model.sample_instant(time) {
            Some(index) => {
                if data.committed_sample != Some(index) {
                    model.commit(variables, data, values, index);
                }
                index + 1
            }
            None => (time / model.controller.period()).floor() as u64 + 1,
        };
        let period = model.controller.period();
        let end = time + step;
        while (index as f64) * period < end - INSTANT_TOLERANCE * period {
            model.commit(variables, data, values, index);
            index += 1;
        }
        Ok(StepOutcome::Completed)
    }
}
