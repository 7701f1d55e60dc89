//! The Dynamixel backend against its emulator over a pseudo terminal: lockstep exchanges follow
//! the core's plant driven by the same (quantised) Goal Currents; every injected fault ends in
//! the safe stop within one period of its detection and leaves no servo's torque on; a wrong
//! model, a missing id, an unreachable port and a baud that cannot keep the period each give
//! one clear error; a host that goes silent leaves the stop to the servos' Bus Watchdog.

mod common;

use std::time::{Duration, Instant};

use common::{grasp_torques, push_and_back_off, test_driver_config, RunningEmulator, PERIOD};
use softfinger::plant::PlantModel;
use softfinger::ContactLaw;
use softfinger_hil::calibration::XM430_CALIBRATION;
use softfinger_hil::driver::DriverConfig;
use softfinger_hil::dynamixel::control_table::hardware_error;
use softfinger_hil::dynamixel::driver::DynamixelDriver;
use softfinger_hil::dynamixel::emulator::{self, BusSettings};
use softfinger_hil::emulator::{
    EmulatorConfig, EmulatorEvent, EmulatorReport, FaultInjection, Mode,
};
use softfinger_hil::protocol::BoardStatus;
use softfinger_hil::transport::open_pseudo_terminal;
use softfinger_hil::{
    Calibration, Device, DriverError, FailSafeHand, FailSafePolicy, FaultCause, HandDriver,
    SafeStopReason,
};

const STEPS: usize = 400;

/// The shipped XM430-W350 pair's units with case E's motor and transmission (the emulated
/// hand's): an XM430's own 1.78 N m/A would put case E's torques below one current unit.
fn calibration() -> Calibration {
    let mut calibration = Calibration::parse(XM430_CALIBRATION, "xm430-w350-pair.toml").unwrap();
    for finger in 1..=2 {
        calibration
            .override_value(&format!("torque_constant[{finger}]"), 0.0261)
            .unwrap();
        calibration
            .override_value(&format!("transmission[{finger}]"), 1.59e-4)
            .unwrap();
    }
    calibration
}

fn config(mode: Mode) -> EmulatorConfig {
    let mut config = EmulatorConfig::experiment(mode).unwrap();
    config.calibration = calibration();
    config
}

/// The emulator on a new pseudo terminal, and its device string at `baud` with `ids`.
fn start(config: EmulatorConfig, settings: BusSettings, ids: &str) -> (RunningEmulator, Device) {
    let (link, path) = open_pseudo_terminal(Duration::from_secs(5)).unwrap();
    let device = Device::parse(&format!("dynamixel:{path}?baud=1000000&ids={ids}")).unwrap();
    let running = RunningEmulator::spawn(device.clone(), move |stop, events| {
        emulator::run(&config, &settings, link, stop, events).unwrap()
    });
    (running, device)
}

fn connect(device: &Device, config: DriverConfig) -> Result<DynamixelDriver, DriverError> {
    DynamixelDriver::connect(device, calibration(), config, None)
}

/// Whether the last Torque Enable event of every id is off (or its Bus Watchdog tripped later).
fn no_torque_left_on(report: &EmulatorReport, ids: &[u8]) -> bool {
    ids.iter().all(|&wanted| {
        let last = report.events.iter().rev().find_map(|event| match *event {
            EmulatorEvent::TorqueEnable { id, enabled, .. } if id == wanted => Some(enabled),
            EmulatorEvent::BusWatchdogTripped { id, .. } if id == wanted => Some(false),
            _ => None,
        });
        last != Some(true)
    })
}

#[test]
fn lockstep_exchanges_follow_the_plant_driven_by_the_quantised_goal_currents() {
    let emulator_config = config(Mode::Lockstep);
    let (emulator, device) = start(emulator_config.clone(), BusSettings::xm430_pair(), "1,2");
    let mut driver = connect(&device, test_driver_config()).unwrap();
    let calibration = calibration();
    let units = calibration.dynamixel.clone().unwrap();
    let model = PlantModel::new(
        &emulator_config.parameters,
        ContactLaw::Unilateral,
        PERIOD.as_secs_f64(),
    )
    .unwrap();
    let mut plant = model.initial_state(&emulator_config.parameters);
    // The start-up's five timed Sync Reads do not move the hand; the initial reading neither.
    let initial = driver.read_disabled().unwrap();
    assert!(!initial.status.contains(BoardStatus::DRIVERS_ENABLED));
    let position_tolerance = 0.5 * calibration.metres_per_count(0) + 1e-12;
    // Half a velocity unit at the fingertip (m/s).
    let velocity_tolerance =
        0.5 * units.velocity_unit * std::f64::consts::TAU / 60.0 * 1.59e-4 + 1e-12;
    let mut largest_travel: f64 = 0.0;
    let (start_position, _) = model.finger_motion(&plant, 0);
    for k in 0..STEPS {
        let reading = driver.exchange(&push_and_back_off(k)).unwrap();
        assert!(reading.status.contains(BoardStatus::DRIVERS_ENABLED));
        for (finger, measurement) in reading.fingers().iter().enumerate() {
            // A whole number of current units was sent, and the servo drove exactly that.
            let units_sent = measurement.current / units.current_unit;
            assert!((units_sent - units_sent.round()).abs() < 1e-9);
            let torque = calibration.torque_for_current(finger, measurement.current);
            assert!((measurement.motor_torque.unwrap() - torque).abs() < 1e-15);
            model.set_torque(&mut plant, finger, torque);
        }
        model.advance(&mut plant, PERIOD.as_secs_f64()).unwrap();
        common::assert_follows_the_plant(
            k,
            &reading,
            &model,
            &plant,
            position_tolerance,
            velocity_tolerance,
        );
        largest_travel = largest_travel.max((reading.fingers()[0].position - start_position).abs());
    }
    assert!(
        largest_travel > 100.0 * calibration.metres_per_count(0),
        "{largest_travel}"
    );
    driver.safe_stop(SafeStopReason::SessionEnd).unwrap();
    drop(driver);
    let report = emulator.finish();
    // The STEPS torque commands and the safe stop's Goal Current 0.
    assert_eq!(report.commands as usize, STEPS + 1);
    assert_eq!(report.rejected_frames, 0);
    assert_eq!(report.first_safe_stop_sequence(), Some(STEPS as u32 + 1));
    assert!(no_torque_left_on(&report, &[1, 2]), "{:?}", report.events);
}

const POLICY: FailSafePolicy = FailSafePolicy {
    invalid_frame_limit: 0,
    watchdog_periods: 0,
};

/// Steps a fail-safe hand on an emulator with `faults` (and `settings`) until it faults; checks
/// the safe stop followed within one period and left no torque on. Returns the fault.
fn injected(faults: FaultInjection, settings: BusSettings) -> softfinger_hil::Fault {
    let mut emulator_config = config(Mode::Lockstep);
    emulator_config.faults = faults;
    let (emulator, device) = start(emulator_config, settings, "1,2");
    let mut driver_config = test_driver_config();
    driver_config.reply_timeout = Duration::from_millis(200);
    let driver = connect(&device, driver_config).unwrap();
    let mut hand = FailSafeHand::new(Box::new(driver), POLICY, PERIOD).unwrap();
    let fault = (0..100)
        .find_map(|_| hand.step(&grasp_torques()).err())
        .expect("a fault within 100 steps");
    assert_eq!(fault.safe_stop_error, None, "{fault}");
    emulator.wait_for(|event| matches!(event, EmulatorEvent::SafeStopReceived { .. }));
    drop(hand);
    let report = emulator.finish();
    let detected = report.first_fault_sequence().unwrap();
    let stopped = report.first_safe_stop_sequence().unwrap();
    // Within one torque command: the safe stop's Goal Current 0 is the next one, unless a
    // servo had already shut down (then it is no torque command of the whole hand).
    assert!(
        (detected..=detected + 1).contains(&stopped),
        "{:?}",
        report.events
    );
    assert!(no_torque_left_on(&report, &[1, 2]), "{:?}", report.events);
    fault
}

#[test]
fn a_dropped_status_packet_ends_in_the_safe_stop() {
    let faults = FaultInjection {
        drop_every: Some(12),
        ..FaultInjection::default()
    };
    let fault = injected(faults, BusSettings::xm430_pair());
    assert_eq!(fault.cause, FaultCause::ReplyTimeout, "{fault}");
}

#[test]
fn a_corrupt_crc_ends_in_the_safe_stop_and_is_named() {
    let faults = FaultInjection {
        corrupt_crc_every: Some(12),
        ..FaultInjection::default()
    };
    let fault = injected(faults, BusSettings::xm430_pair());
    assert_eq!(fault.cause, FaultCause::InvalidFrames, "{fault}");
    assert!(fault.message.contains("CRC mismatch"), "{fault}");
}

#[test]
fn a_stall_ends_in_the_safe_stop() {
    let faults = FaultInjection {
        stall_after: Some(0.02),
        ..FaultInjection::default()
    };
    let fault = injected(faults, BusSettings::xm430_pair());
    assert_eq!(fault.cause, FaultCause::ReplyTimeout, "{fault}");
}

#[test]
fn a_hardware_error_is_named_by_id_and_bits_and_ends_in_the_safe_stop() {
    let mut settings = BusSettings::xm430_pair();
    settings.hardware_error_at = Some((hardware_error::OVERLOAD, 2, 0.02));
    let fault = injected(FaultInjection::default(), settings);
    assert_eq!(fault.cause.code(), 5, "{fault}");
    assert!(
        fault.message.contains("id 2") && fault.message.contains("0x20: overload"),
        "{fault}"
    );
}

#[test]
fn a_wrong_model_is_refused_naming_the_id_and_both_models() {
    let mut settings = BusSettings::xm430_pair();
    settings.model_number = 1060;
    let (_emulator, device) = start(config(Mode::Lockstep), settings, "1,2");
    let error = connect(&device, test_driver_config()).err().unwrap();
    assert_eq!(FaultCause::of(&error).code(), 11);
    assert!(
        error.to_string().contains(
            "id 1 is model 1060 (XL430-W250), the calibration is for model 1020 (XM430-W350)"
        ),
        "{error}"
    );
}

#[test]
fn a_missing_id_is_refused_naming_it_without_a_hang() {
    let (_emulator, device) = start(config(Mode::Lockstep), BusSettings::xm430_pair(), "1,3");
    let mut driver_config = test_driver_config();
    driver_config.handshake_timeout = Duration::from_millis(100);
    let started = Instant::now();
    let error = connect(&device, driver_config).err().unwrap();
    assert!(started.elapsed() < Duration::from_secs(2));
    assert!(
        error
            .to_string()
            .contains("id 3 does not answer (a ping) within 100ms"),
        "{error}"
    );
}

#[test]
fn an_unreachable_port_and_a_slow_baud_are_refused_with_their_reasons() {
    let device = Device::parse("dynamixel:/dev/no-such-port?baud=1000000").unwrap();
    let error = connect(&device, test_driver_config()).err().unwrap();
    assert_eq!(FaultCause::of(&error).code(), 1, "{error}");
    assert!(error.to_string().contains("/dev/no-such-port"), "{error}");
    let device = Device::parse("dynamixel:/dev/no-such-port").unwrap();
    let error = connect(&device, test_driver_config()).err().unwrap();
    assert_eq!(FaultCause::of(&error).code(), 11, "{error}");
    assert!(error.to_string().contains("at 57600 baud"), "{error}");
}

/// Runs only as the host process of the kill test (`common::kill_host`).
#[test]
fn host_child() {
    common::run_host_until_killed(|device| {
        let mut driver_config = DriverConfig::for_period(PERIOD);
        driver_config.handshake_timeout = Duration::from_secs(2);
        driver_config.reply_timeout = Duration::from_millis(50);
        Box::new(connect(device, driver_config).unwrap())
    });
}

#[test]
fn a_host_killed_with_sigkill_leaves_the_stop_to_the_bus_watchdog() {
    let (emulator, device) = start(config(Mode::RealTime), BusSettings::xm430_pair(), "1,2");
    let killed = common::kill_host(&device);
    for wanted in [1, 2] {
        emulator.wait_for(
            |event| matches!(*event, EmulatorEvent::BusWatchdogTripped { id, .. } if id == wanted),
        );
    }
    let waited = killed.elapsed();
    let report = emulator.finish();
    // The host had enabled both servos, and what stopped them is each one's Bus Watchdog
    // (20 ms for this driver configuration's 10 periods), not the closed pseudo terminal.
    for wanted in [1, 2] {
        assert!(report.events.iter().any(|event| matches!(
            *event,
            EmulatorEvent::TorqueEnable { id, enabled: true, .. } if id == wanted
        )));
    }
    assert!(no_torque_left_on(&report, &[1, 2]), "{:?}", report.events);
    eprintln!("Bus Watchdog tripped {waited:?} after SIGKILL");
}

#[test]
fn a_silent_host_leaves_the_stop_to_the_bus_watchdog() {
    let (emulator, device) = start(config(Mode::RealTime), BusSettings::xm430_pair(), "1,2");
    let mut driver_config = DriverConfig::for_period(PERIOD);
    driver_config.handshake_timeout = Duration::from_secs(2);
    driver_config.reply_timeout = Duration::from_millis(50);
    // 22 ms: the Bus Watchdog rounds it up to 2 units, 40 ms.
    driver_config.board_watchdog = Duration::from_millis(22);
    let mut driver = connect(&device, driver_config).unwrap();
    assert!(
        driver.describe().contains("Bus Watchdog 40 ms"),
        "{}",
        driver.describe()
    );
    for _ in 0..20 {
        driver.exchange(&grasp_torques()).unwrap();
        std::thread::sleep(PERIOD);
    }
    // As a killed host: nothing more is sent, not even the safe stop.
    let silent = Instant::now();
    std::mem::forget(driver);
    for wanted in [1, 2] {
        emulator.wait_for(
            |event| matches!(*event, EmulatorEvent::BusWatchdogTripped { id, .. } if id == wanted),
        );
    }
    let waited = silent.elapsed();
    assert!(waited >= Duration::from_millis(38), "{waited:?}");
    let report = emulator.finish();
    assert!(no_torque_left_on(&report, &[1, 2]), "{:?}", report.events);
}
