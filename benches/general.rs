//! Cost of one 2 ms control period of the general closed loop (controller with model gamma
//! and the plant's 32 RK4 substeps) for generated hands of n_f = 2, 3, 4, 8, 16 three-joint
//! fingers around a sphere. Run with `cargo bench --bench general`.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use std::hint::black_box;

use softfinger::general::{GeneralClosedLoop, Hand, HandDescription};

const PERIODS: u64 = 50;

fn control_period(criterion: &mut Criterion) {
    let mut group = criterion.benchmark_group("general_control_period");
    group.throughput(Throughput::Elements(PERIODS));
    for fingers in [2, 3, 4, 8, 16] {
        let hand = Hand::new(&HandDescription::fingers_around_sphere(fingers)).unwrap();
        let initial = GeneralClosedLoop::new(&hand).unwrap();
        // PERIODS periods per iteration from a fresh copy, so the state stays the task's; the
        // time per element is the time of one period.
        group.bench_function(format!("fingers_{fingers}"), |bencher| {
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

criterion_group!(benches, control_period);
criterion_main!(benches);
