//! The driver behind docs/performance.md's instructions per control period of the general
//! model: runs a hand's closed loop for a number of 2 ms periods and prints nothing else, so
//! that callgrind's instruction counts of two runs (0 and N periods) give the cost of one
//! period independent of the machine's load. Run through `benches/general_instructions.sh`.
//!
//! Arguments: a hand file, `fingers:N` for `HandDescription::fingers_around_sphere(N)` or
//! `paper` for `HandDescription::from_planar(paper case A)`; then the number of periods; then,
//! optionally, `controller`: after 100 periods, that many samples of the general controller
//! alone (`GeneralController::compute` at the same measurement, as `benches/general`'s
//! `general_controller_sample`) instead of periods.

use softfinger::general::{
    GeneralClosedLoop, GeneralMeasurement, GeneralReference, Hand, HandDescription,
};
use softfinger::Parameters;

fn main() {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    // `cargo bench` passes `--bench`: only the explicit forms below run.
    let (hand, periods, controller_only) = match arguments.as_slice() {
        [hand, periods] => (hand, periods, false),
        [hand, periods, what] if what == "controller" => (hand, periods, true),
        _ => {
            eprintln!("usage: general_instructions HAND_FILE|fingers:N|paper COUNT [controller]");
            return;
        }
    };
    let description = match hand.strip_prefix("fingers:") {
        Some(count) => {
            HandDescription::fingers_around_sphere(count.parse().expect("a finger count"))
        }
        None if hand == "paper" => HandDescription::from_planar(&Parameters::paper_case_a()),
        None => HandDescription::load(std::path::Path::new(hand)).expect("a valid hand file"),
    };
    let hand = Hand::new(&description).expect("a valid hand");
    let mut closed_loop = GeneralClosedLoop::new(&hand).expect("a closed loop");
    let count = periods.parse::<u64>().expect("a number of periods");
    if !controller_only {
        for _ in 0..count {
            closed_loop.step().expect("a stable run");
        }
        std::hint::black_box(closed_loop.plant().object_pose());
        return;
    }
    for _ in 0..100 {
        closed_loop.step().expect("a stable run");
    }
    let plant = closed_loop.plant();
    let mut forces = vec![0.0; 4 * hand.finger_count()];
    plant.contact_force_vector(&mut forces);
    let desired = closed_loop.desired().to_vec();
    let zeros = vec![0.0; desired.len()];
    let mut controller = closed_loop.controller().clone();
    let measurement = GeneralMeasurement {
        joint_positions: plant.joint_positions(),
        joint_velocities: plant.joint_velocities(),
        object_pose: plant.object_pose(),
        object_twist: plant.object_twist(),
        contact_forces: Some(&forces),
    };
    let reference = GeneralReference {
        position: &desired,
        velocity: &zeros,
        acceleration: &zeros,
    };
    for _ in 0..count {
        controller
            .compute(&hand, &measurement, &reference)
            .expect("a finite sample");
    }
    std::hint::black_box(controller.torques()[0]);
}
