//! The lanes' instruction set chosen at run time (src/general/dispatch.rs): one finger's
//! configuration and velocity pass of the spatial three-finger hand through 8 runs of 8 joint
//! states each per call ([`FingerPasses`]), as scalar code (1 lane), baseline lanes at 2 and 4, and
//! dispatched to the widest set this CPU has (`run_widest`: AVX2 + FMA at 4 lanes here).
//! Criterion's throughput is states per second. Compare with the same bench built for AVX2
//! throughout: `RUSTFLAGS="-C target-feature=+avx2,+fma" CARGO_TARGET_DIR=target/avx2
//! cargo bench --bench dispatch` (docs/performance.md). Run with `cargo bench --bench dispatch`.
// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::hint::black_box;

use softfinger::general::dispatch::{instruction_set, run_widest, FingerPasses, LaneKernel};
use softfinger::general::{GeneralError, HandDescription, HandModel};

/// Runs per timed call, and the joint states each goes through.
const RUNS: usize = 8;
const STEPS: usize = 8;
const STATES: usize = RUNS * STEPS;

/// The joint states near the initial grasp, different per state: positions, velocities.
fn states(hand: &HandModel) -> (Vec<f64>, Vec<f64>) {
    let initial = hand.initial_joint_positions();
    let positions = (0..STATES * 3)
        .map(|k| initial[k % 3] + 1e-3 * (k / 3) as f64)
        .collect();
    let velocities = (0..STATES * 3)
        .map(|k| 0.01 * (k % 7) as f64 - 0.03)
        .collect();
    (positions, velocities)
}

fn paths(criterion: &mut Criterion) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/hands/spatial-three-finger.toml");
    let hand = HandModel::new(&HandDescription::load(&path).unwrap()).unwrap();
    let (positions, velocities) = states(&hand);
    let (mut tip_velocities, mut coriolis) = (vec![[0.0; 4]; STATES], vec![0.0; STATES * 3]);
    let mut time = |name: String, run: &dyn Fn(FingerPasses<'_>) -> Result<(), GeneralError>| {
        let mut group = criterion.benchmark_group("finger_passes");
        group.throughput(Throughput::Elements(STATES as u64));
        group.bench_function(name, |bencher| {
            bencher.iter(|| {
                run(FingerPasses {
                    hand: &hand,
                    finger: 0,
                    steps: STEPS,
                    positions: black_box(&positions),
                    velocities: black_box(&velocities),
                    tip_velocities: &mut tip_velocities,
                    coriolis: &mut coriolis,
                })
                .unwrap();
                black_box((&tip_velocities, &coriolis));
            })
        });
        group.finish();
    };
    time("scalar_lanes_1".into(), &|kernel| kernel.run::<1>());
    time("baseline_lanes_2".into(), &|kernel| kernel.run::<2>());
    time("baseline_lanes_4".into(), &|kernel| kernel.run::<4>());
    let set = instruction_set().unwrap();
    time(
        format!("dispatched_{}_lanes_{}", set.name(), set.lanes()),
        &|kernel| run_widest(kernel).unwrap(),
    );
}

criterion_group!(benches, paths);
criterion_main!(benches);
