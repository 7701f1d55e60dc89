//! Driver-level timing against the emulator binary in real-time mode, each backend on its
//! emulator: the board over UDP and a pseudo terminal, the Dynamixel servos (`--protocol
//! dynamixel`, at 1 Mbit/s: the factory 57,600 baud cannot keep 2 ms and is refused, which is
//! printed) and the CiA 402 drives behind an SLCAN adapter (`--protocol canopen-slcan`, at its
//! default 1 Mbit/s), each on a pseudo terminal: the host wakes on absolute 2 ms deadlines
//! (clock_nanosleep, CLOCK_MONOTONIC, TIMER_ABSTIME) and does one fail-safe step per period. Prints wake-up latency (actual minus
//! planned wake-up) and round trip (command written to state decoded), p50 / p99 / max, with
//! SCHED_FIFO when the process may use it and without.
//!
//! `cargo bench -p softfinger-hil --bench round_trip` (seconds per run:
//! `SOFTFINGER_HIL_BENCH_SECONDS`, default 5). Not a test: nothing here asserts timing.

use std::io::{BufRead, BufReader};
use std::process::{Child, ChildStdout, Command, Stdio};
use std::time::Duration;

use softfinger_hil::calibration::{CIA402_CALIBRATION, XM430_CALIBRATION};
use softfinger_hil::connect;
use softfinger_hil::realtime::{
    current_thread, monotonic_nanoseconds, set_scheduling, sleep_until,
};
use softfinger_hil::{Calibration, Device, DriverConfig, FailSafeHand, FailSafePolicy};

const PERIOD: Duration = Duration::from_millis(2);

fn percentiles(label: &str, samples: &mut [i128]) {
    samples.sort_unstable();
    let at = |fraction: f64| samples[((samples.len() - 1) as f64 * fraction).round() as usize];
    println!(
        "  {label:<14} p50 {:>8.1} us   p99 {:>8.1} us   max {:>8.1} us",
        at(0.5) as f64 / 1e3,
        at(0.99) as f64 / 1e3,
        samples[samples.len() - 1] as f64 / 1e3
    );
}

/// Starts the emulator on `link`; the device string is `device` with the emulator's pseudo
/// terminal in place of `PATH` (or `udp:ADDRESS` for UDP).
fn start_emulator(link: &[&str], device: &str) -> (Child, BufReader<ChildStdout>, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_softfinger-hand-emulator"))
        .args(link)
        .args(["--mode", "realtime", "--run-for", "600"])
        .stdout(Stdio::piped())
        .spawn()
        .expect("the emulator binary starts");
    let mut stdout = BufReader::new(child.stdout.take().expect("piped stdout"));
    let mut first = String::new();
    stdout
        .read_line(&mut first)
        .expect("the emulator names its link");
    let device = match first.trim().split_once(' ') {
        Some(("pty", path)) => device.replace("PATH", path),
        Some(("udp", address)) => format!("udp:{address}"),
        _ => panic!("unexpected first line {first:?}"),
    };
    (child, stdout, device)
}

fn run(device: &str, seconds: f64, fifo: bool) {
    let config = DriverConfig {
        reply_timeout: Duration::from_millis(100),
        ..DriverConfig::for_period(PERIOD)
    };
    let device_kind = Device::parse(device).expect("device");
    let calibration = match device_kind {
        Device::CanopenSlcan { .. } => Calibration::parse(CIA402_CALIBRATION, "cia402-pair.toml"),
        Device::Dynamixel { .. } => Calibration::parse(XM430_CALIBRATION, "xm430-w350-pair.toml"),
        _ => Calibration::shipped(),
    }
    .expect("calibration");
    let driver = match connect(&device_kind, calibration, config, None) {
        Ok(driver) => driver,
        Err(refusal) => {
            println!("{device}: refused: {refusal}");
            return;
        }
    };
    let policy = FailSafePolicy {
        invalid_frame_limit: 2,
        watchdog_periods: 50,
    };
    let mut hand = FailSafeHand::new(driver, policy, PERIOD).expect("watchdog");
    let periods = (seconds / PERIOD.as_secs_f64()) as usize;
    let mut wake_ups = Vec::with_capacity(periods);
    let mut round_trips = Vec::with_capacity(periods);
    let fifo_active = fifo && set_scheduling(current_thread(), 10).is_ok();
    let torques = [6.36e-4, -6.36e-4];
    let period = PERIOD.as_nanos() as i128;
    let mut deadline = monotonic_nanoseconds() + period;
    let mut missed = 0;
    for _ in 0..periods {
        sleep_until(deadline);
        wake_ups.push(monotonic_nanoseconds() - deadline);
        match hand.step(&torques) {
            Ok(Some(reading)) => round_trips.push(reading.round_trip.as_nanos() as i128),
            Ok(None) => missed += 1,
            Err(fault) => {
                println!("  stopped: {fault}");
                break;
            }
        }
        deadline += period;
    }
    if fifo_active {
        // Back to SCHED_OTHER; failing to leave SCHED_FIFO is not possible for an unprivileged
        // lowering of the policy.
        let _ = set_scheduling(current_thread(), 0);
    }
    println!(
        "{device} {} ({} periods, {missed} missed):",
        if fifo_active {
            "SCHED_FIFO 10"
        } else if fifo {
            "SCHED_FIFO not permitted, SCHED_OTHER"
        } else {
            "SCHED_OTHER"
        },
        wake_ups.len()
    );
    percentiles("wake-up", &mut wake_ups);
    if !round_trips.is_empty() {
        percentiles("round trip", &mut round_trips);
    }
}

fn main() {
    let seconds: f64 = std::env::var("SOFTFINGER_HIL_BENCH_SECONDS")
        .ok()
        .and_then(|text| text.parse().ok())
        .unwrap_or(5.0);
    for (link, device, fifos) in [
        (&["--udp", "127.0.0.1:0"][..], "", &[false, true][..]),
        (&["--pty"][..], "serial:PATH", &[false, true][..]),
        (
            &["--protocol", "dynamixel", "--pty"][..],
            "dynamixel:PATH",
            &[false][..],
        ),
        (
            &["--protocol", "dynamixel", "--pty"][..],
            "dynamixel:PATH?baud=1000000",
            &[false, true][..],
        ),
        (
            &["--protocol", "canopen-slcan", "--pty"][..],
            "canopen-slcan:PATH",
            &[false, true][..],
        ),
    ] {
        for &fifo in fifos {
            let (mut child, stdout, device) = start_emulator(link, device);
            run(&device, seconds, fifo);
            child.kill().expect("the emulator stops");
            child.wait().expect("the emulator is reaped");
            drop(stdout);
        }
    }
}
