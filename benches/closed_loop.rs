//! Cost of the closed loop: one 2 ms control period, the whole 1.6 s case from a built model,
//! and the model build itself (propagator tables). Run with `cargo bench --bench closed_loop`.
// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use std::hint::black_box;

use softfinger::{ClosedLoop, ContactLaw, GammaMode, Parameters};

#[path = "../tests/support/reference.rs"]
mod reference;

const PERIODS: u64 = 800;

fn parameters(mode: GammaMode) -> Parameters {
    let mut parameters = Parameters::paper_case_a();
    parameters.controller.gamma_mode = mode;
    parameters
}

fn control_period(criterion: &mut Criterion) {
    let mut group = criterion.benchmark_group("control_period");
    group.throughput(Throughput::Elements(PERIODS));
    for mode in [GammaMode::Model, GammaMode::None] {
        let closed_loop = ClosedLoop::new(&parameters(mode), ContactLaw::Unilateral).unwrap();
        let initial = closed_loop.initial_data();
        // 800 periods per iteration from a fresh copy, so the state stays the case's; the
        // reported time per element is the time of one period.
        group.bench_function(mode.name(), |bencher| {
            bencher.iter_batched_ref(
                || initial.clone(),
                |data| {
                    for _ in 0..PERIODS {
                        closed_loop.step(data);
                    }
                    black_box(data.sample.x_o)
                },
                BatchSize::SmallInput,
            )
        });
    }
    group.finish();
}

fn whole_case(criterion: &mut Criterion) {
    let mut group = criterion.benchmark_group("case_a");
    let closed_loop =
        ClosedLoop::new(&parameters(GammaMode::Model), ContactLaw::Unilateral).unwrap();
    group.bench_function("run_1.6s_built_model", |bencher| {
        bencher.iter(|| {
            let mut data = closed_loop.initial_data();
            for _ in 0..PERIODS {
                closed_loop.step(&mut data);
            }
            black_box(data.sample.x_o)
        })
    });
    group.bench_function("build_model", |bencher| {
        bencher.iter(|| {
            black_box(
                ClosedLoop::new(&parameters(GammaMode::Model), ContactLaw::Unilateral).unwrap(),
            )
        })
    });
    group.finish();
}

/// The plant alone over one 2 ms period: the exact zero-order-hold propagation against the
/// baseline of one classical RK4 step of the same equations (which, for case B's smooth motion,
/// already stays within 1e-10 m of the exact solution over the move, but locates no contact
/// event and loses accuracy as K or T grows).
fn plant_period(criterion: &mut Criterion) {
    let mut group = criterion.benchmark_group("plant_period");
    let parameters = parameters(GammaMode::None);
    let closed_loop = ClosedLoop::new(&parameters, ContactLaw::Unilateral).unwrap();
    let plant = closed_loop.plant();
    let mut state = closed_loop.initial_data().plant;
    group.bench_function("exact_zoh", |bencher| {
        bencher.iter(|| {
            plant.advance(&mut state, 0.002).unwrap();
            black_box(state.time)
        })
    });
    let baseline = reference::Reference::of(plant);
    let start = closed_loop.initial_data().sample;
    let mut y = [start.x_f[0], start.x_f[1], 0.0, 0.0, start.x_o, 0.0];
    let input = [0.0, 0.0];
    group.bench_function("rk4_one_step_baseline", |bencher| {
        bencher.iter(|| {
            baseline.rk4(&mut y, black_box(&input), 0.002);
            black_box(y[4])
        })
    });
    group.finish();
}

criterion_group!(benches, control_period, whole_case, plant_period);
criterion_main!(benches);
