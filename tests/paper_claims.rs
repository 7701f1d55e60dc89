//! The paper's claims (Sec. 4.1) as numbers, from the shipped scenario files.

use std::path::Path;

use softfinger::metrics::Metrics;
use softfinger::{ClosedLoop, ContactLaw, GammaMode, Scenario};

fn metrics_of(case: &str, mode: Option<GammaMode>) -> Metrics {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenarios")
        .join(format!("{case}.toml"));
    let mut scenario = Scenario::load(&path).unwrap();
    if let Some(mode) = mode {
        scenario.parameters.controller.gamma_mode = mode;
    }
    let closed_loop = ClosedLoop::new(&scenario.parameters, ContactLaw::Unilateral).unwrap();
    Metrics::of(
        &closed_loop.run(scenario.t_stop),
        &scenario.parameters.trajectory,
    )
}

#[test]
fn gamma_compensation_tracks_ten_times_better_at_500_n_per_m() {
    let a = metrics_of("case-a", None);
    let b = metrics_of("case-b", None);
    assert!(
        a.max_tracking_error * 10.0 <= b.max_tracking_error,
        "A {} m vs B {} m",
        a.max_tracking_error,
        b.max_tracking_error
    );
}

#[test]
fn softer_fingertips_track_worse_and_oscillate_more_without_gamma() {
    let b = metrics_of("case-b", None);
    let c = metrics_of("case-c", None);
    assert!(c.max_tracking_error > b.max_tracking_error);
    assert!(c.swing_last > b.swing_last);
    // The paper: "the oscillation increasing gradually during the manipulation process".
    assert!(c.growth_ratio > 1.5, "growth ratio {}", c.growth_ratio);
    let c_gamma = metrics_of("case-c-gamma", None);
    assert!(c_gamma.max_tracking_error * 10.0 <= c.max_tracking_error);
}

#[test]
fn damping_moderates_the_oscillation() {
    let c = metrics_of("case-c", None);
    let d = metrics_of("case-d", None);
    assert!(
        d.swing_last < c.swing_last,
        "D {} m vs C {} m",
        d.swing_last,
        c.swing_last
    );
}

#[test]
fn no_contact_is_lost_in_the_simulated_cases() {
    for case in softfinger::scenario::PAPER_CASES {
        let metrics = metrics_of(case, None);
        assert_eq!(metrics.contact_lost_at, None, "{case}");
    }
}

#[test]
fn the_planned_feed_forward_also_restores_tracking() {
    let b = metrics_of("case-b", None);
    let planned = metrics_of("case-b", Some(GammaMode::Planned));
    assert!(planned.max_tracking_error * 5.0 <= b.max_tracking_error);
}

#[test]
fn the_delayed_reading_diverges() {
    let b = metrics_of("case-b", None);
    let delayed = metrics_of("case-b", Some(GammaMode::Delayed));
    assert!(delayed.max_tracking_error > 1e3 * b.max_tracking_error);
    assert!(delayed.contact_lost_at.is_some());
}

/// Issue 10, item 5: the `model` mode restores the contact constraint's momentum dead-beat in
/// three periods, so at a corner of the trapezoid the deformation briefly overshoots the
/// change the new acceleration needs (the fingertip must give back the momentum lost while the
/// force lagged). The overshoot is bounded, and the tracking stays ten times better than
/// without gamma; `planned` reaches the change without the momentum term's overshoot.
#[test]
fn the_model_modes_corner_overshoot_is_bounded() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenarios/case-c.toml");
    let scenario = Scenario::load(&path).unwrap();
    let run = |mode| {
        let mut parameters = scenario.parameters.clone();
        parameters.controller.gamma_mode = mode;
        let closed_loop = ClosedLoop::new(&parameters, ContactLaw::Unilateral).unwrap();
        let samples = closed_loop.run(scenario.t_stop);
        let overshoot = softfinger::metrics::corner_overshoot(&samples, &parameters.trajectory);
        let metrics = Metrics::of(&samples, &parameters.trajectory);
        println!(
            "{mode:?}: max |e_o| {:.3e} m, corner overshoot {:?}, peak torque {:.3} N m",
            metrics.max_tracking_error, overshoot, metrics.peak_torque
        );
        (overshoot, metrics)
    };
    let (model, model_metrics) = run(GammaMode::Model);
    let (planned, _) = run(GammaMode::Planned);
    let (_, none_metrics) = run(GammaMode::None);
    assert!(
        model_metrics.max_tracking_error * 10.0 <= none_metrics.max_tracking_error,
        "model {} m vs none {} m",
        model_metrics.max_tracking_error,
        none_metrics.max_tracking_error
    );
    for (finger, value) in model.iter().enumerate() {
        assert!(
            *value > 0.2 && *value < 0.6,
            "model, finger {}: overshoot {value}",
            finger + 1
        );
    }
    for (finger, value) in planned.iter().enumerate() {
        assert!(
            *value < 0.05,
            "planned, finger {}: overshoot {value}",
            finger + 1
        );
    }
}
