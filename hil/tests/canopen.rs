//! The CANopen backend against its emulator (an SLCAN adapter with two CiA 402 drives on a
//! pseudo terminal, in process): in lockstep the readings follow the core's plant driven by the
//! torques the drives applied; every injected fault ends in the safe stop within the period it
//! was detected in and leaves no drive enabled; bad configurations each give one error that
//! names the problem, within the start-up timeout; a host that goes silent in real time is
//! stopped by the drives' heartbeat consumers within their 20 ms.

mod common;

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use common::{grasp_torques, push_and_back_off as torques};
use softfinger::plant::PlantModel;
use softfinger::ContactLaw;
use softfinger_hil::calibration::CIA402_CALIBRATION;
use softfinger_hil::canopen::{self, CanopenDriver};
use softfinger_hil::emulator::{
    EmulatorConfig, EmulatorEvent, EmulatorReport, FaultInjection, Mode,
};
use softfinger_hil::protocol::FaultFlags;
use softfinger_hil::transport::open_pseudo_terminal;
use softfinger_hil::{
    Calibration, Device, DriverConfig, FailSafeHand, FailSafePolicy, Fault, FaultCause, HandDriver,
};

const PERIOD: Duration = Duration::from_millis(2);
const OPERATION_ENABLED: &str = "OPERATION ENABLED";

fn calibration() -> Calibration {
    Calibration::parse(CIA402_CALIBRATION, "cia402-pair.toml").unwrap()
}

fn emulator_config(mode: Mode) -> EmulatorConfig {
    let mut config = EmulatorConfig::experiment(mode).unwrap();
    config.calibration = calibration();
    config
}

/// The CANopen emulator in a thread of the test, on a new pseudo terminal.
struct Emulator {
    path: String,
    events: Receiver<EmulatorEvent>,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<EmulatorReport>>,
}

impl Emulator {
    fn start(config: EmulatorConfig) -> Emulator {
        let (link, path) = open_pseudo_terminal(Duration::from_secs(5)).unwrap();
        let (sender, events) = mpsc::channel();
        let stop = Arc::new(AtomicBool::new(false));
        let thread_stop = Arc::clone(&stop);
        let thread = std::thread::spawn(move || {
            canopen::emulator::run(&config, link, &thread_stop, &mut |event| {
                let _ = sender.send(*event);
            })
            .unwrap()
        });
        Emulator {
            path,
            events,
            stop,
            thread: Some(thread),
        }
    }

    fn device(&self, options: &str) -> Device {
        Device::parse(&format!("canopen-slcan:{}{options}", self.path)).unwrap()
    }

    fn finish(mut self) -> EmulatorReport {
        self.stop.store(true, Ordering::Relaxed);
        self.thread.take().unwrap().join().unwrap()
    }

    /// Waits for the first event `wanted` accepts.
    fn wait_for(&self, wanted: impl Fn(&EmulatorEvent) -> bool) -> EmulatorEvent {
        let deadline = Instant::now() + Duration::from_secs(20);
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            match self.events.recv_timeout(left) {
                Ok(event) if wanted(&event) => return event,
                Ok(_) => {}
                Err(error) => panic!("no such emulator event: {error}"),
            }
        }
    }
}

impl Drop for Emulator {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// Timeouts for a loaded test machine: seconds, not periods.
fn test_config() -> DriverConfig {
    DriverConfig {
        period: PERIOD,
        reply_timeout: Duration::from_millis(500),
        handshake_timeout: Duration::from_secs(2),
        write_timeout: Duration::from_secs(2),
        board_watchdog: Duration::from_secs(10),
    }
}

fn connect(emulator: &Emulator) -> CanopenDriver {
    CanopenDriver::connect(&emulator.device(""), calibration(), test_config()).unwrap()
}

#[test]
fn lockstep_follows_the_plant_driven_by_the_applied_torques() {
    let emulator = Emulator::start(emulator_config(Mode::Lockstep));
    let mut driver = connect(&emulator);
    assert_eq!(driver.finger_count(), 2);
    let config = emulator_config(Mode::Lockstep);
    let calibration = calibration();
    let model = PlantModel::new(&config.parameters, ContactLaw::Unilateral, 0.002).unwrap();
    let mut plant = model.initial_state(&config.parameters);
    let position_tolerance = 0.5 * calibration.metres_per_count(0) + 1e-12;
    // Half a unit of 0x606C (1 rev/min) at the fingertip.
    let velocity_tolerance =
        0.5 * calibration.canopen.as_ref().unwrap().velocity_unit * 1.59e-4 + 1e-12;
    let (start, _) = model.finger_motion(&plant, 0);
    let mut travel: f64 = 0.0;
    for k in 0..400 {
        let reading = driver.exchange(&torques(k)).unwrap();
        assert_eq!(reading.fault_flags.0, 0);
        for (finger, measurement) in reading.fingers().iter().enumerate() {
            // The drive applies the per-mille torque sent, which the reading reports as a
            // current, and measures exactly that torque.
            let applied = measurement.current * calibration.torque_constant[finger];
            assert!((measurement.motor_torque.unwrap() - applied).abs() < 1e-12);
            assert!((applied - torques(k)[finger]).abs() <= 0.5 * 0.016e-3 + 1e-12);
            model.set_torque(&mut plant, finger, applied);
        }
        model.advance(&mut plant, 0.002).unwrap();
        common::assert_follows_the_plant(
            k,
            &reading,
            &model,
            &plant,
            position_tolerance,
            velocity_tolerance,
        );
        travel = travel.max((reading.fingers()[0].position - start).abs());
    }
    assert!(travel > 100.0 * calibration.metres_per_count(0), "{travel}");
    drop(driver);
    let report = emulator.finish();
    assert_eq!(report.commands, 400, "one SYNC per exchange");
    assert_eq!(report.rejected_frames, 0);
    assert_no_drive_left_enabled(&report);
}

/// Every node's last power state in the report is not OPERATION ENABLED.
fn assert_no_drive_left_enabled(report: &EmulatorReport) {
    for node in [1, 2] {
        let last = report.events.iter().rev().find_map(|event| match event {
            EmulatorEvent::DriveState { node: at, to, .. } if *at == node => Some(*to),
            _ => None,
        });
        assert!(
            last.is_some_and(|state| state != OPERATION_ENABLED),
            "node {node} ends in {last:?}: {:?}",
            report.events
        );
    }
}

const POLICY: FailSafePolicy = FailSafePolicy {
    invalid_frame_limit: 0,
    watchdog_periods: 0,
};

/// Runs a lockstep emulator with `faults`, steps the fail-safe hand until it faults, and checks
/// that both drives left OPERATION ENABLED at the drive time of the injected fault's SYNC (no
/// further period passed: the safe stop is an SDO, which needs no SYNC) and stay off.
fn injected(faults: FaultInjection) -> Fault {
    let mut config = emulator_config(Mode::Lockstep);
    config.faults = faults;
    let emulator = Emulator::start(config);
    let driver: Box<dyn HandDriver> = Box::new(connect(&emulator));
    let mut hand = FailSafeHand::new(driver, POLICY, PERIOD).unwrap();
    let fault = (0..200)
        .find_map(|_| hand.step(&grasp_torques()).err())
        .expect("a fault within 200 steps");
    assert_eq!(fault.safe_stop_error, None, "{fault}");
    for node in [1, 2] {
        emulator.wait_for(|event| {
            matches!(event, EmulatorEvent::DriveState { node: at, from: OPERATION_ENABLED, .. } if *at == node)
        });
    }
    drop(hand);
    let report = emulator.finish();
    let injected_at = report
        .events
        .iter()
        .find_map(|event| match event {
            EmulatorEvent::FaultInjected { board_time_us, .. } => Some(*board_time_us),
            _ => None,
        })
        .unwrap();
    for node in [1, 2] {
        let stopped_at = report
            .events
            .iter()
            .find_map(|event| match event {
                EmulatorEvent::DriveState {
                    node: at,
                    from: OPERATION_ENABLED,
                    drive_time_us,
                    ..
                } if *at == node => Some(*drive_time_us),
                _ => None,
            })
            .unwrap();
        assert!(
            stopped_at <= injected_at + 2000,
            "node {node} left OPERATION ENABLED at {stopped_at} us, the fault came at {injected_at} us: {:?}",
            report.events
        );
    }
    assert_no_drive_left_enabled(&report);
    fault
}

#[test]
fn lost_tpdos_end_in_the_safe_stop() {
    let fault = injected(FaultInjection {
        drop_every: Some(7),
        ..FaultInjection::default()
    });
    assert_eq!(fault.cause, FaultCause::ReplyTimeout, "{fault}");
    assert!(fault.message.contains("command 7"), "{fault}");
}

#[test]
fn a_garbled_line_ends_in_the_safe_stop() {
    let fault = injected(FaultInjection {
        corrupt_crc_every: Some(5),
        ..FaultInjection::default()
    });
    assert_eq!(fault.cause, FaultCause::InvalidFrames, "{fault}");
    assert!(fault.message.contains("not a hexadecimal digit"), "{fault}");
}

#[test]
fn late_tpdos_end_in_the_safe_stop() {
    let fault = injected(FaultInjection {
        delay: Some(Duration::from_secs(1)),
        ..FaultInjection::default()
    });
    assert_eq!(fault.cause, FaultCause::ReplyTimeout, "{fault}");
}

#[test]
fn a_stalled_bus_ends_in_the_safe_stop() {
    let fault = injected(FaultInjection {
        stall_after: Some(0.02),
        ..FaultInjection::default()
    });
    assert_eq!(fault.cause, FaultCause::ReplyTimeout, "{fault}");
    assert!(fault.message.contains("command 10"), "{fault}");
}

#[test]
fn a_drive_fault_ends_in_the_safe_stop_naming_its_emcy() {
    let fault = injected(FaultInjection {
        fault_flags_at: Some((FaultFlags(FaultFlags::OVERCURRENT), 0.01)),
        ..FaultInjection::default()
    });
    assert_eq!(fault.cause, FaultCause::BoardFault, "{fault}");
    assert!(
        fault
            .message
            .contains("node 1 reports EMCY 0x2310 (continuous over-current)"),
        "{fault}"
    );
}

#[test]
fn a_single_garbled_line_within_the_tolerance_is_a_missed_period() {
    let mut config = emulator_config(Mode::Lockstep);
    config.faults.corrupt_crc_every = Some(3);
    let emulator = Emulator::start(config);
    let policy = FailSafePolicy {
        invalid_frame_limit: 1,
        watchdog_periods: 0,
    };
    let mut hand = FailSafeHand::new(connect(&emulator), policy, PERIOD).unwrap();
    let outcomes: Vec<bool> = (0..9)
        .map(|_| hand.step(&grasp_torques()).unwrap().is_some())
        .collect();
    // The rest of a garbled period is dropped before the next one: no reading is stale.
    assert_eq!(
        outcomes,
        [true, true, false, true, true, false, true, true, false]
    );
}

/// The error of a start-up against the emulator with `device_options` and `calibration`,
/// and how long it took.
fn startup_error(device_options: &str, calibration: Calibration) -> (String, Duration) {
    let emulator = Emulator::start(emulator_config(Mode::Lockstep));
    let mut config = test_config();
    config.handshake_timeout = Duration::from_millis(300);
    let started = Instant::now();
    let error = CanopenDriver::connect(&emulator.device(device_options), calibration, config)
        .err()
        .expect("the start-up fails");
    let report = emulator.finish();
    assert!(
        !report.events.iter().any(|event| matches!(
            event,
            EmulatorEvent::DriveState {
                to: OPERATION_ENABLED,
                ..
            }
        )),
        "{:?}",
        report.events
    );
    (error.to_string(), started.elapsed())
}

#[test]
fn a_wrong_device_type_is_refused_naming_it() {
    let mut wrong = calibration();
    wrong.canopen.as_mut().unwrap().device_type = 0x0191;
    let (error, _) = startup_error("", wrong);
    assert!(
        error.contains(
            "node 1 has device type 0x00020192 (profile 0x0192), the calibration expects \
             profile 0x0191"
        ),
        "{error}"
    );
}

#[test]
fn another_rated_torque_is_refused_naming_it() {
    let mut wrong = calibration();
    wrong.canopen.as_mut().unwrap().rated_torque[1] = 0.02;
    let (error, _) = startup_error("", wrong);
    assert!(
        error.contains("node 2 has rated torque 0x6076 = 0.016 N m, the calibration says rated_torque[2] = 0.02 N m"),
        "{error}"
    );
}

#[test]
fn a_missing_node_is_named_within_the_start_up_timeout() {
    let (error, took) = startup_error("?nodes=1,3", calibration());
    assert!(
        error.contains("node 3 sent no boot-up within 500ms"),
        "{error}"
    );
    assert!(took < Duration::from_secs(5), "{took:?}");
}

#[test]
fn a_bitrate_that_cannot_carry_the_period_is_refused_with_what_would() {
    let (error, _) = startup_error("?bitrate=250000", calibration());
    assert!(
        error.contains("3080 us at 250000 bit/s")
            && error.contains("a bitrate of 800000 bit/s or more, or a period of at least 6.2 ms"),
        "{error}"
    );
}

#[test]
fn a_port_without_an_adapter_and_a_missing_port_each_give_one_clear_error() {
    // A pseudo terminal nobody answers on: no SLCAN adapter.
    let (_silent, path) = open_pseudo_terminal(Duration::from_secs(1)).unwrap();
    let mut config = test_config();
    config.handshake_timeout = Duration::from_millis(200);
    let device = Device::parse(&format!("canopen-slcan:{path}")).unwrap();
    let error = CanopenDriver::connect(&device, calibration(), config)
        .err()
        .unwrap()
        .to_string();
    assert!(
        error.contains("no SLCAN adapter answered \"C\" within 200ms"),
        "{error}"
    );
    let device = Device::parse("canopen-slcan:/dev/no-such-adapter").unwrap();
    let error = CanopenDriver::connect(&device, calibration(), config)
        .err()
        .unwrap();
    assert_eq!(FaultCause::of(&error), FaultCause::Transport, "{error}");
    assert!(
        error.to_string().contains("/dev/no-such-adapter"),
        "{error}"
    );
}

/// Runs only as the host process of the kill test (`common::kill_host`).
#[test]
fn host_child() {
    common::run_host_until_killed(|device| {
        let mut config = DriverConfig::for_period(PERIOD);
        config.reply_timeout = Duration::from_millis(100);
        Box::new(CanopenDriver::connect(device, calibration(), config).unwrap())
    });
}

#[test]
fn a_host_killed_with_sigkill_is_stopped_by_the_drives_heartbeat_consumers() {
    let emulator = Emulator::start(emulator_config(Mode::RealTime));
    common::kill_host(&emulator.device(""));
    let report = assert_stopped_by_the_heartbeat_consumers(emulator);
    assert!(report.events.iter().any(|event| matches!(
        event,
        EmulatorEvent::DriveState { to, .. } if *to == OPERATION_ENABLED
    )));
}

#[test]
fn a_host_that_goes_silent_is_stopped_by_the_drives_heartbeat_consumers() {
    let emulator = Emulator::start(emulator_config(Mode::RealTime));
    // The defaults: the drives' heartbeat consumer at 10 periods, 20 ms.
    let mut config = DriverConfig::for_period(PERIOD);
    config.reply_timeout = Duration::from_millis(100);
    let mut driver = CanopenDriver::connect(&emulator.device(""), calibration(), config).unwrap();
    let mut next = Instant::now();
    for _ in 0..50 {
        driver.exchange(&grasp_torques()).unwrap();
        next += PERIOD;
        std::thread::sleep(next.saturating_duration_since(Instant::now()));
    }
    // The host dies: no safe stop, no more heartbeats (the link stays open, as a hung host's).
    std::mem::forget(driver);
    assert_stopped_by_the_heartbeat_consumers(emulator);
}

/// Waits until the drives' heartbeat consumers stop a host that went silent; checks that they
/// fired after their consumer time (20 ms, checked once a period: 2 ms) and left no drive
/// enabled; returns the emulator's report.
fn assert_stopped_by_the_heartbeat_consumers(emulator: Emulator) -> EmulatorReport {
    let lost =
        emulator.wait_for(|event| matches!(event, EmulatorEvent::HeartbeatLost { node: 1, .. }));
    let report = emulator.finish();
    let EmulatorEvent::HeartbeatLost { silent_us, .. } = lost else {
        unreachable!()
    };
    assert!((20_000..=22_000).contains(&silent_us), "{silent_us} us");
    for node in [1, 2] {
        assert!(report.events.iter().any(|event| matches!(
            event,
            EmulatorEvent::HeartbeatLost { node: at, .. } if *at == node
        )));
    }
    assert_no_drive_left_enabled(&report);
    report
}

#[test]
fn a_socketcan_device_without_kernel_can_support_or_interface_is_fault_1_naming_it() {
    // This machine's kernel has no PF_CAN; on one that has it, the interface does not exist.
    let has_can = std::path::Path::new("/proc/net/can").exists();
    let (text, expected) = if has_can {
        (
            "canopen-socketcan:nosuchcan0?nodes=1,2",
            "no CAN interface \"nosuchcan0\"",
        )
    } else {
        (
            "canopen-socketcan:can0?nodes=1,2",
            "the kernel has no CAN support (PF_CAN",
        )
    };
    let device = Device::parse(text).unwrap();
    let started = Instant::now();
    let error = softfinger_hil::connect(&device, calibration(), test_config(), None)
        .err()
        .unwrap();
    assert!(started.elapsed() < Duration::from_secs(1), "no hang");
    assert_eq!(FaultCause::of(&error).code(), 1, "{error}");
    let message = error.to_string();
    assert!(
        message.contains(expected) && message.contains(text.split('?').next().unwrap()),
        "{message}"
    );
    if !has_can {
        assert!(
            message.contains("load the can and can_raw modules"),
            "{message}"
        );
    }
}
