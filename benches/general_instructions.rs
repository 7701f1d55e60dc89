//! The driver behind docs/performance.md's instructions per control period of the general
//! model: runs a hand's closed loop for a number of 2 ms periods and prints nothing else, so
//! that callgrind's instruction counts of two runs (0 and N periods) give the cost of one
//! period independent of the machine's load. Run through `benches/general_instructions.sh`.
//!
//! Arguments: a hand file, or `fingers:N` for `HandDescription::fingers_around_sphere(N)`;
//! then the number of periods.

use softfinger::general::{GeneralClosedLoop, Hand, HandDescription};

fn main() {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    // `cargo bench` passes `--bench`: only the explicit form below runs.
    let [hand, periods] = arguments.as_slice() else {
        eprintln!("usage: general_instructions HAND_FILE|fingers:N PERIODS");
        return;
    };
    let description = match hand.strip_prefix("fingers:") {
        Some(count) => {
            HandDescription::fingers_around_sphere(count.parse().expect("a finger count"))
        }
        None => HandDescription::load(std::path::Path::new(hand)).expect("a valid hand file"),
    };
    let hand = Hand::new(&description).expect("a valid hand");
    let mut closed_loop = GeneralClosedLoop::new(&hand).expect("a closed loop");
    for _ in 0..periods.parse::<u64>().expect("a number of periods") {
        closed_loop.step().expect("a stable run");
    }
    std::hint::black_box(closed_loop.plant().object_pose());
}
