//! The driver behind docs/performance.md's instructions per control period of the general
//! model: runs a hand's closed loop for a number of 2 ms periods and prints nothing else, so
//! that callgrind's instruction counts of two runs (0 and N periods) give the cost of one
//! period independent of the machine's load. Run through `benches/general_instructions.sh`.
//!
//! Arguments: a hand file, `fingers:N` for `HandDescription::fingers_around_sphere(N)` or
//! `paper` for `HandDescription::from_planar(paper case A)`, then the number of periods; or
//! `controller` and a number of samples of the general controller alone on the paper's hand
//! (`benches/general`'s `general_controller_sample`, support/controller_sample.rs); or
//! `plants:MODE:L` and a number of repetitions: the plants of L runs of a spatial-grasp sweep
//! (support/sweep_runs.rs) cloned (MODE `clone`) and advanced one control period by scalar
//! `HandData::advance` calls (`scalar`) or by one `advance_in_lanes::<L>` (`lanes`), L = 2 or 4.

use softfinger::general::lanes::advance_in_lanes;
use softfinger::general::{GeneralClosedLoop, HandData, HandDescription, HandModel};
use softfinger::Parameters;

#[path = "support/controller_sample.rs"]
mod controller_sample;
use controller_sample::ControllerSample;
#[path = "support/sweep_runs.rs"]
mod sweep_runs;

/// `count` repetitions of one control period of `lanes` runs' plants advanced as `mode` says.
fn plants(mode: &str, lanes: usize, count: u64) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/hands/spatial-three-finger.toml");
    let runs = sweep_runs::sweep_runs(&path);
    let runs = &runs[..lanes];
    let period = runs[0].0.control_period();
    for _ in 0..count {
        let mut plants: Vec<HandData> = runs.iter().map(|(_, plant, _)| plant.clone()).collect();
        let mut lane_runs = sweep_runs::lane_runs(&mut plants, runs);
        match (mode, lanes) {
            ("scalar", _) => {
                for run in &mut lane_runs {
                    run.plant
                        .advance(run.hand, run.torques, period)
                        .expect("a stable run");
                }
            }
            ("lanes", 2) => assert!(advance_in_lanes::<2>(&mut lane_runs, period)
                .iter()
                .all(Result::is_ok)),
            ("lanes", 4) => assert!(advance_in_lanes::<4>(&mut lane_runs, period)
                .iter()
                .all(Result::is_ok)),
            _ => {}
        }
        std::hint::black_box(&plants);
    }
}

fn main() {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    // `cargo bench` passes `--bench`: only the explicit forms below run.
    let [hand, count] = arguments.as_slice() else {
        eprintln!("usage: general_instructions HAND_FILE|fingers:N|paper|controller COUNT");
        return;
    };
    let count = count.parse::<u64>().expect("a count");
    if let Some(plant) = hand.strip_prefix("plants:") {
        let (mode, lanes) = plant.split_once(':').expect("plants:MODE:L");
        plants(mode, lanes.parse().expect("a lane count"), count);
        return;
    }
    if hand == "controller" {
        let mut sample = ControllerSample::new();
        for _ in 0..count {
            std::hint::black_box(sample.sample());
        }
        return;
    }
    let description = match hand.strip_prefix("fingers:") {
        Some(fingers) => {
            HandDescription::fingers_around_sphere(fingers.parse().expect("a finger count"))
        }
        None if hand == "paper" => HandDescription::from_planar(&Parameters::paper_case_a()),
        None => HandDescription::load(std::path::Path::new(hand)).expect("a valid hand file"),
    };
    let hand = HandModel::new(&description).expect("a valid hand");
    let mut closed_loop = GeneralClosedLoop::new(&hand).expect("a closed loop");
    for _ in 0..count {
        closed_loop.step().expect("a stable run");
    }
    std::hint::black_box(closed_loop.plant().object_pose());
}
