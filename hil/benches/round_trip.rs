//! Driver-level timing against the emulator binary in real-time mode, over UDP and a pseudo
//! terminal: the host wakes on absolute 2 ms deadlines (clock_nanosleep, CLOCK_MONOTONIC,
//! TIMER_ABSTIME) and does one fail-safe step per period. Prints wake-up latency (actual minus
//! planned wake-up) and round trip (command written to state decoded), p50 / p99 / max, with
//! SCHED_FIFO when the process may use it and without.
//!
//! `cargo bench -p softfinger-hil --bench round_trip` (seconds per run:
//! `SOFTFINGER_HIL_BENCH_SECONDS`, default 5). Not a test: nothing here asserts timing.

use std::io::{BufRead, BufReader};
use std::process::{Child, ChildStdout, Command, Stdio};
use std::time::Duration;

use softfinger_hil::{
    BoardDriver, Calibration, Device, DriverConfig, FailSafeHand, FailSafePolicy, HandDriver,
};

const PERIOD: Duration = Duration::from_millis(2);

fn now() -> libc::timespec {
    let mut time = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: writes one timespec through a valid pointer.
    unsafe { libc::clock_gettime(libc::CLOCK_MONOTONIC, &mut time) };
    time
}

fn nanoseconds(time: &libc::timespec) -> i128 {
    i128::from(time.tv_sec) * 1_000_000_000 + i128::from(time.tv_nsec)
}

fn timespec(nanoseconds: i128) -> libc::timespec {
    libc::timespec {
        tv_sec: (nanoseconds / 1_000_000_000) as libc::time_t,
        tv_nsec: (nanoseconds % 1_000_000_000) as libc::c_long,
    }
}

/// Sleeps until the absolute monotonic time `deadline` (ns).
fn sleep_until(deadline: i128) {
    let target = timespec(deadline);
    // SAFETY: a valid timespec; the remaining-time pointer may be null with TIMER_ABSTIME.
    while unsafe {
        libc::clock_nanosleep(
            libc::CLOCK_MONOTONIC,
            libc::TIMER_ABSTIME,
            &target,
            std::ptr::null_mut(),
        )
    } == libc::EINTR
    {}
}

/// Switches this thread to SCHED_FIFO at `priority` (or back to SCHED_OTHER at 0).
fn set_fifo(priority: i32) -> bool {
    let policy = if priority > 0 {
        libc::SCHED_FIFO
    } else {
        libc::SCHED_OTHER
    };
    let parameter = libc::sched_param {
        sched_priority: priority,
    };
    // SAFETY: a valid sched_param for the calling thread (pid 0).
    unsafe { libc::sched_setscheduler(0, policy, &parameter) == 0 }
}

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

fn start_emulator(link: &[&str]) -> (Child, BufReader<ChildStdout>, String) {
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
        Some(("pty", path)) => format!("serial:{path}"),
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
    let driver = BoardDriver::connect(
        &Device::parse(device).expect("device"),
        Calibration::shipped().expect("calibration"),
        config,
        None,
    )
    .expect("handshake");
    let policy = FailSafePolicy {
        invalid_frame_limit: 2,
        watchdog_periods: 50,
    };
    let mut hand = FailSafeHand::new(driver, policy, PERIOD).expect("watchdog");
    let periods = (seconds / PERIOD.as_secs_f64()) as usize;
    let mut wake_ups = Vec::with_capacity(periods);
    let mut round_trips = Vec::with_capacity(periods);
    let fifo_active = fifo && set_fifo(10);
    let torques = [6.36e-4, -6.36e-4];
    let period = PERIOD.as_nanos() as i128;
    let mut deadline = nanoseconds(&now()) + period;
    let mut missed = 0;
    for _ in 0..periods {
        sleep_until(deadline);
        wake_ups.push(nanoseconds(&now()) - deadline);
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
        set_fifo(0);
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
    for link in [&["--udp", "127.0.0.1:0"][..], &["--pty"][..]] {
        for fifo in [false, true] {
            let (mut child, stdout, device) = start_emulator(link);
            run(&device, seconds, fifo);
            child.kill().expect("the emulator stops");
            child.wait().expect("the emulator is reaped");
            drop(stdout);
        }
    }
}
