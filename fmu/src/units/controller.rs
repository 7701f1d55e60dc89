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
    Boolean, Builder, Capabilities, Declaration, PerFinger, Real, Values, FINGERS,
};
use crate::unit::{BuildError, Environment, StepLimits, StepOutcome, Unit, SHORTEST_STEP};
use crate::units::{ContactParameters, ControlParameters, FingerParameters, MAX_PERIODS_PER_STEP};

/// A time counts as sample instant k when it is within this share of T_c of k T_c.
const INSTANT_TOLERANCE: f64 = 1e-9;

/// The controller's variables.
#[derive(Debug)]
pub struct ControllerVariables {
    contact: ContactParameters,
    fingers: FingerParameters,
    control: ControlParameters,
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
    /// x_d, desired object position (m).
    desired_position: Real,
    /// v_d, desired object velocity (m/s).
    desired_velocity: Real,
    /// a_d, desired object acceleration (m/s^2).
    desired_acceleration: Real,
    /// tau[i], commanded joint torque (N m).
    torque: PerFinger<Real>,
    /// tau_gamma[i], gamma compensation inside tau (N m).
    tau_gamma: PerFinger<Real>,
    /// e_o, tracking error x_d - x_o at the latest sample (m).
    tracking_error: Real,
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
        let finger_velocity: PerFinger<f64> = std::array::from_fn(|i| {
            self.transmission[i] * values.real(variables.angular_velocity[i])
        });
        let contact_force: PerFinger<f64> =
            std::array::from_fn(|i| values.real(variables.contact_force[i]));
        let in_contact: PerFinger<bool> =
            std::array::from_fn(|i| values.boolean(variables.in_contact[i]));
        let measurement = Measurement {
            object_position: values.real(variables.object_position),
            object_velocity: values.real(variables.object_velocity),
            finger_velocity: &finger_velocity,
            contact_force: &contact_force,
            in_contact: &in_contact,
        };
        let reference = Reference {
            position: values.real(variables.desired_position),
            velocity: values.real(variables.desired_velocity),
            acceleration: values.real(variables.desired_acceleration),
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

    /// The input of eq. (33) that the Real input `known` feeds, and d(that input) / d known:
    /// D_j for phi_dot[j] (the controller reads D_j phi_dot_j), 1 for the others.
    fn sample_input(
        &self,
        variables: &ControllerVariables,
        known: u32,
    ) -> Option<(SampleInput, f64)> {
        let is = |handle: Real| handle.0 == known;
        let single = [
            (variables.object_position, SampleInput::ObjectPosition),
            (variables.object_velocity, SampleInput::ObjectVelocity),
            (variables.desired_position, SampleInput::DesiredPosition),
            (variables.desired_velocity, SampleInput::DesiredVelocity),
            (
                variables.desired_acceleration,
                SampleInput::DesiredAcceleration,
            ),
        ];
        if let Some(&(_, input)) = single.iter().find(|(handle, _)| is(*handle)) {
            return Some((input, 1.0));
        }
        (0..FINGERS).find_map(|j| {
            if is(variables.angular_velocity[j]) {
                Some((SampleInput::FingerVelocity(j), self.transmission[j]))
            } else if is(variables.contact_force[j]) {
                Some((SampleInput::ContactForce(j), 1.0))
            } else {
                None
            }
        })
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
        let object_position = builder
            .real("x_o", "m")
            .describe("Measured object position")
            .input(0.0);
        let object_velocity = builder
            .real("v_o", "m/s")
            .describe("Measured object velocity")
            .input(0.0);
        let angular_velocity = builder.per_finger(|b, i| {
            b.real(format!("phi_dot[{i}]"), "rad/s")
                .describe(format!("Measured motor angular velocity of finger {i}"))
                .input(0.0)
        });
        let contact_force = builder.per_finger(|b, i| {
            b.real(format!("f_c[{i}]"), "N")
                .describe(format!(
                    "Measured force of fingertip {i} on the object along +x"
                ))
                .input(0.0)
        });
        let in_contact = builder.per_finger(|b, i| {
            b.boolean(format!("contact[{i}]"))
                .describe(format!("Whether fingertip {i} touches the object"))
                .input(false)
        });
        let desired_position = builder
            .real("x_d", "m")
            .describe("Desired object position")
            .input(0.0);
        let desired_velocity = builder
            .real("v_d", "m/s")
            .describe("Desired object velocity")
            .input(0.0);
        let desired_acceleration = builder
            .real("a_d", "m/s2")
            .describe("Desired object acceleration")
            .input(0.0);
        let inputs = builder.inputs();
        let torque = builder.per_finger(|b, i| {
            b.real(format!("tau[{i}]"), "N.m")
                .describe(format!(
                    "Joint torque command for finger {i}, eq. (33), held over T_c"
                ))
                .depends_on(&inputs)
                .output()
        });
        let tau_gamma = builder.per_finger(|b, i| {
            b.real(format!("tau_gamma[{i}]"), "N.m")
                .describe(format!(
                    "Gamma compensation contained in tau[{i}] (per gamma_mode)"
                ))
                .depends_on(&inputs)
                .output()
        });
        let tracking_error = builder
            .real("e_o", "m")
            .describe("Tracking error x_d - x_o at the latest sample")
            .depends_on(&[desired_position.0, object_position.0])
            .output();
        let variables = ControllerVariables {
            contact,
            fingers,
            control,
            object_position,
            object_velocity,
            angular_velocity,
            contact_force,
            in_contact,
            desired_position,
            desired_velocity,
            desired_acceleration,
            torque,
            tau_gamma,
            tracking_error,
        };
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

    fn evaluate(
        variables: &ControllerVariables,
        model: &ControllerUnitModel,
        data: &mut ControllerData,
        values: &mut Values,
        time: f64,
    ) {
        let held = match model.sample_instant(time) {
            Some(index) if data.committed_sample != Some(index) => {
                let mut memory = data.memory.clone();
                model.sample(variables, &mut memory, values)
            }
            _ => data.held,
        };
        for i in 0..FINGERS {
            values.set_real(variables.torque[i], held.torque[i]);
            values.set_real(variables.tau_gamma[i], held.tau_gamma[i]);
        }
        values.set_real(variables.tracking_error, held.tracking_error);
    }

    /// At a sample instant not yet committed the outputs are eq. (33) of the inputs set now:
    /// the partials are its exact Jacobian (`ControllerModel::sample_partials`, derived there),
    /// with the Boolean contact flags as set. Anywhere else the outputs hold the latest sample
    /// and do not depend on the inputs: every partial is 0.
    fn partial_derivative(
        variables: &ControllerVariables,
        model: &ControllerUnitModel,
        data: &ControllerData,
        values: &Values,
        time: f64,
        unknown: u32,
        known: u32,
    ) -> Option<f64> {
        let (input, scale) = model.sample_input(variables, known)?;
        let unknown_is = |handles: &PerFinger<Real>| handles.iter().position(|h| h.0 == unknown);
        let (torque_of, tau_gamma_of) = (
            unknown_is(&variables.torque),
            unknown_is(&variables.tau_gamma),
        );
        if torque_of.is_none() && tau_gamma_of.is_none() && variables.tracking_error.0 != unknown {
            return None;
        }
        let sampling = model
            .sample_instant(time)
            .is_some_and(|index| data.committed_sample != Some(index));
        if !sampling {
            return Some(0.0);
        }
        let in_contact: PerFinger<bool> =
            std::array::from_fn(|i| values.boolean(variables.in_contact[i]));
        let (mut torque, mut tau_gamma) = ([0.0; FINGERS], [0.0; FINGERS]);
        let tracking_error = model.controller.sample_partials(
            &data.memory,
            &in_contact,
            input,
            &mut torque,
            &mut tau_gamma,
        );
        let partial = match (torque_of, tau_gamma_of) {
            (Some(i), _) => torque[i],
            (_, Some(i)) => tau_gamma[i],
            _ => tracking_error,
        };
        Some(partial * scale)
    }

    fn step(
        variables: &ControllerVariables,
        model: &ControllerUnitModel,
        data: &mut ControllerData,
        values: &Values,
        time: f64,
        step: f64,
    ) -> Result<StepOutcome, String> {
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
