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
    for case in [
        "case-a",
        "case-b",
        "case-c",
        "case-c-gamma",
        "case-d",
        "case-e",
    ] {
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
