//! Every injected fault is detected by the driver, the fail-safe layer sends the safe stop
//! first and latches the fault, and the emulator records the safe-stop command within 2 periods
//! (command frames, in lockstep) of the first frame the fault acted on. The watchdog sends the
//! safe stop when no step comes.

mod common;

use std::time::Duration;

use common::{
    connect, grasp_torques, lockstep_config, test_driver_config, EmulatorProcess, LinkKind,
    RunningEmulator,
};
use softfinger_hil::emulator::{EmulatorEvent, FaultInjection};
use softfinger_hil::protocol::FaultFlags;
use softfinger_hil::{
    BoardDriver, Calibration, FailSafeHand, FailSafePolicy, Fault, FaultCause, HandDriver,
    SafeStopReason,
};

/// Upper bound on the steps before an injected fault must have been seen.
const STEP_LIMIT: usize = 100;

const POLICY: FailSafePolicy = FailSafePolicy {
    invalid_frame_limit: 1,
    watchdog_periods: 0,
};

/// Steps the hand until it faults; returns the fault and the steps that succeeded.
fn step_until_fault(hand: &mut FailSafeHand<BoardDriver>) -> (Fault, usize) {
    for step in 0..STEP_LIMIT {
        if let Err(fault) = hand.step(&grasp_torques()) {
            // Latched: every later step returns the same fault.
            assert_eq!(hand.step(&grasp_torques()).unwrap_err(), fault);
            return (fault, step);
        }
    }
    panic!("no fault within {STEP_LIMIT} steps");
}

/// Runs the experiment's emulator with `faults`, steps the fail-safe hand until it faults and
/// checks the emulator saw the safe stop within 2 periods of the fault.
fn injected(faults: FaultInjection, kind: LinkKind, reply_timeout: Duration) -> Fault {
    let mut config = lockstep_config();
    config.faults = faults;
    let emulator = RunningEmulator::start(config, kind);
    let mut driver_config = test_driver_config();
    driver_config.reply_timeout = reply_timeout;
    let mut hand =
        FailSafeHand::new(connect(&emulator, driver_config), POLICY, common::PERIOD).unwrap();
    let (fault, _) = step_until_fault(&mut hand);
    assert_eq!(fault.safe_stop_error, None, "{fault}");
    emulator.wait_for(|event| matches!(event, EmulatorEvent::SafeStopReceived { .. }));
    drop(hand);
    let report = emulator.finish();
    let fault_sequence = report.first_fault_sequence().unwrap();
    let safe_stop_sequence = report.first_safe_stop_sequence().unwrap();
    assert!(
        safe_stop_sequence > fault_sequence && safe_stop_sequence <= fault_sequence + 2,
        "fault at command {fault_sequence}, safe stop at {safe_stop_sequence}: {:?}",
        report.events
    );
    fault
}

const REPLY_TIMEOUT: Duration = Duration::from_secs(2);

#[test]
fn a_dropped_frame_ends_in_safe_stop() {
    let faults = FaultInjection {
        drop_every: Some(7),
        ..FaultInjection::default()
    };
    let fault = injected(faults, LinkKind::Udp, REPLY_TIMEOUT);
    assert_eq!(fault.cause, FaultCause::ReplyTimeout);
    assert_eq!(fault.cause.code(), 3);
    assert!(
        fault.message.contains("no state frame for command 7"),
        "{fault}"
    );
}

#[test]
fn a_delay_past_the_reply_timeout_ends_in_safe_stop() {
    let faults = FaultInjection {
        delay: Some(Duration::from_secs(4)),
        ..FaultInjection::default()
    };
    let fault = injected(faults, LinkKind::Udp, Duration::from_secs(1));
    assert_eq!(fault.cause, FaultCause::ReplyTimeout);
}

#[test]
fn repeated_crc_failures_end_in_safe_stop() {
    let faults = FaultInjection {
        corrupt_crc_every: Some(1),
        ..FaultInjection::default()
    };
    let fault = injected(faults, LinkKind::PseudoTerminal, REPLY_TIMEOUT);
    assert_eq!(fault.cause, FaultCause::InvalidFrames);
    assert!(fault.message.contains("CRC mismatch"), "{fault}");
}

#[test]
fn a_single_crc_failure_within_the_tolerance_is_a_missed_period() {
    let mut config = lockstep_config();
    config.faults.corrupt_crc_every = Some(3);
    let emulator = RunningEmulator::start(config, LinkKind::Udp);
    let mut hand = FailSafeHand::new(
        connect(&emulator, test_driver_config()),
        POLICY,
        common::PERIOD,
    )
    .unwrap();
    let outcomes: Vec<bool> = (0..9)
        .map(|_| hand.step(&grasp_torques()).unwrap().is_some())
        .collect();
    assert_eq!(
        outcomes,
        [true, true, false, true, true, false, true, true, false]
    );
    assert!(hand.latched().is_none());
}

#[test]
fn a_stall_ends_in_safe_stop() {
    let faults = FaultInjection {
        stall_after: Some(0.02),
        ..FaultInjection::default()
    };
    let fault = injected(faults, LinkKind::PseudoTerminal, REPLY_TIMEOUT);
    assert_eq!(fault.cause, FaultCause::ReplyTimeout);
    assert!(fault.message.contains("command 10"), "{fault}");
}

#[test]
fn a_board_fault_flag_ends_in_safe_stop() {
    let faults = FaultInjection {
        fault_flags_at: Some((FaultFlags(FaultFlags::OVERCURRENT), 0.01)),
        ..FaultInjection::default()
    };
    let fault = injected(faults, LinkKind::Udp, REPLY_TIMEOUT);
    assert_eq!(fault.cause, FaultCause::BoardFault);
    assert_eq!(fault.message, "the board reports overcurrent at command 5");
}

#[test]
fn an_emergency_stop_ends_in_safe_stop_with_its_own_cause() {
    let faults = FaultInjection {
        fault_flags_at: Some((FaultFlags(FaultFlags::EMERGENCY_STOP), 0.01)),
        ..FaultInjection::default()
    };
    let fault = injected(faults, LinkKind::PseudoTerminal, REPLY_TIMEOUT);
    assert_eq!(fault.cause, FaultCause::EmergencyStop);
    assert_eq!(fault.cause.code(), 6);
}

#[test]
fn a_closed_pseudo_terminal_is_a_closed_link() {
    let mut config = lockstep_config();
    config.faults.close_at = Some(0.01);
    let emulator = RunningEmulator::start(config, LinkKind::PseudoTerminal);
    let mut hand = FailSafeHand::new(
        connect(&emulator, test_driver_config()),
        POLICY,
        common::PERIOD,
    )
    .unwrap();
    let (fault, steps) = step_until_fault(&mut hand);
    assert_eq!(steps, 4, "commands 1 to 4 are answered, 5 closes the link");
    assert_eq!(fault.cause, FaultCause::LinkClosed);
    // The board is gone: the safe stop was attempted and its failure reported.
    assert!(fault.safe_stop_error.is_some(), "{fault}");
    let report = emulator.finish();
    assert!(report.events.contains(&EmulatorEvent::LinkClosed {
        board_time_us: 10_000
    }));
}

#[test]
fn a_closed_udp_board_is_a_silent_board() {
    let mut config = lockstep_config();
    config.faults.close_at = Some(0.01);
    let emulator = RunningEmulator::start(config, LinkKind::Udp);
    let mut hand = FailSafeHand::new(
        connect(&emulator, test_driver_config()),
        POLICY,
        common::PERIOD,
    )
    .unwrap();
    let (fault, _) = step_until_fault(&mut hand);
    assert!(
        matches!(
            fault.cause,
            FaultCause::ReplyTimeout | FaultCause::LinkClosed
        ),
        "{fault}"
    );
}

#[test]
fn the_watchdog_sends_the_safe_stop_when_no_step_comes() {
    let emulator = RunningEmulator::start(lockstep_config(), LinkKind::Udp);
    let policy = FailSafePolicy {
        invalid_frame_limit: 0,
        // 1000 periods of 2 ms: 2 s, far longer than any step on a loaded machine.
        watchdog_periods: 1000,
    };
    let mut hand = FailSafeHand::new(
        connect(&emulator, test_driver_config()),
        policy,
        common::PERIOD,
    )
    .unwrap();
    for _ in 0..3 {
        hand.step(&grasp_torques()).unwrap().unwrap();
    }
    // No step for the watchdog's timeout: it sends the safe stop on its own.
    let event = emulator.wait_for(|event| matches!(event, EmulatorEvent::SafeStopReceived { .. }));
    assert_eq!(
        event,
        EmulatorEvent::SafeStopReceived {
            sequence: 4,
            board_time_us: 6000
        }
    );
    let fault = hand.step(&grasp_torques()).unwrap_err();
    assert_eq!(fault.cause, FaultCause::WatchdogTripped);
    assert_eq!(fault.cause.code(), 7);
    assert_eq!(
        fault.to_string(),
        "hil fault 7 (WatchdogTripped): no exchange within 2s: the watchdog sent the safe stop; \
         safe stop sent"
    );
}

/// A fail-safe hand on the lockstep emulator over UDP, after one step.
fn hand_after_one_step(emulator: &RunningEmulator) -> FailSafeHand<BoardDriver> {
    let mut hand = FailSafeHand::new(
        connect(emulator, test_driver_config()),
        POLICY,
        common::PERIOD,
    )
    .unwrap();
    hand.step(&grasp_torques()).unwrap().unwrap();
    hand
}

#[test]
fn the_fail_safe_hand_sends_the_safe_stop_when_dropped() {
    let emulator = RunningEmulator::start(lockstep_config(), LinkKind::Udp);
    drop(hand_after_one_step(&emulator));
    emulator.wait_for(|event| {
        *event
            == EmulatorEvent::SafeStopReceived {
                sequence: 2,
                board_time_us: 2000,
            }
    });
}

#[test]
fn a_session_sends_one_safe_stop_however_many_ways_it_ends() {
    let emulator = RunningEmulator::start(lockstep_config(), LinkKind::Udp);
    let mut hand = hand_after_one_step(&emulator);
    hand.fail(FaultCause::DeadlineOverrun, "step 1 ended 3 ms late".into());
    assert_eq!(
        hand.latched().unwrap().to_string(),
        "hil fault 8 (DeadlineOverrun): step 1 ended 3 ms late; safe stop sent"
    );
    // The board latched the first stop until the next Hello: the later requests send nothing.
    hand.safe_stop().unwrap();
    drop(hand);
    emulator.wait_for(|event| matches!(event, EmulatorEvent::SafeStopReceived { .. }));
    // Anything more the host sent would arrive within this on loopback.
    std::thread::sleep(std::time::Duration::from_millis(200));
    let report = emulator.finish();
    let stops: Vec<&EmulatorEvent> = report
        .events
        .iter()
        .filter(|event| matches!(event, EmulatorEvent::SafeStopReceived { .. }))
        .collect();
    assert_eq!(
        stops,
        [&EmulatorEvent::SafeStopReceived {
            sequence: 2,
            board_time_us: 2000,
        }]
    );
}

#[test]
fn the_built_emulator_binary_injects_a_fault_flag() {
    let emulator = EmulatorProcess::start(&[
        "--udp",
        "127.0.0.1:0",
        "--mode",
        "lockstep",
        "--fault-flag",
        "encoder-error",
        "--fault-at",
        "0.006",
        "--run-for",
        "60",
    ]);
    let driver = BoardDriver::connect(
        &emulator.device,
        Calibration::shipped().unwrap(),
        test_driver_config(),
        None,
    )
    .unwrap();
    let mut hand = FailSafeHand::new(driver, POLICY, common::PERIOD).unwrap();
    let (fault, steps) = step_until_fault(&mut hand);
    assert_eq!((fault.cause, steps), (FaultCause::BoardFault, 2));
    assert_eq!(
        fault.message,
        "the board reports encoder-error at command 3"
    );
    let (before, safe_stop) = emulator.lines_until("event safe_stop_received", 10);
    assert_eq!(before.len(), 2, "{before:?}");
    assert!(
        before[0].starts_with("event handshake host_version=2 session="),
        "{before:?}"
    );
    assert_eq!(
        before[1],
        "event fault_injected fault=fault-flag sequence=3 board_time_us=6000"
    );
    assert_eq!(
        safe_stop,
        "event safe_stop_received sequence=4 board_time_us=6000"
    );
}

#[test]
fn a_safe_stop_sender_works_from_another_thread() {
    let emulator = RunningEmulator::start(lockstep_config(), LinkKind::PseudoTerminal);
    let driver = connect(&emulator, test_driver_config());
    let sender = driver.safe_stop_sender();
    std::thread::spawn(move || sender.send(SafeStopReason::SessionEnd).unwrap())
        .join()
        .unwrap();
    emulator.wait_for(|event| matches!(event, EmulatorEvent::SafeStopReceived { sequence: 1, .. }));
}
