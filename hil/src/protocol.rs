//! The board protocol (docs/hil-protocol.md): five messages, byte-exact little-endian payloads,
//! a CRC-32/ISO-HDLC per frame and COBS framing with a 0x00 delimiter.
//!
//! Every decode returns a [`FrameError`] naming what is wrong; nothing here panics on bytes from
//! the wire and nothing allocates: messages and frames live in fixed-size arrays.

use crc::{Crc, CRC_32_ISO_HDLC};

/// The protocol version this crate speaks; the board reports its own in [`BoardInfo`].
pub const PROTOCOL_VERSION: u16 = 2;
/// Largest finger count a frame can carry.
pub const MAX_FINGERS: usize = 8;

/// Message type byte of [`Hello`] (host to board).
pub const HELLO_TYPE: u8 = 0x01;
/// Message type byte of [`Command`] (host to board).
pub const COMMAND_TYPE: u8 = 0x02;
/// Message type byte of [`BoardInfo`] (board to host).
pub const BOARD_INFO_TYPE: u8 = 0x81;
/// Message type byte of [`State`] (board to host).
pub const STATE_TYPE: u8 = 0x82;
/// Message type byte of [`SessionRefused`] (board to host).
pub const SESSION_REFUSED_TYPE: u8 = 0x83;

/// Payload length of [`Hello`] (bytes).
pub const HELLO_LENGTH: usize = 11;
/// Payload length of [`BoardInfo`] (bytes).
pub const BOARD_INFO_LENGTH: usize = 32;
/// Payload length of [`SessionRefused`] (bytes).
pub const SESSION_REFUSED_LENGTH: usize = 13;
/// Payload length of a [`Command`] before its per-finger currents (bytes).
pub const COMMAND_HEADER_LENGTH: usize = 6;
/// Bytes per finger in a [`Command`]: one f32 current.
pub const COMMAND_FINGER_LENGTH: usize = 4;
/// Payload length of a [`State`] before its per-finger readings (bytes).
pub const STATE_HEADER_LENGTH: usize = 15;
/// Bytes per finger in a [`State`]: i32 encoder, u16 tactile force, two i16 centroid.
pub const STATE_FINGER_LENGTH: usize = 10;
/// Bytes of the CRC-32 that follows every payload.
pub const CRC_LENGTH: usize = 4;
/// Longest payload (a [`State`] for [`MAX_FINGERS`] fingers).
pub const MAX_PAYLOAD_LENGTH: usize = STATE_HEADER_LENGTH + MAX_FINGERS * STATE_FINGER_LENGTH;
/// Longest frame on the wire: COBS of payload and CRC, plus the 0x00 delimiter.
pub const MAX_FRAME_LENGTH: usize = cobs::max_encoding_length(MAX_PAYLOAD_LENGTH + CRC_LENGTH) + 1;

/// The frame check: CRC-32/ISO-HDLC (zlib, Ethernet): reflected polynomial 0x04C11DB7,
/// initial value and final XOR 0xFFFFFFFF; check value 0xCBF43926 for ASCII "123456789".
pub const FRAME_CRC: Crc<u32> = Crc::<u32>::new(&CRC_32_ISO_HDLC);

/// What is wrong with a received frame.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum FrameError {
    /// The frame is longer than the longest message.
    #[error("frame longer than the longest message ({MAX_FRAME_LENGTH} bytes with delimiter)")]
    TooLong,
    /// The frame's COBS encoding is invalid.
    #[error("invalid COBS encoding")]
    Cobs,
    /// The frame is too short for a type byte and a CRC.
    #[error("frame of {length} bytes is shorter than a message type byte and its CRC")]
    TooShort {
        /// The frame's length (bytes).
        length: usize,
    },
    /// The frame's CRC does not match its payload.
    #[error("CRC mismatch: frame carries 0x{received:08x}, payload gives 0x{computed:08x}")]
    Crc {
        /// The CRC the frame carries.
        received: u32,
        /// The CRC of its payload.
        computed: u32,
    },
    /// The message type byte is unknown.
    #[error("unknown message type 0x{0:02x}")]
    UnknownType(u8),
    /// The payload's length does not fit its message type.
    #[error("{message} payload of {length} bytes: expected {expected}")]
    Length {
        /// The message type.
        message: &'static str,
        /// The payload's length (bytes).
        length: usize,
        /// The lengths it may have.
        expected: &'static str,
    },
    /// The message carries no fingers or more than the protocol allows.
    #[error("{message} carries {count} fingers: the protocol allows 1 to {MAX_FINGERS}")]
    FingerCount {
        /// The message type.
        message: &'static str,
        /// The finger count it carries.
        count: usize,
    },
    /// A field has reserved bits set.
    #[error("{field} has reserved bits set: 0x{value:02x}")]
    ReservedBits {
        /// The field.
        field: &'static str,
        /// Its value.
        value: u8,
    },
}

impl FrameError {
    /// One word for the problem, as written in telemetry notes.
    pub fn code(&self) -> &'static str {
        match self {
            FrameError::TooLong => "too_long",
            FrameError::Cobs => "cobs",
            FrameError::TooShort { .. } => "too_short",
            FrameError::Crc { .. } => "crc",
            FrameError::UnknownType(_) => "unknown_type",
            FrameError::Length { .. } => "length",
            FrameError::FingerCount { .. } => "finger_count",
            FrameError::ReservedBits { .. } => "reserved_bits",
        }
    }
}

/// Flag byte of a [`Command`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CommandFlags(pub u8);

impl CommandFlags {
    /// Motor drivers enabled: the board applies the commanded currents.
    pub const ENABLE: u8 = 1 << 0;
    /// Safe stop: the board disables the drivers, zeroes the currents and stays stopped until
    /// the next [`Hello`].
    pub const STOP: u8 = 1 << 1;
    const DEFINED: u8 = Self::ENABLE | Self::STOP;

    /// Whether every bit of `bits` is set.
    pub fn contains(self, bits: u8) -> bool {
        self.0 & bits == bits
    }
}

/// Fault byte of a [`State`]: any set bit is a fault of the board.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FaultFlags(pub u8);

impl FaultFlags {
    /// A motor current exceeded the board's limit.
    pub const OVERCURRENT: u8 = 1 << 0;
    /// An encoder reported an error (lost quadrature, cable).
    pub const ENCODER_ERROR: u8 = 1 << 1;
    /// The hardware emergency-stop button is pressed.
    pub const EMERGENCY_STOP: u8 = 1 << 2;
    /// The board's own watchdog tripped: no command within the Hello's timeout.
    pub const WATCHDOG_TRIPPED: u8 = 1 << 3;
    const DEFINED: u8 =
        Self::OVERCURRENT | Self::ENCODER_ERROR | Self::EMERGENCY_STOP | Self::WATCHDOG_TRIPPED;
    /// Each defined bit and its name in messages, on the command line and in the docs.
    pub const NAMES: [(u8, &'static str); 4] = [
        (Self::OVERCURRENT, "overcurrent"),
        (Self::ENCODER_ERROR, "encoder-error"),
        (Self::EMERGENCY_STOP, "emergency-stop"),
        (Self::WATCHDOG_TRIPPED, "watchdog-tripped"),
    ];

    /// Whether any bit of `bits` is set.
    pub fn intersects(self, bits: u8) -> bool {
        self.0 & bits != 0
    }

    /// The bit named `name` (see [`FaultFlags::NAMES`]).
    pub fn from_name(name: &str) -> Option<u8> {
        Self::NAMES
            .iter()
            .find(|(_, known)| *known == name)
            .map(|(bit, _)| *bit)
    }
}

impl std::fmt::Display for FaultFlags {
    /// The names of the set bits joined by '+', or "none".
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut first = true;
        for (bit, name) in Self::NAMES {
            if self.0 & bit != 0 {
                write!(formatter, "{}{name}", if first { "" } else { "+" })?;
                first = false;
            }
        }
        if first {
            formatter.write_str("none")?;
        }
        Ok(())
    }
}

/// Status byte of a [`State`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BoardStatus(pub u8);

impl BoardStatus {
    /// The motor drivers are enabled and drive the last commanded currents.
    pub const DRIVERS_ENABLED: u8 = 1 << 0;
    /// A safe stop is latched (since a STOP command, until the next Hello).
    pub const STOP_LATCHED: u8 = 1 << 1;
    const DEFINED: u8 = Self::DRIVERS_ENABLED | Self::STOP_LATCHED;

    /// Whether every bit of `bits` is set.
    pub fn contains(self, bits: u8) -> bool {
        self.0 & bits == bits
    }
}

/// Host to board, once at connection: opens a session and resets a latched safe stop.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hello {
    /// The host's protocol version.
    pub protocol_version: u16,
    /// The board disables its drivers and raises WATCHDOG_TRIPPED when no command arrives
    /// for this long while they are enabled (µs); 0 leaves the board's default. A session whose
    /// host is silent for this long has timed out.
    pub watchdog_timeout_us: u32,
    /// The session the host opens, nonzero, chosen afresh by each host session.
    pub session_id: u32,
}

/// Board to host, the answer to a [`Hello`] while another host's session is live.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SessionRefused {
    /// The session of the refused Hello.
    pub session_id: u32,
    /// The live session.
    pub active_session_id: u32,
    /// How long the live session's host has been silent (µs).
    pub idle_us: u32,
}

/// Board to host, the answer to a [`Hello`]: what the board is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoardInfo {
    /// The board's protocol version.
    pub protocol_version: u16,
    /// Number of fingers wired to the board.
    pub finger_count: u8,
    /// Encoder counts per motor revolution, after quadrature decoding.
    pub counts_per_revolution: u32,
    /// Tactile normal force per count (N).
    pub tactile_force_scale: f32,
    /// Tactile contact centroid per count (m).
    pub tactile_centroid_scale: f32,
    /// Largest motor current the board's drivers deliver (A).
    pub current_limit: f32,
    /// The board's control period (µs).
    pub period_us: u32,
    /// Serial number of the board.
    pub board_id: u32,
    /// The session opened: the Hello's.
    pub session_id: u32,
}

/// Host to board, once per control period.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    /// Incremented by one per command frame (wrapping); echoed by the [`State`].
    pub sequence: u32,
    /// ENABLE, STOP and the other command flags.
    pub flags: CommandFlags,
    /// Number of valid entries in `currents`, 1 to [`MAX_FINGERS`].
    finger_count: usize,
    /// Motor current per finger (A), positive along the finger's positive axis.
    pub currents: [f32; MAX_FINGERS],
}

impl Command {
    /// A command for the fingers of `currents` (A); more than [`MAX_FINGERS`] is an error.
    pub fn new(sequence: u32, flags: u8, currents: &[f32]) -> Result<Command, FrameError> {
        let count = checked_finger_count("command", currents.len())?;
        let mut all = [0.0; MAX_FINGERS];
        all[..count].copy_from_slice(currents);
        Ok(Command {
            sequence,
            flags: CommandFlags(flags),
            finger_count: count,
            currents: all,
        })
    }

    /// The safe-stop command: STOP set, ENABLE clear, every current zero.
    pub fn safe_stop(sequence: u32, finger_count: usize) -> Result<Command, FrameError> {
        let count = checked_finger_count("command", finger_count)?;
        Command::new(sequence, CommandFlags::STOP, &[0.0; MAX_FINGERS][..count])
    }

    /// Number of fingers.
    pub fn finger_count(&self) -> usize {
        self.finger_count
    }

    /// The valid currents (A).
    pub fn currents(&self) -> &[f32] {
        &self.currents[..self.finger_count]
    }
}

/// What the board measures of one finger.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FingerReading {
    /// Motor encoder position (counts, after quadrature decoding) since power-up or homing.
    pub encoder_counts: i32,
    /// Tactile pad normal force (counts of the BoardInfo's force scale), compressive >= 0.
    pub tactile_force_counts: u16,
    /// Contact centroid on the pad, along its two axes (counts of the centroid scale).
    pub centroid_counts: [i16; 2],
}

/// Board to host, the answer to each [`Command`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// The sequence of the command answered.
    pub sequence: u32,
    /// Board clock when the readings were sampled (µs).
    pub board_time_us: u64,
    /// The board's fault flags.
    pub fault_flags: FaultFlags,
    /// The board's status.
    pub status: BoardStatus,
    /// Number of valid entries in `readings`, 1 to [`MAX_FINGERS`].
    finger_count: usize,
    /// One reading per finger; the first `finger_count` are valid.
    pub readings: [FingerReading; MAX_FINGERS],
}

impl State {
    /// A state frame for the fingers of `readings`; more than [`MAX_FINGERS`] is an error.
    pub fn new(
        sequence: u32,
        board_time_us: u64,
        fault_flags: FaultFlags,
        status: BoardStatus,
        readings: &[FingerReading],
    ) -> Result<State, FrameError> {
        let count = checked_finger_count("state", readings.len())?;
        let mut all = [FingerReading::default(); MAX_FINGERS];
        all[..count].copy_from_slice(readings);
        Ok(State {
            sequence,
            board_time_us,
            fault_flags,
            status,
            finger_count: count,
            readings: all,
        })
    }

    /// Number of fingers.
    pub fn finger_count(&self) -> usize {
        self.finger_count
    }

    /// The valid readings.
    pub fn readings(&self) -> &[FingerReading] {
        &self.readings[..self.finger_count]
    }
}

/// Any message of the protocol.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Message {
    /// Host to board: opens a session.
    Hello(Hello),
    /// Board to host: the answer to a Hello.
    BoardInfo(BoardInfo),
    /// Host to board: one period's motor currents.
    Command(Command),
    /// Board to host: the answer to a command.
    State(State),
    /// Board to host: a Hello refused while another host's session is live.
    SessionRefused(SessionRefused),
}

impl Message {
    /// The message's name in messages and telemetry.
    pub fn name(&self) -> &'static str {
        match self {
            Message::Hello(_) => "hello",
            Message::BoardInfo(_) => "board_info",
            Message::Command(_) => "command",
            Message::State(_) => "state",
            Message::SessionRefused(_) => "session_refused",
        }
    }
}

fn checked_finger_count(message: &'static str, count: usize) -> Result<usize, FrameError> {
    if (1..=MAX_FINGERS).contains(&count) {
        Ok(count)
    } else {
        Err(FrameError::FingerCount { message, count })
    }
}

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
