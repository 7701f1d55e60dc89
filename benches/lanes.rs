//! What lanes give on the plant's arithmetic: one finger's configuration (frames, Jacobian G,
//! I* with its factor, gravity forces) of the spatial three-finger hand in L = 1, 2, 4 and 8
//! lanes, alone and with its velocity pass (G phi_dot, phi_dot^T P* phi_dot): together the
//! finger's share of a right-hand side. Timed per configuration (criterion's throughput is
//! configurations per second). L = 1 is the scalar code. Built for the x86-64 baseline by default; the AVX2 path is measured by
//! building the same bench with `RUSTFLAGS="-C target-feature=+avx2,+fma"` (docs/performance.md).
//! The group `plant_period` times one 2 ms control period of the spatial hand's plant for L
//! runs (four hands of a sweep: friction, internal force, fingertip stiffness and damping,
//! object mass varied, each 100 periods into its grasp): L scalar `HandData::advance` calls
//! against one `advance_in_lanes::<L>`, per run-period, and prints the share of idle
//! lane-stages. Run with `cargo bench --bench lanes`.
// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::hint::black_box;

use criterion::BatchSize;
use softfinger::general::lanes::{advance_in_lanes, lane_stage_counts, FingerLanes, Lanes};
use softfinger::general::{HandData, HandDescription, HandModel};

#[path = "support/sweep_runs.rs"]
mod sweep_runs;
use sweep_runs::{lane_runs, sweep_runs};

/// Configurations per timed call, so that every width does the same work.
const CONFIGURATIONS: usize = 8;

fn configure<const L: usize>(criterion: &mut Criterion, hand: &HandModel) {
    let mut group = criterion.benchmark_group("finger_configuration");
    group.throughput(Throughput::Elements(CONFIGURATIONS as u64));
    let mut lanes = FingerLanes::<L>::new(hand, 0).unwrap();
    // Joint positions near the initial grasp, different per lane and per call.
    let batches: Vec<Vec<Lanes<L>>> = (0..CONFIGURATIONS / L)
        .map(|batch| {
            (0..3)
                .map(|joint| {
                    Lanes::from_fn(|lane| {
                        hand.initial_joint_positions()[joint] + 1e-3 * (batch * L + lane) as f64
                    })
                })
                .collect()
        })
        .collect();
    group.bench_function(format!("lanes_{L}"), |bencher| {
        bencher.iter(|| {
            for positions in &batches {
                lanes.configure(hand, black_box(positions)).unwrap();
                black_box(lanes.mass_factored());
            }
        })
    });
    let (mut tip, mut coriolis) = ([Lanes::splat(0.0); 4], [Lanes::splat(0.0); 3]);
    group.bench_function(format!("with_velocity_pass_lanes_{L}"), |bencher| {
        bencher.iter(|| {
            for positions in &batches {
                lanes.configure(hand, black_box(positions)).unwrap();
                // The positions as velocities: any values do.
                lanes
                    .velocity_pass(hand, positions, (&mut tip, &mut coriolis))
                    .unwrap();
                black_box((&tip, &coriolis));
            }
        })
    });
    group.finish();
}

/// One control period of `L` runs' plants: scalar, then in lanes.
fn plant_period<const L: usize>(
    criterion: &mut Criterion,
    runs: &[(HandModel, HandData, Vec<f64>)],
) {
    let runs = &runs[..L];
    let period = runs[0].0.control_period();
    let plants = || {
        runs.iter()
            .map(|(_, plant, _)| plant.clone())
            .collect::<Vec<_>>()
    };
    let mut group = criterion.benchmark_group("plant_period");
    group.throughput(Throughput::Elements(L as u64));
    group.bench_function(format!("scalar_{L}"), |bencher| {
        bencher.iter_batched_ref(
            plants,
            |plants| {
                for (plant, (hand, _, torques)) in plants.iter_mut().zip(runs) {
                    plant.advance(hand, torques, period).unwrap();
                }
            },
            BatchSize::SmallInput,
        )
    });
    let laned = |plants: &mut Vec<HandData>| {
        let mut lane_runs = lane_runs(plants, runs);
        let results = advance_in_lanes::<L>(&mut lane_runs, period);
        assert!(results.iter().all(Result::is_ok));
    };
    group.bench_function(format!("lanes_{L}"), |bencher| {
        bencher.iter_batched_ref(plants, laned, BatchSize::SmallInput)
    });
    group.finish();
    let before = lane_stage_counts();
    laned(&mut plants());
    let after = lane_stage_counts();
    let (all, idle) = (after.0 - before.0, after.1 - before.1);
    println!(
        "lanes_{L}: {all} lane-stages in one period, {idle} idle ({:.1} %)",
        100.0 * idle as f64 / all as f64
    );
}

fn widths(criterion: &mut Criterion) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/hands/spatial-three-finger.toml");
    let runs = sweep_runs(&path);
    plant_period::<2>(criterion, &runs);
    plant_period::<4>(criterion, &runs);
    let hand = HandModel::new(&HandDescription::load(&path).unwrap()).unwrap();
    configure::<1>(criterion, &hand);
    configure::<2>(criterion, &hand);
    configure::<4>(criterion, &hand);
    configure::<8>(criterion, &hand);
}

criterion_group!(benches, widths);
criterion_main!(benches);
