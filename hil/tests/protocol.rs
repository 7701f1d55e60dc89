//! The board protocol: byte-exact golden frames, round trips, and every kind of corruption
//! detected with an error that names it.
//!
//! The golden frames were computed independently of this crate (Python: struct.pack for the
//! little-endian payload, zlib.crc32 for the CRC, a hand-written COBS encoder); they are the
//! worked examples of docs/hil-protocol.md.

use softfinger_hil::protocol::{
    BoardInfo, BoardStatus, Command, CommandFlags, Deframer, FaultFlags, FingerReading, FrameError,
    Hello, Message, SessionRefused, State, FRAME_CRC, MAX_FINGERS, MAX_FRAME_LENGTH,
};

fn hello() -> Message {
    Message::Hello(Hello {
        protocol_version: 2,
        watchdog_timeout_us: 20_000,
        session_id: 0x1234_abcd,
    })
}

fn command() -> Message {
    Message::Command(Command::new(7, CommandFlags::ENABLE, &[0.25, -0.5]).unwrap())
}

fn state() -> Message {
    let readings = [
        FingerReading {
            encoder_counts: 6560,
            tactile_force_counts: 4000,
            centroid_counts: [0, -3],
        },
        FingerReading {
            encoder_counts: -7121,
            tactile_force_counts: 4000,
            centroid_counts: [12, 0],
        },
    ];
    Message::State(
        State::new(
            7,
            14_000,
            FaultFlags(0),
            BoardStatus(BoardStatus::DRIVERS_ENABLED),
            &readings,
        )
        .unwrap(),
    )
}

fn board_info() -> Message {
    Message::BoardInfo(BoardInfo {
        protocol_version: 2,
        finger_count: 2,
        counts_per_revolution: 4096,
        tactile_force_scale: 0.001,
        tactile_centroid_scale: 0.0001,
        current_limit: 1.0,
        period_us: 2000,
        board_id: 1,
        session_id: 0x1234_abcd,
    })
}

fn session_refused() -> Message {
    Message::SessionRefused(SessionRefused {
        session_id: 0x1234_abcd,
        active_session_id: 0x0bad_f00d,
        idle_us: 3000,
    })
}

const HELLO_FRAME: [u8; 17] = [
    0x03, 0x01, 0x02, 0x03, 0x20, 0x4e, 0x01, 0x09, 0xcd, 0xab, 0x34, 0x12, 0x86, 0xd4, 0x27, 0x5a,
    0x00,
];
const COMMAND_FRAME: [u8; 20] = [
    0x03, 0x02, 0x07, 0x01, 0x01, 0x02, 0x01, 0x01, 0x03, 0x80, 0x3e, 0x01, 0x01, 0x06, 0xbf, 0x53,
    0x13, 0xa2, 0x01, 0x00,
];
const STATE_FRAME: [u8; 41] = [
    0x03, 0x82, 0x07, 0x01, 0x01, 0x03, 0xb0, 0x36, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x04, 0x01,
    0xa0, 0x19, 0x01, 0x03, 0xa0, 0x0f, 0x01, 0x0a, 0xfd, 0xff, 0x2f, 0xe4, 0xff, 0xff, 0xa0, 0x0f,
    0x0c, 0x01, 0x01, 0x05, 0x7d, 0xe9, 0x6b, 0x81, 0x00,
];
const BOARD_INFO_FRAME: [u8; 38] = [
    0x03, 0x81, 0x02, 0x02, 0x02, 0x02, 0x10, 0x01, 0x09, 0x6f, 0x12, 0x83, 0x3a, 0x17, 0xb7, 0xd1,
    0x38, 0x01, 0x05, 0x80, 0x3f, 0xd0, 0x07, 0x01, 0x02, 0x01, 0x01, 0x01, 0x09, 0xcd, 0xab, 0x34,
    0x12, 0xbd, 0x1c, 0x8b, 0xd6, 0x00,
];
const SESSION_REFUSED_FRAME: [u8; 19] = [
    0x0c, 0x83, 0xcd, 0xab, 0x34, 0x12, 0x0d, 0xf0, 0xad, 0x0b, 0xb8, 0x0b, 0x01, 0x05, 0xa1, 0x36,
    0x17, 0x14, 0x00,
];

fn encoded(message: &Message) -> Vec<u8> {
    let mut frame = [0u8; MAX_FRAME_LENGTH];
    let length = message.encode_frame(&mut frame);
    frame[..length].to_vec()
}

/// Decodes a whole frame (delimiter included).
fn decoded(frame: &[u8]) -> Result<Message, FrameError> {
    assert_eq!(frame.last(), Some(&0), "a frame ends with its delimiter");
    Message::decode_frame(&frame[..frame.len() - 1])
}

#[test]
fn crc_is_crc32_iso_hdlc() {
    assert_eq!(FRAME_CRC.checksum(b"123456789"), 0xCBF4_3926);
}

#[test]
fn golden_frames_are_byte_exact() {
    for (message, golden) in [
        (hello(), &HELLO_FRAME[..]),
        (command(), &COMMAND_FRAME[..]),
        (state(), &STATE_FRAME[..]),
        (board_info(), &BOARD_INFO_FRAME[..]),
        (session_refused(), &SESSION_REFUSED_FRAME[..]),
    ] {
        assert_eq!(encoded(&message), golden, "{}", message.name());
        assert_eq!(decoded(golden).unwrap(), message, "{}", message.name());
    }
}

#[test]
fn payloads_follow_the_documented_layout() {
    let mut payload = [0u8; softfinger_hil::protocol::MAX_PAYLOAD_LENGTH];
    let length = command().encode_payload(&mut payload);
    assert_eq!(
        &payload[..length],
        &[0x02, 7, 0, 0, 0, 0x01, 0, 0, 0x80, 0x3e, 0, 0, 0, 0xbf]
    );
    let length = state().encode_payload(&mut payload);
    assert_eq!(length, 15 + 2 * 10);
    assert_eq!(&payload[5..13], &14_000u64.to_le_bytes());
    assert_eq!(&payload[15..19], &6560i32.to_le_bytes());
}

#[test]
fn every_message_round_trips_for_every_finger_count() {
    for count in 1..=MAX_FINGERS {
        let currents: Vec<f32> = (0..count).map(|i| i as f32 * 0.125 - 0.3).collect();
        let readings: Vec<FingerReading> = (0..count)
            .map(|i| FingerReading {
                encoder_counts: i32::MIN + i as i32,
                tactile_force_counts: u16::MAX - i as u16,
                centroid_counts: [i16::MIN, i16::MAX],
            })
            .collect();
        let messages = [
            Message::Command(
                Command::new(
                    u32::MAX,
                    CommandFlags::ENABLE | CommandFlags::STOP,
                    &currents,
                )
                .unwrap(),
            ),
            Message::Command(Command::safe_stop(3, count).unwrap()),
            Message::State(
                State::new(
                    0,
                    u64::MAX,
                    FaultFlags(0x0f),
                    BoardStatus(BoardStatus::STOP_LATCHED),
                    &readings,
                )
                .unwrap(),
            ),
        ];
        for message in messages {
            assert_eq!(decoded(&encoded(&message)).unwrap(), message);
        }
    }
    let stop = Command::safe_stop(9, 2).unwrap();
    assert!(stop.flags.contains(CommandFlags::STOP));
    assert!(!stop.flags.contains(CommandFlags::ENABLE));
    assert_eq!(stop.currents(), &[0.0, 0.0]);
}

#[test]
fn too_many_fingers_is_an_error_not_a_panic() {
    assert_eq!(
        Command::new(1, 0, &[0.0; MAX_FINGERS + 1]).unwrap_err(),
        FrameError::FingerCount {
            message: "command",
            count: MAX_FINGERS + 1
        }
    );
    assert!(Command::safe_stop(1, 0).is_err());
    assert!(State::new(1, 0, FaultFlags(0), BoardStatus(0), &[]).is_err());
}

#[test]
fn every_single_bit_error_is_detected() {
    for message in [hello(), command(), state(), board_info()] {
        let frame = encoded(&message);
        let body = &frame[..frame.len() - 1];
        for index in 0..body.len() {
            for bit in 0..8 {
                let mut corrupted = body.to_vec();
                corrupted[index] ^= 1 << bit;
                assert!(
                    Message::decode_frame(&corrupted).is_err(),
                    "{} byte {index} bit {bit}",
                    message.name()
                );
            }
        }
    }
}

#[test]
fn a_wrong_crc_is_named() {
    let mut frame = [0u8; MAX_FRAME_LENGTH];
    let length = state().encode_frame_with_crc_xor(&mut frame, 0xA5A5_A5A5);
    match decoded(&frame[..length]) {
        Err(FrameError::Crc { received, computed }) => {
            assert_eq!(received ^ computed, 0xA5A5_A5A5)
        }
        other => panic!("expected a CRC error, got {other:?}"),
    }
    let message = decoded(&frame[..length]).unwrap_err().to_string();
    assert!(message.starts_with("CRC mismatch"), "{message}");
}

/// COBS-encodes `payload` with its correct CRC, so only the payload is wrong.
fn framed_payload(payload: &[u8]) -> Vec<u8> {
    let mut checked = payload.to_vec();
    checked.extend_from_slice(&FRAME_CRC.checksum(payload).to_le_bytes());
    let mut frame = vec![0u8; MAX_FRAME_LENGTH * 2];
    let length = cobs::encode(&checked, &mut frame);
    frame.truncate(length);
    frame
}

#[test]
fn malformed_payloads_are_named() {
    let cases: [(&[u8], FrameError); 6] = [
        (&[0x7f, 1, 2], FrameError::UnknownType(0x7f)),
        (
            &[0x01, 1, 0, 0],
            FrameError::Length {
                message: "hello",
                length: 4,
                expected: "11",
            },
        ),
        (
            &[0x02, 1, 0, 0, 0, 1, 0, 0],
            FrameError::Length {
                message: "command",
                length: 8,
                expected: "6 + 4 per finger",
            },
        ),
        (
            &[0x02, 1, 0, 0, 0, 0x04, 0, 0, 0, 0],
            FrameError::ReservedBits {
                field: "command flags",
                value: 0x04,
            },
        ),
        (
            &[
                0x82, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x10, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
            ],
            FrameError::ReservedBits {
                field: "fault flags",
                value: 0x10,
            },
        ),
        (&[], FrameError::TooShort { length: 4 }),
    ];
    for (payload, expected) in cases {
        assert_eq!(
            Message::decode_frame(&framed_payload(payload)),
            Err(expected.clone()),
            "{payload:?}"
        );
        assert!(!expected.to_string().is_empty());
    }
    assert_eq!(Message::decode_frame(&[0x05, 1, 2]), Err(FrameError::Cobs));
    assert_eq!(
        Message::decode_frame(&[1u8; MAX_FRAME_LENGTH]),
        Err(FrameError::TooLong)
    );
    let state_with_nine_fingers = [0x82u8; 15 + 9 * 10];
    assert_eq!(
        Message::decode_payload(&state_with_nine_fingers),
        Err(FrameError::FingerCount {
            message: "state",
            count: 9
        })
    );
}

#[test]
fn the_deframer_resynchronises_after_garbage() {
    let mut stream = vec![0x00, 0x00, 0x13, 0x37, 0x00];
    stream.extend_from_slice(&COMMAND_FRAME);
    stream.extend(std::iter::repeat_n(0x55, MAX_FRAME_LENGTH + 3));
    stream.push(0x00);
    stream.extend_from_slice(&STATE_FRAME);
    let mut deframer = Deframer::default();
    let results: Vec<Result<Message, FrameError>> = stream
        .iter()
        .filter_map(|&byte| deframer.push(byte))
        .collect();
    assert_eq!(results.len(), 4, "{results:?}");
    assert!(results[0].is_err());
    assert_eq!(results[1], Ok(command()));
    assert_eq!(results[2], Err(FrameError::TooLong));
    assert_eq!(results[3], Ok(state()));
}

#[test]
fn fault_flags_have_names() {
    assert_eq!(FaultFlags(0).to_string(), "none");
    assert_eq!(
        FaultFlags(FaultFlags::OVERCURRENT | FaultFlags::WATCHDOG_TRIPPED).to_string(),
        "overcurrent+watchdog-tripped"
    );
    assert_eq!(
        FaultFlags::from_name("emergency-stop"),
        Some(FaultFlags::EMERGENCY_STOP)
    );
    assert_eq!(FaultFlags::from_name("fire"), None);
}
