//! SoftFingerHandHIL's real-time path, through its fmi2DoStep: the unit paced at its 2 ms board
//! period (realtime = true, absolute deadlines with clock_nanosleep) against the emulator binary
//! in real-time mode over UDP, with SCHED_FIFO (realtime_priority = 10, when permitted) and
//! without (0). Prints the wake-up latency (`hil_wake_up`: actual minus planned wake-up) and the
//! round trip (`hil_round_trip`), p50 / p99 / max, and the late steps.
//!
//! `cargo bench -p softfinger-fmu --bench hil_pacing` (seconds per run:
//! `SOFTFINGER_HIL_BENCH_SECONDS`, default 10). Not a test: nothing here asserts timing.

#[path = "../tests/support/hil.rs"]
mod support;

use softfinger_fmu::ffi::FMI2_OK;
use support::{hil_unit, Emulator};

fn percentiles(label: &str, samples: &mut [f64]) {
    samples.sort_by(f64::total_cmp);
    let at = |fraction: f64| samples[((samples.len() - 1) as f64 * fraction).round() as usize];
    println!(
        "  {label:<11} p50 {:>8.1} us   p99 {:>8.1} us   max {:>8.1} us",
        at(0.5) * 1e6,
        at(0.99) * 1e6,
        samples[samples.len() - 1] * 1e6
    );
}

fn run(seconds: f64, priority: i32) {
    let emulator = Emulator::start(&["--udp", "127.0.0.1:0", "--mode", "realtime"]);
    let mut unit = hil_unit("bench", &emulator.device);
    assert_eq!(unit.set("realtime", 1.0), FMI2_OK);
    assert_eq!(unit.set("realtime_priority", f64::from(priority)), FMI2_OK);
    assert_eq!(unit.set("watchdog_periods", 50.0), FMI2_OK);
    assert_eq!(unit.set("late_tolerance", 0.1), FMI2_OK);
    assert_eq!(unit.initialize(), FMI2_OK, "{:?}", unit.log());
    let fifo = !unit.log().iter().any(|line| line.contains("SCHED_FIFO"));
    let steps = (seconds / 0.002) as usize;
    let (mut wake_ups, mut round_trips) = (Vec::with_capacity(steps), Vec::with_capacity(steps));
    for step in 0..steps {
        for (i, torque) in [6.36e-4, -6.36e-4].into_iter().enumerate() {
            unit.set(&format!("tau[{}]", i + 1), torque);
        }
        if unit.step(step as f64 * 0.002, 0.002) != FMI2_OK {
            println!("  stopped at step {step}: {:?}", unit.log().last());
            break;
        }
        wake_ups.push(unit.get("hil_wake_up"));
        round_trips.push(unit.get("hil_round_trip"));
    }
    println!(
        "realtime_priority {priority} ({}), {} steps, {} late:",
        match (priority, fifo) {
            (0, _) => "SCHED_OTHER",
            (_, true) => "SCHED_FIFO",
            (_, false) => "SCHED_FIFO not permitted, SCHED_OTHER",
        },
        wake_ups.len(),
        unit.get("hil_late_steps")
    );
    if !wake_ups.is_empty() {
        percentiles("wake-up", &mut wake_ups);
        percentiles("round trip", &mut round_trips);
    }
}

fn main() {
    let seconds: f64 = std::env::var("SOFTFINGER_HIL_BENCH_SECONDS")
        .ok()
        .and_then(|text| text.parse().ok())
        .unwrap_or(10.0);
    for priority in [0, 10] {
        run(seconds, priority);
    }
}
