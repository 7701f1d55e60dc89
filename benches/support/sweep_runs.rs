//! Four runs of a spatial-grasp sweep for the lane benches (`benches/lanes.rs`,
//! `benches/general_instructions.rs`).

use softfinger::general::lanes::LaneRun;
use softfinger::general::{GeneralClosedLoop, HandData, HandDescription, HandModel};
use softfinger::hand_sweep::set_by_key;

/// Four runs of a spatial-grasp sweep, each with its plant 100 periods into the task and the
/// torques its controller holds next.
pub fn sweep_runs(path: &std::path::Path) -> Vec<(HandModel, HandData, Vec<f64>)> {
    let variants: [&[(&str, f64)]; 4] = [
        &[],
        &[("fingers.fingertip.friction", 0.5)],
        &[
            ("fingers.fingertip.stiffness_scale", 1.3),
            ("controller.internal_force", 1.5),
        ],
        &[
            ("object.mass", 0.25),
            ("fingers.fingertip.damping_scale", 0.8),
        ],
    ];
    variants
        .iter()
        .map(|changes| {
            let mut description = HandDescription::load(path).unwrap();
            for &(axis, value) in *changes {
                set_by_key(&mut description, axis, value).unwrap();
            }
            let hand = HandModel::new(&description).unwrap();
            let mut closed_loop = GeneralClosedLoop::new(&hand).unwrap();
            for _ in 0..100 {
                closed_loop.step().unwrap();
            }
            let (plant, torques) = (closed_loop.plant().clone(), closed_loop.torques().to_vec());
            (hand, plant, torques)
        })
        .collect()
}

/// The lane runs of `plants` (one per run of `runs`) with the runs' hands and torques.
pub fn lane_runs<'a>(
    plants: &'a mut [HandData],
    runs: &'a [(HandModel, HandData, Vec<f64>)],
) -> Vec<LaneRun<'a>> {
    plants
        .iter_mut()
        .zip(runs)
        .map(|(plant, (hand, _, torques))| LaneRun {
            hand,
            plant,
            torques,
        })
        .collect()
}
