//! Shared by the integration tests: an in-process emulator on a pseudo terminal or on UDP at
//! 127.0.0.1, and a driver configuration with generous timeouts for a loaded machine.

#![allow(dead_code)] // Each test file uses its own part of this module.

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::Duration;

use softfinger_hil::emulator::{self, EmulatorConfig, EmulatorEvent, EmulatorReport, Mode};
use softfinger_hil::transport::{bind_udp_board, open_pseudo_terminal};
use softfinger_hil::{BoardDriver, Calibration, Device, DriverConfig};

/// The board period of the experiment.
pub const PERIOD: Duration = Duration::from_millis(2);
/// Longest wait for anything the emulator is expected to report.
pub const EVENT_TIMEOUT: Duration = Duration::from_secs(20);

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkKind {
    PseudoTerminal,
    Udp,
}

/// An emulator running in a thread of the test.
pub struct RunningEmulator {
    pub device: Device,
    pub events: Receiver<EmulatorEvent>,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<EmulatorReport>>,
}

impl RunningEmulator {
    /// Starts the emulator in lockstep with `config` on a new link of `kind`.
    pub fn start(config: EmulatorConfig, kind: LinkKind) -> RunningEmulator {
        let (link, device) = match kind {
            LinkKind::PseudoTerminal => {
                let (link, path) = open_pseudo_terminal(Duration::from_secs(5)).unwrap();
                (
                    link,
                    Device::parse(&format!("serial:{path}?baud=1000000")).unwrap(),
                )
            }
            LinkKind::Udp => {
                let (link, local) = bind_udp_board("127.0.0.1:0").unwrap();
                (link, Device::parse(&format!("udp:{local}")).unwrap())
            }
        };
        RunningEmulator::spawn(device, move |stop, events| {
            emulator::run(&config, link, stop, events).unwrap()
        })
    }

    /// Runs `serve` (an emulator's loop, given the stop flag and the event callback) in a
    /// thread; `device` is how a driver reaches it.
    pub fn spawn(
        device: Device,
        serve: impl FnOnce(&AtomicBool, &mut dyn FnMut(&EmulatorEvent)) -> EmulatorReport
            + Send
            + 'static,
    ) -> RunningEmulator {
        let (sender, events) = mpsc::channel();
        let stop = Arc::new(AtomicBool::new(false));
        let thread_stop = Arc::clone(&stop);
        let thread = std::thread::spawn(move || {
            serve(&thread_stop, &mut |event| {
                let _ = sender.send(*event);
            })
        });
        RunningEmulator {
            device,
            events,
            stop,
            thread: Some(thread),
        }
    }

    /// Waits for the first event that `wanted` accepts; panics after [`EVENT_TIMEOUT`].
    pub fn wait_for(&self, wanted: impl Fn(&EmulatorEvent) -> bool) -> EmulatorEvent {
        let deadline = std::time::Instant::now() + EVENT_TIMEOUT;
        loop {
            let left = deadline.saturating_duration_since(std::time::Instant::now());
            match self.events.recv_timeout(left) {
                Ok(event) if wanted(&event) => return event,
                Ok(_) => {}
                Err(error) => panic!("no such emulator event within {EVENT_TIMEOUT:?}: {error}"),
            }
        }
    }

    /// Stops the emulator (if it has not ended by itself) and returns its report.
    pub fn finish(mut self) -> EmulatorReport {
        self.stop.store(true, Ordering::Relaxed);
        self.thread.take().unwrap().join().unwrap()
    }
}

impl Drop for RunningEmulator {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// The experiment's emulator in lockstep.
pub fn lockstep_config() -> EmulatorConfig {
    EmulatorConfig::experiment(Mode::Lockstep).unwrap()
}

/// Driver timing for tests: seconds, not periods.
pub fn test_driver_config() -> DriverConfig {
    DriverConfig {
        period: PERIOD,
        reply_timeout: Duration::from_secs(2),
        handshake_timeout: Duration::from_secs(10),
        write_timeout: Duration::from_secs(5),
        board_watchdog: Duration::from_secs(10),
    }
}

pub fn connect(emulator: &RunningEmulator, config: DriverConfig) -> BoardDriver {
    BoardDriver::connect(
        &emulator.device,
        Calibration::shipped().unwrap(),
        config,
        None,
    )
    .unwrap()
}

/// Torques (N m) of step `k` of the lockstep runs: the grasp, with finger 1 pushing 1 N harder
/// for the first 100 steps and finger 2 backing off by 1.5 N for the next 100 (so a contact
/// may open).
pub fn push_and_back_off(k: usize) -> [f64; 2] {
    let [first, second] = grasp_torques();
    let push = 1.59e-4;
    match k {
        0..100 => [first + push, second],
        100..200 => [first, second + 1.5 * push],
        _ => [first, second],
    }
}

/// Joint torques (N m) that hold the experiment's grasp (+-4 N through D = 1.59e-4 m/rad).
pub fn grasp_torques() -> [f64; 2] {
    let grasp = 4.0 * 1.59e-4;
    [grasp, -grasp]
}

/// The built `softfinger-hand-emulator` binary, its stdout read line by line in a thread.
pub struct EmulatorProcess {
    child: Child,
    /// The stdout lines after the first.
    pub lines: Receiver<String>,
    reader: Option<JoinHandle<()>>,
    /// The link from the first line: `serial:/dev/pts/N` or `udp:HOST:PORT`.
    pub device: Device,
}

impl EmulatorProcess {
    /// Starts the binary with `arguments` and reads the link it names.
    pub fn start(arguments: &[&str]) -> EmulatorProcess {
        let mut child = Command::new(env!("CARGO_BIN_EXE_softfinger-hand-emulator"))
            .args(arguments)
            .stdout(Stdio::piped())
            .spawn()
            .unwrap();
        let (sender, lines) = mpsc::channel();
        let stdout = child.stdout.take().unwrap();
        let reader = std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if sender.send(line).is_err() {
                    break;
                }
            }
        });
        let first = lines.recv_timeout(EVENT_TIMEOUT).unwrap();
        let device = match first.split_once(' ') {
            Some(("pty", path)) => format!("serial:{path}"),
            Some(("udp", address)) => format!("udp:{address}"),
            _ => panic!("unexpected first line {first:?}"),
        };
        EmulatorProcess {
            child,
            lines,
            reader: Some(reader),
            device: Device::parse(&device).unwrap(),
        }
    }

    /// Reads at most `limit` lines up to the first that starts with `prefix`; returns the
    /// lines before it and that line. Panics if none comes within the limits.
    pub fn lines_until(&self, prefix: &str, limit: usize) -> (Vec<String>, String) {
        let mut before = Vec::new();
        for _ in 0..limit {
            let line = self.lines.recv_timeout(EVENT_TIMEOUT).unwrap();
            if line.starts_with(prefix) {
                return (before, line);
            }
            before.push(line);
        }
        panic!("no line starting with {prefix:?} in {limit} lines: {before:?}");
    }
}

impl Drop for EmulatorProcess {
    fn drop(&mut self) {
        // The child of this test: killed by its handle, then reaped.
        let _ = self.child.kill();
        let _ = self.child.wait();
        if let Some(reader) = self.reader.take() {
            let _ = reader.join();
        }
    }
}

/// Asserts that every finger of `reading` (after `step` exchanges) is within `position_tolerance`
/// (m) and `velocity_tolerance` (m/s) of the core's plant `plant`, and reads no pad.
pub fn assert_follows_the_plant(
    step: usize,
    reading: &softfinger_hil::HandReading,
    model: &softfinger::plant::PlantModel,
    plant: &softfinger::plant::PlantData,
    position_tolerance: f64,
    velocity_tolerance: f64,
) {
    for (finger, measurement) in reading.fingers().iter().enumerate() {
        let (position, velocity) = model.finger_motion(plant, finger);
        assert!(
            (measurement.position - position).abs() <= position_tolerance,
            "step {step} finger {finger}: {} m read, {position} m in the plant",
            measurement.position
        );
        assert!(
            (measurement.velocity.unwrap() - velocity).abs() <= velocity_tolerance,
            "step {step} finger {finger}: {:?} m/s read, {velocity} m/s in the plant",
            measurement.velocity
        );
        assert_eq!(measurement.tactile_force, None);
    }
}

/// The environment variable that makes a test binary's `host_child` test the host of a kill
/// test: it holds the device string to drive.
pub const HOST_CHILD_ENVIRONMENT: &str = "SOFTFINGER_HIL_HOST_CHILD";
/// Real-time exchanges the host makes before the parent kills it.
pub const EXCHANGES_BEFORE_KILL: u32 = 25;

/// Runs only as the child of `kill_host`: connects through `connect` and exchanges the grasp
/// torques once per period, printing each returned exchange, until it is killed.
pub fn run_host_until_killed(connect: impl FnOnce(&Device) -> Box<dyn softfinger_hil::HandDriver>) {
    use std::io::Write;
    let Ok(device) = std::env::var(HOST_CHILD_ENVIRONMENT) else {
        return;
    };
    let mut driver = connect(&Device::parse(&device).unwrap());
    let mut stdout = std::io::stdout();
    let mut next = std::time::Instant::now();
    // Bounded, in case the parent dies first: 100 s of periods.
    for exchange in 1..=50_000u32 {
        driver.exchange(&grasp_torques()).unwrap();
        writeln!(stdout, "exchanged {exchange}").unwrap();
        stdout.flush().unwrap();
        next += PERIOD;
        std::thread::sleep(next.saturating_duration_since(std::time::Instant::now()));
    }
}

/// Runs this test binary's `host_child` test as a separate process driving `device`, and sends
/// it SIGKILL after `EXCHANGES_BEFORE_KILL` returned exchanges: no safe stop, no exit handler,
/// the kernel closes its file descriptors. Returns the instant of the kill.
pub fn kill_host(device: &Device) -> std::time::Instant {
    let mut child = Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "host_child",
            "--nocapture",
            "--test-threads",
            "1",
        ])
        .env(HOST_CHILD_ENVIRONMENT, device.to_string())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut returned = 0;
    for line in BufReader::new(child.stdout.take().unwrap())
        .lines()
        .map_while(Result::ok)
    {
        if let Some(count) = line.strip_prefix("exchanged ") {
            returned = count.parse().unwrap();
            if returned >= EXCHANGES_BEFORE_KILL {
                break;
            }
        }
    }
    // std's Child::kill sends SIGKILL.
    child.kill().unwrap();
    let killed = std::time::Instant::now();
    child.wait().unwrap();
    assert!(
        returned >= EXCHANGES_BEFORE_KILL,
        "the host stopped after {returned} exchanges"
    );
    killed
}
