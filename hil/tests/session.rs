//! Sessions and the host lock: a board serves one host session at a time (docs/hil-protocol.md,
//! Session). A new session opens after the previous one ended (safe stop) or timed out; a
//! concurrent one is refused with the named fault `SessionRefused`; a second instance on this
//! machine is refused by the host lock before it sends anything, naming the holder's process.

mod common;

use std::net::UdpSocket;
use std::time::Duration;

use common::{connect, grasp_torques, lockstep_config, test_driver_config, LinkKind};
use common::{RunningEmulator, EVENT_TIMEOUT};
use softfinger_hil::driver::HandshakeError;
use softfinger_hil::emulator::EmulatorEvent;
use softfinger_hil::protocol::{Hello, Message, MAX_FRAME_LENGTH};
use softfinger_hil::{
    BoardDriver, Calibration, Device, DriverError, FaultCause, HandDriver, SafeStopReason,
};

/// A host without the driver (and without its lock): a plain UDP socket to the board.
struct RawHost(UdpSocket);

impl RawHost {
    fn new(device: &Device) -> RawHost {
        let Device::Udp { address } = device else {
            unreachable!("a UDP board")
        };
        let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
        socket.connect(address).unwrap();
        socket.set_read_timeout(Some(EVENT_TIMEOUT)).unwrap();
        RawHost(socket)
    }

    /// Sends a Hello for `session` with a board watchdog of `watchdog_us`; the answer.
    fn hello(&self, session: u32, watchdog_us: u32) -> Message {
        let mut frame = [0u8; MAX_FRAME_LENGTH];
        let hello = Message::Hello(Hello {
            protocol_version: 2,
            watchdog_timeout_us: watchdog_us,
            session_id: session,
        });
        let length = hello.encode_frame(&mut frame);
        self.0.send(&frame[..length]).unwrap();
        let length = self.0.recv(&mut frame).unwrap();
        Message::decode_frame(&frame[..length - 1]).unwrap()
    }
}

/// The error of a driver's connection to `emulator` that must fail.
fn refused_connection(emulator: &RunningEmulator) -> DriverError {
    BoardDriver::connect(
        &emulator.device,
        Calibration::shipped().unwrap(),
        test_driver_config(),
        None,
    )
    .err()
    .expect("the connection is refused")
}

#[test]
fn a_second_session_opens_after_the_first_ended() {
    let emulator = RunningEmulator::start(lockstep_config(), LinkKind::Udp);
    for _ in 0..2 {
        let mut driver = connect(&emulator, test_driver_config());
        driver.exchange(&grasp_torques()).unwrap();
        // The safe stop ends the session on the board; dropping the driver releases the lock.
        driver.safe_stop(SafeStopReason::SessionEnd).unwrap();
        emulator.wait_for(|event| matches!(event, EmulatorEvent::SafeStopReceived { .. }));
        drop(driver);
    }
    let report = emulator.finish();
    let sessions: Vec<u32> = report
        .events
        .iter()
        .filter_map(|event| match event {
            EmulatorEvent::Handshake { session, .. } => Some(*session),
            _ => None,
        })
        .collect();
    assert!(
        sessions.len() == 2 && sessions[0] != sessions[1],
        "{sessions:?}"
    );
}

#[test]
fn a_concurrent_session_is_refused_and_a_silent_one_times_out() {
    let emulator = RunningEmulator::start(lockstep_config(), LinkKind::Udp);
    let first = RawHost::new(&emulator.device);
    let Message::BoardInfo(info) = first.hello(0x0bad_f00d, 200_000) else {
        panic!("the first session opens")
    };
    assert_eq!(info.session_id, 0x0bad_f00d);
    // A second host while the first is live (its watchdog timeout is 200 ms).
    let second = RawHost::new(&emulator.device);
    let Message::SessionRefused(refused) = second.hello(0x1234_abcd, 20_000) else {
        panic!("a concurrent session is refused")
    };
    assert_eq!(
        (refused.session_id, refused.active_session_id),
        (0x1234_abcd, 0x0bad_f00d)
    );
    assert!(refused.idle_us < 200_000, "{refused:?}");
    // The first host's own Hello again (a retry) is its session, not a new one.
    assert!(matches!(
        first.hello(0x0bad_f00d, 200_000),
        Message::BoardInfo(_)
    ));
    // Silent for longer than its watchdog timeout, the first session has timed out.
    std::thread::sleep(Duration::from_millis(300));
    let Message::BoardInfo(info) = second.hello(0x1234_abcd, 20_000) else {
        panic!("the session that timed out is replaced")
    };
    assert_eq!(info.session_id, 0x1234_abcd);
}

#[test]
fn the_driver_names_a_refused_session() {
    let emulator = RunningEmulator::start(lockstep_config(), LinkKind::Udp);
    let other = RawHost::new(&emulator.device);
    assert!(matches!(
        other.hello(0x0bad_f00d, 5_000_000),
        Message::BoardInfo(_)
    ));
    let error = refused_connection(&emulator);
    assert!(
        matches!(
            &error,
            DriverError::Handshake {
                problem: HandshakeError::SessionRefused {
                    active: 0x0bad_f00d,
                    ..
                },
                ..
            }
        ),
        "{error}"
    );
    assert_eq!(FaultCause::of(&error), FaultCause::SessionRefused);
    assert_eq!(FaultCause::SessionRefused.code(), 12);
    let message = error.to_string();
    assert!(
        message.contains("the board is in session 0badf00d with another host")
            && message.contains("one host per board"),
        "{message}"
    );
}

#[test]
fn commands_from_a_host_outside_the_session_are_ignored() {
    let emulator = RunningEmulator::start(lockstep_config(), LinkKind::Udp);
    let mut driver = connect(&emulator, test_driver_config());
    let stranger = RawHost::new(&emulator.device);
    let mut frame = [0u8; MAX_FRAME_LENGTH];
    let command = softfinger_hil::protocol::Command::new(99, 1, &[0.1, 0.1]).unwrap();
    let length = Message::Command(command).encode_frame(&mut frame);
    stranger.0.send(&frame[..length]).unwrap();
    emulator.wait_for(|event| *event == EmulatorEvent::ForeignCommand { sequence: 99 });
    // The session's own host is still served.
    driver.exchange(&grasp_torques()).unwrap();
    driver.safe_stop(SafeStopReason::SessionEnd).unwrap();
}

#[test]
fn a_second_instance_on_this_machine_is_refused_by_the_host_lock() {
    let emulator = RunningEmulator::start(lockstep_config(), LinkKind::Udp);
    let first = connect(&emulator, test_driver_config());
    let error = refused_connection(&emulator);
    assert_eq!(FaultCause::of(&error), FaultCause::BoardLocked);
    let message = error.to_string();
    let pid = std::process::id().to_string();
    assert!(
        message.contains(&format!("is in use by process {pid} (this process"))
            && message.contains("one host per board"),
        "{message}"
    );
    // Nothing reached the board: one handshake only.
    drop(first);
    let report = emulator.finish();
    let handshakes = report
        .events
        .iter()
        .filter(|event| matches!(event, EmulatorEvent::Handshake { .. }))
        .count();
    assert_eq!(handshakes, 1);
}
