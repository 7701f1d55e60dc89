//! Cost of one 2 ms control period of the general closed loop (controller with model gamma,
//! the plant's adaptive Dormand-Prince steps at the default tolerance, the task) for the shipped
//! spatial three-finger hand and for generated hands of n_f = 2, 3, 4, 8, 16 three-joint
//! fingers around a sphere; and one sample of the general controller on the paper's hand
//! against a whole period of the planar core's closed loop in the same process; and, on the
//! spatial hand, one directional derivative of the plant's outputs (dual numbers, the FMUs'
//! Jacobian column) against one evaluation of its equations of motion. Run with
//! `cargo bench --bench general`.
// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use std::hint::black_box;

use softfinger::general::{GeneralClosedLoop, HandDescription, HandModel, PlantOutputs};
use softfinger::{ClosedLoop, ContactLaw, Parameters};

#[path = "support/controller_sample.rs"]
mod controller_sample;
use controller_sample::ControllerSample;

const PERIODS: u64 = 50;

fn control_period(criterion: &mut Criterion) {
    let mut group = criterion.benchmark_group("general_control_period");
    group.throughput(Throughput::Elements(PERIODS));
    let spatial = HandDescription::load(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples/hands/spatial-three-finger.toml"),
    )
    .unwrap();
    let hands = std::iter::once(("spatial_three_finger".to_string(), spatial)).chain(
        [2, 3, 4, 8, 16].map(|fingers| {
            (
                format!("fingers_{fingers}"),
                HandDescription::fingers_around_sphere(fingers),
            )
        }),
    );
    for (name, description) in hands {
        let hand = HandModel::new(&description).unwrap();
        let initial = GeneralClosedLoop::new(&hand).unwrap();
        // PERIODS periods per iteration from a fresh copy, so the state stays the task's; the
        // time per element is the time of one period.
        group.bench_function(name, |bencher| {
            bencher.iter_batched_ref(
                || initial.clone(),
                |closed_loop| {
                    for _ in 0..PERIODS {
                        closed_loop.step().unwrap();
                    }
                    black_box(closed_loop.plant().object_pose().position[0])
                },
                BatchSize::SmallInput,
            )
        });
    }
    group.finish();
}

/// Why the planar core keeps its own controller: one sample of the general controller (eq. 33,
/// model gamma) on `HandDescription::from_planar(paper case A)`, against the baseline of one
/// whole control period (plant, controller, trajectory, outputs) of the planar core's loop.
fn paper_hand_controller(criterion: &mut Criterion) {
    let mut group = criterion.benchmark_group("paper_hand");
    let parameters = Parameters::paper_case_a();
    let planar = ClosedLoop::new(&parameters, ContactLaw::Unilateral).unwrap();
    let data = planar.initial_data();
    group.bench_function("planar_core_control_period", |bencher| {
        bencher.iter_batched_ref(
            || data.clone(),
            |data| {
                planar.step(data);
                black_box(data.sample.x_o)
            },
            BatchSize::SmallInput,
        )
    });
    let mut sample = ControllerSample::new();
    group.bench_function("general_controller_sample", |bencher| {
        bencher.iter(|| black_box(sample.sample()))
    });
    group.finish();
}

/// What a Jacobian costs: one column of the spatial hand's output derivatives
/// (`HandData::output_derivatives` along the first joint angle, as an FMU's
/// fmi2GetDirectionalDerivative computes it) against one evaluation of the state's derivative
/// (`HandData::state_derivative`, kinematics included), at the grasp after 20 periods. Both
/// allocate a little (the derivative its dual workspace).
fn spatial_plant_derivatives(criterion: &mut Criterion) {
    let mut group = criterion.benchmark_group("spatial_plant");
    let description = HandDescription::load(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples/hands/spatial-three-finger.toml"),
    )
    .unwrap();
    let hand = HandModel::new(&description).unwrap();
    let mut closed_loop = GeneralClosedLoop::new(&hand).unwrap();
    for _ in 0..20 {
        closed_loop.step().unwrap();
    }
    let mut plant = closed_loop.plant().clone();
    let state = plant.state_values().to_vec();
    let torques = plant.joint_torques().to_vec();
    let closed: Vec<bool> = (0..hand.finger_count())
        .map(|i| plant.in_contact(i))
        .collect();
    let mut rate = vec![0.0; state.len()];
    group.bench_function("state_derivative", |bencher| {
        bencher.iter(|| {
            plant
                .state_derivative(&hand, &state, &torques, &closed, &mut rate)
                .unwrap();
            black_box(rate[0])
        })
    });
    let mut direction = vec![0.0; state.len()];
    direction[0] = 1.0;
    let no_torque = vec![0.0; torques.len()];
    let mut derivatives = PlantOutputs::new(&hand);
    group.bench_function("output_derivatives_column", |bencher| {
        bencher.iter(|| {
            plant
                .output_derivatives(&hand, &torques, &direction, &no_torque, &mut derivatives)
                .unwrap();
            black_box(derivatives.rate[0])
        })
    });
    group.finish();
}

criterion_group!(
    benches,
    control_period,
    paper_hand_controller,
    spatial_plant_derivatives
);
criterion_main!(benches);
