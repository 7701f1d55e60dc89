//! `SoftFingerManipulation`: the whole closed loop of Fig. 2 (task planner, sampled controller,
//! hand, soft fingertips, object) in one unit.
//!
//! The loop keeps its own T_c sampling whatever the communication step: the state advances by
//! whole control periods only, and a communication point between two samples is shown from a
//! copy advanced past the latest sample with the held torques. So the outputs at a sample
//! instant are bit-identical for every communication step.

use serde::{Deserialize, Serialize};
use softfinger::{ClosedLoop, ClosedLoopData, ContactLaw, Parameters, Sample};

use crate::declaration::{Builder, Declaration, PerFinger, Real, Values, FINGERS};
use crate::unit::{
    BuildError, DataContext, Environment, ModelContext, StepLimits, StepOutcome, Unit,
    SHORTEST_STEP,
};
use crate::units::hand::HandOutputs;
use crate::units::trajectory::TrajectoryOutputs;
use crate::units::{
    ControlParameters, PlantParameters, TrajectoryParameters, MAX_PERIODS_PER_STEP, PLANT_COUNTERS,
};

/// A communication point within this share of T_c of a sample instant is that instant (the
/// core's own tolerance in `ClosedLoop::advance_to`).
const INSTANT_TOLERANCE: f64 = 1e-9;

/// The closed loop's variables.
#[derive(Debug)]
pub struct ManipulationVariables {
    plant: PlantParameters,
    control: ControlParameters,
    trajectory: TrajectoryParameters,
    plant_outputs: HandOutputs,
    desired_motion: TrajectoryOutputs,
    /// e_o, tracking error x_d - x_o (m).
    tracking_error: Real,
    /// tau[i], joint torque held since the latest sample (N m).
    torque: PerFinger<Real>,
    /// gamma[i], fundamental gamma (I*/D) d'' (N m), eq. (28).
    gamma: PerFinger<Real>,
    /// tau_gamma[i], gamma compensation inside tau (N m).
    tau_gamma: PerFinger<Real>,
}

/// The closed loop's state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ManipulationData {
    /// The loop at its latest sample instant.
    at_sample: ClosedLoopData,
    /// The loop advanced from that sample to the current communication point, when the point
    /// lies between two samples.
    between_samples: Option<ClosedLoopData>,
}

/// The `SoftFingerManipulation` unit.
#[derive(Debug)]
pub struct SoftFingerManipulation;

impl Unit for SoftFingerManipulation {
    type Configuration = ();
    type Variables = ManipulationVariables;
    type Model = ClosedLoop;
    type Data = ManipulationData;

    const COUNTERS: &'static [(&'static str, u64)] = &[
        PLANT_COUNTERS[0],
        PLANT_COUNTERS[1],
        ("sample_index", u64::MAX),
    ];

    fn declare(_: &()) -> (Declaration, ManipulationVariables) {
        let defaults = Parameters::paper_case_a();
        let mut builder = Builder::default();
        let variables = ManipulationVariables {
            plant: PlantParameters::declare(&mut builder, &defaults),
            control: ControlParameters::declare(&mut builder, &defaults),
            trajectory: TrajectoryParameters::declare(&mut builder, &defaults),
            plant_outputs: HandOutputs::declare(&mut builder),
            desired_motion: TrajectoryOutputs::declare(&mut builder),
            tracking_error: builder
                .real("e_o", "m")
                .describe("Tracking error x_d - x_o")
                .output(),
            torque: builder.per_finger(|b, i| {
                b.real(format!("tau[{i}]"), "N.m")
                    .describe(format!(
                        "Joint torque of finger {i}, eq. (33), held since the latest sample"
                    ))
                    .output()
            }),
            gamma: builder.per_finger(|b, i| {
                b.real(format!("gamma[{i}]"), "N.m")
                    .describe(format!(
                        "Fundamental gamma of finger {i}, (I*/D) d'' from the actual deformation, eq. (28)"
                    ))
                    .output()
            }),
            tau_gamma: builder.per_finger(|b, i| {
                b.real(format!("tau_gamma[{i}]"), "N.m")
                    .describe(format!(
                        "Gamma compensation the controller applied in tau[{i}]"
                    ))
                    .output()
            }),
        };
        let declaration = builder.finish(
            "SoftFingerManipulation",
            "Closed loop of soft-fingertip manipulation: trapezoidal task planner, sampled \
             dynamic manipulation controller, two-finger hand with soft fingertips and object",
            "B.-H. Kim, Motion Analysis of Soft-Fingertip Manipulation Tasks: Fig. 2, Sec. 4.1, \
             Figs. 4-11 and 14-16",
        );
        (declaration, variables)
    }

    fn build(
        variables: &ManipulationVariables,
        values: &Values,
        _environment: &Environment,
    ) -> Result<ClosedLoop, BuildError> {
        let mut parameters = Parameters::paper_case_a();
        variables.plant.apply(values, &mut parameters);
        variables.control.apply(values, &mut parameters)?;
        variables.trajectory.apply(values, &mut parameters);
        Ok(ClosedLoop::new(&parameters, ContactLaw::Unilateral)?)
    }

    fn initial_data(model: &ClosedLoop) -> ManipulationData {
        ManipulationData {
            at_sample: model.initial_data(),
            between_samples: None,
        }
    }

    fn step_limits(model: &ClosedLoop) -> Option<StepLimits> {
        Some(StepLimits {
            period: model.period(),
            max_periods: Some(MAX_PERIODS_PER_STEP),
        })
    }

    /// The loop between two samples as well, so that a restored one is checked.
    fn reference_data(model: &ClosedLoop) -> ManipulationData {
        let at_sample = model.initial_data();
        ManipulationData {
            between_samples: Some(at_sample.clone()),
            at_sample,
        }
    }

    /// The latest sample lies at most one period before `time` and not after it (within the
    /// shortest step), with the plant exactly at its instant; the loop between samples lies
    /// inside that period.
    fn check_data(model: &ClosedLoop, data: &ManipulationData, time: f64) -> Result<(), String> {
        let period = model.period();
        let tolerance = SHORTEST_STEP * period;
        let at_sample = &data.at_sample;
        let sample_time = at_sample.sample_index as f64 * period;
        if !(sample_time <= time + tolerance && time < sample_time + period + tolerance) {
            return Err(format!(
                "its latest sample at {sample_time} s is not the one before the time {time} s"
            ));
        }
        if at_sample.plant.time != sample_time {
            return Err(format!(
                "its plant is at {} s, its latest sample at {sample_time} s",
                at_sample.plant.time
            ));
        }
        if let Some(between) = &data.between_samples {
            let inside = sample_time < between.plant.time
                && between.plant.time < sample_time + period
                && between.sample_index == at_sample.sample_index;
            if !inside {
                return Err(format!(
                    "its loop between samples is at {} s, outside the period after {sample_time} s",
                    between.plant.time
                ));
            }
        }
        Ok(())
    }

    fn evaluate(model: &ModelContext<Self>, data: &mut DataContext<Self>) {
        let ModelContext { variables, model } = *model;
        let DataContext { data, values, .. } = data;
        let current = data.between_samples.as_ref().unwrap_or(&data.at_sample);
        variables
            .plant_outputs
            .write(model.plant(), &current.plant, values);
        let sample: &Sample = &current.sample;
        variables.desired_motion.write(
            &softfinger::trajectory::Reference {
                position: sample.x_d,
                velocity: sample.v_d,
                acceleration: sample.a_d,
            },
            values,
        );
        values.set_real(variables.tracking_error, sample.e_o);
        for i in 0..FINGERS {
            values.set_real(variables.torque[i], sample.tau[i]);
            values.set_real(variables.gamma[i], sample.gamma[i]);
            values.set_real(variables.tau_gamma[i], sample.tau_gamma[i]);
        }
    }

    fn step(
        model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        step: f64,
    ) -> Result<StepOutcome, String> {
        let model = model.model;
        let target = data.time + step;
        let data = &mut *data.data;
        let period = model.period();
        let tolerance = INSTANT_TOLERANCE * period;
        let at_sample = &mut data.at_sample;
        while (at_sample.sample_index + 1) as f64 * period <= target + tolerance {
            model.step(at_sample);
        }
        data.between_samples = if target > at_sample.plant.time + tolerance {
            let mut between = at_sample.clone();
            model
                .advance_to(&mut between, target)
                .map_err(|error| error.to_string())?;
            Some(between)
        } else {
            None
        };
        Ok(StepOutcome::Completed)
    }
}
