//! The emulator in real-time mode, without timing asserts: it answers each command with its
//! latest sample and its clock runs on its own, and its board watchdog stops the drivers when
//! the host goes quiet.

mod common;

use softfinger_hil::emulator::{EmulatorConfig, EmulatorEvent, Mode};
use softfinger_hil::protocol::BoardStatus;
use softfinger_hil::{FailSafeHand, FailSafePolicy, FaultCause, HandDriver};

use common::{connect, grasp_torques, test_driver_config, LinkKind, RunningEmulator};

fn realtime() -> EmulatorConfig {
    EmulatorConfig::experiment(Mode::RealTime).unwrap()
}

#[test]
fn real_time_answers_carry_a_running_board_clock() {
    let emulator = RunningEmulator::start(realtime(), LinkKind::Udp);
    let mut driver = connect(&emulator, test_driver_config());
    let mut board_times = Vec::new();
    for _ in 0..50 {
        let reading = driver.exchange(&grasp_torques()).unwrap();
        assert_eq!(reading.fault_flags.0, 0);
        assert!(reading
            .fingers()
            .iter()
            .all(|finger| finger.position.is_finite()));
        board_times.push(reading.board_time);
        std::thread::sleep(common::PERIOD);
    }
    assert!(board_times.windows(2).all(|pair| pair[0] <= pair[1]));
    assert!(board_times.last() > board_times.first(), "{board_times:?}");
    drop(driver);
    assert_eq!(emulator.finish().commands, 50);
}

#[test]
fn the_board_watchdog_stops_the_drivers_when_the_host_goes_quiet() {
    let emulator = RunningEmulator::start(realtime(), LinkKind::PseudoTerminal);
    let mut config = test_driver_config();
    config.board_watchdog = common::PERIOD * 25;
    let policy = FailSafePolicy {
        invalid_frame_limit: 0,
        watchdog_periods: 0,
    };
    let mut hand = FailSafeHand::new(connect(&emulator, config), policy, common::PERIOD).unwrap();
    let reading = hand.step(&grasp_torques()).unwrap().unwrap();
    assert!(reading.status.contains(BoardStatus::DRIVERS_ENABLED));
    emulator.wait_for(|event| matches!(event, EmulatorEvent::BoardWatchdogTripped { .. }));
    let fault = hand.step(&grasp_torques()).unwrap_err();
    assert_eq!(fault.cause, FaultCause::BoardFault);
    assert!(
        fault
            .message
            .starts_with("the board reports watchdog-tripped"),
        "{fault}"
    );
    emulator.wait_for(|event| matches!(event, EmulatorEvent::SafeStopReceived { .. }));
    assert_eq!(hand.latched().unwrap().cause.code(), 5);
}
