//! The emulator as a board facing a misbehaving host: frames it cannot use are counted and
//! ignored, never a panic, and it keeps answering.

mod common;

use std::net::UdpSocket;

use softfinger_hil::protocol::{Command, CommandFlags, Hello, Message, MAX_FRAME_LENGTH};
use softfinger_hil::Device;

#[test]
fn the_emulator_ignores_garbage_and_commands_for_the_wrong_finger_count() {
    let emulator = common::RunningEmulator::start(common::lockstep_config(), common::LinkKind::Udp);
    let Device::Udp { address } = &emulator.device else {
        unreachable!()
    };
    let host = UdpSocket::bind("127.0.0.1:0").unwrap();
    host.connect(address).unwrap();
    host.set_read_timeout(Some(common::EVENT_TIMEOUT)).unwrap();
    let send = |message: Message| {
        let mut frame = [0u8; MAX_FRAME_LENGTH];
        let length = message.encode_frame(&mut frame);
        host.send(&frame[..length]).unwrap();
    };
    let receive = || {
        let mut buffer = [0u8; MAX_FRAME_LENGTH];
        let length = host.recv(&mut buffer).unwrap();
        Message::decode_frame(&buffer[..length - 1]).unwrap()
    };
    send(Message::Hello(Hello {
        protocol_version: 2,
        watchdog_timeout_us: 0,
        session_id: 1,
    }));
    assert_eq!(receive().name(), "board_info");
    host.send(&[0x13, 0x37, 0x00]).unwrap();
    send(Message::Command(
        Command::new(1, CommandFlags::ENABLE, &[0.1; 3]).unwrap(),
    ));
    send(Message::Command(
        Command::new(2, CommandFlags::ENABLE, &[0.0; 2]).unwrap(),
    ));
    let Message::State(state) = receive() else {
        panic!("expected a state")
    };
    assert_eq!((state.sequence, state.finger_count()), (2, 2));
    drop(host);
    let report = emulator.finish();
    assert_eq!((report.commands, report.rejected_frames), (1, 2));
}
