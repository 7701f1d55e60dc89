//! The bytes on the wire: each message's little-endian payload, the CRC-checked COBS frame
//! around it, and the [`Deframer`] that cuts a byte stream into frames.

use super::message::{
    checked_finger_count, BoardInfo, BoardStatus, Command, CommandFlags, FaultFlags, FingerReading,
    FrameError, Hello, Message, SessionRefused, State, BOARD_INFO_LENGTH, BOARD_INFO_TYPE,
    COMMAND_FINGER_LENGTH, COMMAND_HEADER_LENGTH, COMMAND_TYPE, CRC_LENGTH, FRAME_CRC,
    HELLO_LENGTH, HELLO_TYPE, MAX_FINGERS, MAX_FRAME_LENGTH, MAX_PAYLOAD_LENGTH,
    SESSION_REFUSED_LENGTH, SESSION_REFUSED_TYPE, STATE_FINGER_LENGTH, STATE_HEADER_LENGTH,
    STATE_TYPE,
};

/// Little-endian writer into a payload buffer sized for the longest message.
struct PayloadWriter<'a> {
    buffer: &'a mut [u8; MAX_PAYLOAD_LENGTH],
    length: usize,
}

impl PayloadWriter<'_> {
    fn put(&mut self, bytes: &[u8]) {
        self.buffer[self.length..self.length + bytes.len()].copy_from_slice(bytes);
        self.length += bytes.len();
    }
}

/// Little-endian reader over a payload whose length was checked beforehand.
struct PayloadReader<'a> {
    bytes: &'a [u8],
    position: usize,
}

impl PayloadReader<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0; N];
        out.copy_from_slice(&self.bytes[self.position..self.position + N]);
        self.position += N;
        out
    }
    fn u8(&mut self) -> u8 {
        self.take::<1>()[0]
    }
    fn u16(&mut self) -> u16 {
        u16::from_le_bytes(self.take())
    }
    fn i16(&mut self) -> i16 {
        i16::from_le_bytes(self.take())
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }
    fn i32(&mut self) -> i32 {
        i32::from_le_bytes(self.take())
    }
    fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
    fn f32(&mut self) -> f32 {
        f32::from_le_bytes(self.take())
    }
}

impl Message {
    /// Writes the payload (type byte first, no CRC) and returns its length (bytes).
    pub fn encode_payload(&self, buffer: &mut [u8; MAX_PAYLOAD_LENGTH]) -> usize {
        let mut writer = PayloadWriter { buffer, length: 0 };
        match self {
            Message::Hello(hello) => {
                writer.put(&[HELLO_TYPE]);
                writer.put(&hello.protocol_version.to_le_bytes());
                writer.put(&hello.watchdog_timeout_us.to_le_bytes());
                writer.put(&hello.session_id.to_le_bytes());
            }
            Message::BoardInfo(info) => {
                writer.put(&[BOARD_INFO_TYPE]);
                writer.put(&info.protocol_version.to_le_bytes());
                writer.put(&[info.finger_count]);
                writer.put(&info.counts_per_revolution.to_le_bytes());
                writer.put(&info.tactile_force_scale.to_le_bytes());
                writer.put(&info.tactile_centroid_scale.to_le_bytes());
                writer.put(&info.current_limit.to_le_bytes());
                writer.put(&info.period_us.to_le_bytes());
                writer.put(&info.board_id.to_le_bytes());
                writer.put(&info.session_id.to_le_bytes());
            }
            Message::SessionRefused(refused) => {
                writer.put(&[SESSION_REFUSED_TYPE]);
                writer.put(&refused.session_id.to_le_bytes());
                writer.put(&refused.active_session_id.to_le_bytes());
                writer.put(&refused.idle_us.to_le_bytes());
            }
            Message::Command(command) => {
                writer.put(&[COMMAND_TYPE]);
                writer.put(&command.sequence.to_le_bytes());
                writer.put(&[command.flags.0]);
                for current in command.currents() {
                    writer.put(&current.to_le_bytes());
                }
            }
            Message::State(state) => {
                writer.put(&[STATE_TYPE]);
                writer.put(&state.sequence.to_le_bytes());
                writer.put(&state.board_time_us.to_le_bytes());
                writer.put(&[state.fault_flags.0, state.status.0]);
                for reading in state.readings() {
                    writer.put(&reading.encoder_counts.to_le_bytes());
                    writer.put(&reading.tactile_force_counts.to_le_bytes());
                    writer.put(&reading.centroid_counts[0].to_le_bytes());
                    writer.put(&reading.centroid_counts[1].to_le_bytes());
                }
            }
        }
        writer.length
    }

    /// Decodes a payload (type byte first, CRC already removed).
    pub fn decode_payload(payload: &[u8]) -> Result<Message, FrameError> {
        let Some(&message_type) = payload.first() else {
            return Err(FrameError::TooShort { length: 0 });
        };
        let length = payload.len();
        let fixed = |message: &'static str, expected_length: usize, expected: &'static str| {
            if length == expected_length {
                Ok(())
            } else {
                Err(FrameError::Length {
                    message,
                    length,
                    expected,
                })
            }
        };
        let per_finger = |message: &'static str, header: usize, each: usize, expected| {
            if length < header + each || (length - header) % each != 0 {
                return Err(FrameError::Length {
                    message,
                    length,
                    expected,
                });
            }
            checked_finger_count(message, (length - header) / each)
        };
        let mut reader = PayloadReader {
            bytes: payload,
            position: 1,
        };
        match message_type {
            HELLO_TYPE => {
                fixed("hello", HELLO_LENGTH, "11")?;
                Ok(Message::Hello(Hello {
                    protocol_version: reader.u16(),
                    watchdog_timeout_us: reader.u32(),
                    session_id: reader.u32(),
                }))
            }
            BOARD_INFO_TYPE => {
                fixed("board info", BOARD_INFO_LENGTH, "32")?;
                Ok(Message::BoardInfo(BoardInfo {
                    protocol_version: reader.u16(),
                    finger_count: reader.u8(),
                    counts_per_revolution: reader.u32(),
                    tactile_force_scale: reader.f32(),
                    tactile_centroid_scale: reader.f32(),
                    current_limit: reader.f32(),
                    period_us: reader.u32(),
                    board_id: reader.u32(),
                    session_id: reader.u32(),
                }))
            }
            SESSION_REFUSED_TYPE => {
                fixed("session refused", SESSION_REFUSED_LENGTH, "13")?;
                Ok(Message::SessionRefused(SessionRefused {
                    session_id: reader.u32(),
                    active_session_id: reader.u32(),
                    idle_us: reader.u32(),
                }))
            }
            COMMAND_TYPE => {
                let count = per_finger(
                    "command",
                    COMMAND_HEADER_LENGTH,
                    COMMAND_FINGER_LENGTH,
                    "6 + 4 per finger",
                )?;
                let sequence = reader.u32();
                let flags = reserved_checked("command flags", reader.u8(), CommandFlags::DEFINED)?;
                let mut currents = [0.0; MAX_FINGERS];
                for current in &mut currents[..count] {
                    *current = reader.f32();
                }
                Ok(Message::Command(Command {
                    sequence,
                    flags: CommandFlags(flags),
                    finger_count: count,
                    currents,
                }))
            }
            STATE_TYPE => {
                let count = per_finger(
                    "state",
                    STATE_HEADER_LENGTH,
                    STATE_FINGER_LENGTH,
                    "15 + 10 per finger",
                )?;
                let sequence = reader.u32();
                let board_time_us = reader.u64();
                let faults = reserved_checked("fault flags", reader.u8(), FaultFlags::DEFINED)?;
                let status = reserved_checked("status", reader.u8(), BoardStatus::DEFINED)?;
                let mut readings = [FingerReading::default(); MAX_FINGERS];
                for reading in &mut readings[..count] {
                    *reading = FingerReading {
                        encoder_counts: reader.i32(),
                        tactile_force_counts: reader.u16(),
                        centroid_counts: [reader.i16(), reader.i16()],
                    };
                }
                Ok(Message::State(State {
                    sequence,
                    board_time_us,
                    fault_flags: FaultFlags(faults),
                    status: BoardStatus(status),
                    finger_count: count,
                    readings,
                }))
            }
            other => Err(FrameError::UnknownType(other)),
        }
    }

    /// Encodes the whole frame: COBS(payload, CRC-32 little-endian) and the 0x00 delimiter.
    /// Returns the frame length (bytes).
    pub fn encode_frame(&self, frame: &mut [u8; MAX_FRAME_LENGTH]) -> usize {
        self.encode_frame_with_crc_xor(frame, 0)
    }

    /// [`Message::encode_frame`] with the CRC XOR-ed with `crc_xor`: a nonzero value gives a
    /// frame whose CRC check fails (fault injection in the emulator, tests).
    pub fn encode_frame_with_crc_xor(
        &self,
        frame: &mut [u8; MAX_FRAME_LENGTH],
        crc_xor: u32,
    ) -> usize {
        let mut checked = [0u8; MAX_PAYLOAD_LENGTH + CRC_LENGTH];
        let mut payload = [0u8; MAX_PAYLOAD_LENGTH];
        let length = self.encode_payload(&mut payload);
        checked[..length].copy_from_slice(&payload[..length]);
        let crc = FRAME_CRC.checksum(&payload[..length]) ^ crc_xor;
        checked[length..length + CRC_LENGTH].copy_from_slice(&crc.to_le_bytes());
        let encoded = cobs::encode(&checked[..length + CRC_LENGTH], &mut frame[..]);
        frame[encoded] = 0;
        encoded + 1
    }

    /// Decodes one frame's bytes between delimiters (the 0x00 excluded).
    pub fn decode_frame(encoded: &[u8]) -> Result<Message, FrameError> {
        if encoded.len() >= MAX_FRAME_LENGTH {
            return Err(FrameError::TooLong);
        }
        let mut decoded = [0u8; MAX_PAYLOAD_LENGTH + CRC_LENGTH];
        let length = cobs::decode(encoded, &mut decoded)
            .map_err(|_| FrameError::Cobs)?
            .frame_size();
        if length < 1 + CRC_LENGTH {
            return Err(FrameError::TooShort { length });
        }
        let (payload, crc) = decoded[..length].split_at(length - CRC_LENGTH);
        let received = u32::from_le_bytes([crc[0], crc[1], crc[2], crc[3]]);
        let computed = FRAME_CRC.checksum(payload);
        if received != computed {
            return Err(FrameError::Crc { received, computed });
        }
        Message::decode_payload(payload)
    }
}

fn reserved_checked(field: &'static str, value: u8, defined: u8) -> Result<u8, FrameError> {
    if value & !defined == 0 {
        Ok(value)
    } else {
        Err(FrameError::ReservedBits { field, value })
    }
}

/// Splits a byte stream at 0x00 delimiters into frames; empty frames (repeated delimiters,
/// used to resynchronise a line) are skipped.
#[derive(Debug)]
pub struct Deframer {
    pending: [u8; MAX_FRAME_LENGTH],
    length: usize,
    overflowed: bool,
}

impl Default for Deframer {
    fn default() -> Self {
        Deframer {
            pending: [0; MAX_FRAME_LENGTH],
            length: 0,
            overflowed: false,
        }
    }
}

impl Deframer {
    /// Takes one byte from the link; returns the decoded frame when `byte` ends one.
    pub fn push(&mut self, byte: u8) -> Option<Result<Message, FrameError>> {
        if byte != 0 {
            if self.length < self.pending.len() {
                self.pending[self.length] = byte;
                self.length += 1;
            } else {
                self.overflowed = true;
            }
            return None;
        }
        let result = match (self.overflowed, self.length) {
            (true, _) => Some(Err(FrameError::TooLong)),
            (false, 0) => None,
            (false, length) => Some(Message::decode_frame(&self.pending[..length])),
        };
        self.length = 0;
        self.overflowed = false;
        result
    }
}
