//! The linear analysis against simulation and against its own continuous limit.

use softfinger::analysis::{self, continuous, sampled};
use softfinger::{ClosedLoop, ContactLaw, GammaMode, Parameters};

fn case(stiffness: f64, damping: f64, mode: GammaMode) -> Parameters {
    let mut parameters = Parameters::paper_case_a();
    for tip in &mut parameters.fingertips {
        tip.stiffness[(0, 0)] = stiffness;
        tip.damping[(0, 0)] = damping;
    }
    parameters.controller.gamma_mode = mode;
    parameters.trajectory.x_travel = 0.0;
    parameters
}

/// Growth rate (1/s) of a small disturbance of the held grasp in the bilateral closed loop,
/// from the peak deviation over two windows of `window` periods that start `gap` apart.
fn simulated_growth_rate(parameters: &Parameters, window: usize, gap: usize) -> f64 {
    let closed_loop = ClosedLoop::new(parameters, ContactLaw::Bilateral).unwrap();
    let mut data = closed_loop.initial_data();
    let equilibrium = closed_loop.state_values(&data);
    let mut disturbed = equilibrium.clone();
    let object_velocity = closed_loop.plant().layout().object_velocity();
    disturbed[object_velocity] += 1e-6;
    closed_loop.set_state_values(&mut data, &disturbed);
    let mut peak_over = |periods: usize| {
        let mut peak: f64 = 0.0;
        for _ in 0..periods {
            closed_loop.step(&mut data);
            let values = closed_loop.state_values(&data);
            peak = peak.max((values[object_velocity] - equilibrium[object_velocity]).abs());
        }
        peak
    };
    peak_over(gap);
    let first = peak_over(window);
    peak_over(gap - window);
    let second = peak_over(window);
    (second / first).ln() / (gap as f64 * parameters.controller.period)
}

#[test]
fn sampled_poles_predict_the_growth_of_the_delayed_reading() {
    let parameters = case(500.0, 0.0, GammaMode::Delayed);
    let predicted = sampled(&parameters, GammaMode::Delayed)
        .unwrap()
        .growth_rate;
    assert!(
        predicted > 10.0,
        "delayed must be violently unstable, got {predicted} 1/s"
    );
    let simulated = simulated_growth_rate(&parameters, 60, 200);
    assert!(
        (simulated - predicted).abs() <= 0.05 * predicted,
        "simulated {simulated} 1/s, predicted {predicted} 1/s"
    );
}

#[test]
fn sampled_poles_predict_the_slow_growth_of_the_damped_case_without_gamma() {
    let parameters = case(425.0, 10.0, GammaMode::None);
    let predicted = sampled(&parameters, GammaMode::None).unwrap().growth_rate;
    assert!(predicted > 0.05, "got {predicted} 1/s");
    // The dominant mode turns at about 7.6 rad/s: windows of one turn, 10 s apart.
    let simulated = simulated_growth_rate(&parameters, 420, 5000);
    assert!(
        (simulated - predicted).abs() <= 0.05 * predicted,
        "simulated {simulated} 1/s, predicted {predicted} 1/s"
    );
}

#[test]
fn undamped_uncompensated_loop_is_never_hurwitz() {
    for (kp, kv) in [(50.0, 0.012), (300.0, 2.5), (1.0, 100.0), (1e4, 1e3)] {
        let mut parameters = case(500.0, 0.0, GammaMode::None);
        parameters.controller.position_gain = kp;
        parameters.controller.velocity_gain = kv;
        let analysis = continuous(&parameters, GammaMode::None);
        // s^4 + w^2 s^2 + w^2 Kv s + w^2 Kp: no s^3 term.
        assert_eq!(analysis.coefficients[1], 0.0);
        let rightmost = analysis.roots.iter().map(|r| r.re).fold(f64::MIN, f64::max);
        assert!(
            rightmost >= -1e-9,
            "Kp {kp} Kv {kv}: rightmost root {rightmost}"
        );
    }
}

#[test]
fn sampled_poles_approach_the_continuous_ones_for_slow_modes() {
    // With the uncompensated loop, e^(s T) of the continuous roots must appear among the
    // sampled poles (the sampling only perturbs them at order T).
    let parameters = case(500.0, 0.0, GammaMode::None);
    let period = parameters.controller.period;
    let sampled_poles = sampled(&parameters, GammaMode::None).unwrap().poles;
    for root in continuous(&parameters, GammaMode::None).roots {
        let mapped = (root * period).exp();
        let nearest = sampled_poles
            .iter()
            .map(|p| (p - mapped).norm())
            .fold(f64::MAX, f64::min);
        assert!(
            nearest < 1e-3,
            "root {root} has no sampled pole near {mapped}"
        );
    }
}

#[test]
fn model_compensation_leaves_the_outer_loop() {
    let parameters = case(500.0, 0.0, GammaMode::Model);
    let analysis = continuous(&parameters, GammaMode::Model);
    assert_eq!(analysis.coefficients, vec![1.0, 0.012, 50.0]);
    let roots = analysis::polynomial_roots(&analysis.coefficients);
    assert!((roots[0].im.abs() - (50.0f64 - 0.000036).sqrt()).abs() < 1e-9);
}
