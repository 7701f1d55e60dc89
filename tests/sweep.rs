//! The softness sweep reproduces the paper's conclusion as numbers, and bad sweep files are
//! rejected with errors that name the key.

use std::path::{Path, PathBuf};

use softfinger::sweep::{RunResult, Sweep};

fn shipped_softness() -> Sweep {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/sweeps/softness.toml");
    Sweep::load(&path).unwrap()
}

fn value_of(sweep: &Sweep, result: &RunResult, axis: &str) -> f64 {
    result.values[sweep.axes.iter().position(|a| a == axis).unwrap()]
}

#[test]
fn softness_sweep_shows_the_papers_conclusion() {
    let sweep = shipped_softness();
    assert_eq!(sweep.runs.len(), 47 * 2 * 2);
    let results = sweep.simulate_all(|| {}).unwrap();
    let select = |damping: f64, mode: f64| -> Vec<&RunResult> {
        results
            .iter()
            .filter(|r| {
                value_of(&sweep, r, "B") == damping && value_of(&sweep, r, "gamma_mode") == mode
            })
            .collect()
    };
    let (undamped_none, undamped_model) = (select(0.0, 0.0), select(0.0, 1.0));
    let (damped_none, damped_model) = (select(10.0, 0.0), select(10.0, 1.0));
    // No-gamma tracking error grows as K falls: compare the soft and the stiff end of the range
    // (the trend is not monotone point by point: the trajectory excites the contact mode
    // differently at each frequency).
    let mean = |runs: &[&RunResult]| {
        runs.iter()
            .map(|r| r.metrics.max_tracking_error)
            .sum::<f64>()
            / runs.len() as f64
    };
    let soft = &undamped_none[..10];
    let stiff = &undamped_none[undamped_none.len() - 10..];
    assert!(value_of(&sweep, soft[0], "K") < value_of(&sweep, stiff[0], "K"));
    assert!(
        mean(soft) > 2.0 * mean(stiff),
        "soft {} m, stiff {} m",
        mean(soft),
        mean(stiff)
    );
    for (none, model) in [
        (&undamped_none, &undamped_model),
        (&damped_none, &damped_model),
    ] {
        for (without, with) in none.iter().zip(model.iter()) {
            assert_eq!(value_of(&sweep, without, "K"), value_of(&sweep, with, "K"));
            let stiffness = value_of(&sweep, with, "K");
            assert!(
                with.metrics.max_tracking_error * 10.0 <= without.metrics.max_tracking_error,
                "K = {stiffness}: model gamma {} m vs none {} m",
                with.metrics.max_tracking_error,
                without.metrics.max_tracking_error
            );
        }
    }
    // B = 10 lowers the deformation swing. Undamped, the swing over the last 0.4 s depends on
    // where the beat of the two modes falls in that window and oscillates with K, so a few
    // stiffnesses land on a quiet phase: compare the average and the share of stiffnesses.
    let swing = |runs: &[&RunResult]| {
        runs.iter().map(|r| r.metrics.swing_last).sum::<f64>() / runs.len() as f64
    };
    assert!(swing(&damped_none) < 0.6 * swing(&undamped_none));
    let lower = undamped_none
        .iter()
        .zip(&damped_none)
        .filter(|(undamped, damped)| damped.metrics.swing_last < undamped.metrics.swing_last)
        .count();
    assert!(
        lower * 5 >= undamped_none.len() * 4,
        "lower at {lower} of 47 stiffnesses"
    );
}

fn write_sweep(name: &str, text: &str) -> PathBuf {
    let folder = std::env::temp_dir().join(format!("softfinger-sweep-test-{}", std::process::id()));
    std::fs::create_dir_all(&folder).unwrap();
    let scenarios = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenarios/case-b.toml");
    let path = folder.join(name);
    std::fs::write(&path, text.replace("BASE", scenarios.to_str().unwrap())).unwrap();
    path
}

fn load_error(name: &str, text: &str) -> String {
    Sweep::load(&write_sweep(name, text))
        .unwrap_err()
        .to_string()
}

#[test]
fn random_sweeps_are_reproducible_from_their_seed() {
    let text = "base = \"BASE\"\n[random]\nsamples = 20\nseed = 7\n[random.axes]\nK = { uniform = [300.0, 900.0] }\nKv = { log_uniform = [0.01, 1.0] }\ngamma_mode = { choice = [\"none\", \"model\"] }\n";
    let first = Sweep::load(&write_sweep("random.toml", text)).unwrap();
    let second = Sweep::load(&write_sweep("random-again.toml", text)).unwrap();
    assert_eq!(first.runs, second.runs);
    assert_eq!(
        first.axes,
        vec!["K", "Kv", "gamma_mode"],
        "in the order of the file"
    );
    for run in &first.runs {
        assert!((300.0..=900.0).contains(&run[0]));
        assert!((0.01..=1.0).contains(&run[1]));
        assert!(run[2] == 0.0 || run[2] == 1.0);
    }
    let other_seed = Sweep::load(&write_sweep(
        "random-other.toml",
        &text.replace("seed = 7", "seed = 8"),
    ))
    .unwrap();
    assert_ne!(first.runs, other_seed.runs);
}

#[test]
fn bad_sweep_files_name_the_problem() {
    let unknown_axis = load_error(
        "unknown.toml",
        "base = \"BASE\"\n[grid]\nstiffness = [1.0, 2.0]\n",
    );
    assert!(
        unknown_axis.contains("unknown parameter `stiffness`"),
        "{unknown_axis}"
    );
    let bad_value = load_error(
        "value.toml",
        "base = \"BASE\"\n[grid]\n\"K[2]\" = [500.0, -5.0]\n",
    );
    assert!(
        bad_value.contains("run 1 (K[2] = -5): K[2] = -5: must be >= 0 N/m"),
        "{bad_value}"
    );
    let unknown_key = load_error(
        "key.toml",
        "base = \"BASE\"\nbase_scenario = 1\n[grid]\nK = [1.0]\n",
    );
    assert!(
        unknown_key.contains("unknown field `base_scenario`") && unknown_key.contains("line 2"),
        "{unknown_key}"
    );
    let both = load_error(
        "both.toml",
        "base = \"BASE\"\n[grid]\nK = [1.0]\n[random]\nsamples = 1\nseed = 1\n[random.axes]\n",
    );
    assert!(
        both.contains("exactly one of [grid] and [random]"),
        "{both}"
    );
    let mode = load_error(
        "mode.toml",
        "base = \"BASE\"\n[grid]\ngamma_mode = [\"fast\"]\n",
    );
    assert!(mode.contains("unknown gamma mode `fast`"), "{mode}");
    let missing = load_error(
        "missing.toml",
        "base = \"nowhere.toml\"\n[grid]\nK = [1.0]\n",
    );
    assert!(
        missing.contains("base scenario: cannot read scenario"),
        "{missing}"
    );
    let range = load_error(
        "range.toml",
        "base = \"BASE\"\n[grid]\nK = { from = 1.0, to = 2.0, count = 1 }\n",
    );
    assert!(range.contains("K: a range needs"), "{range}");
}
