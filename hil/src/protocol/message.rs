//! The protocol's vocabulary: its version and sizes, the five messages with their flags and
//! the [`FrameError`] every decode names its problem with.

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
    pub(super) const DEFINED: u8 = Self::ENABLE | Self::STOP;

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
    pub(super) const DEFINED: u8 =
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
    pub(super) const DEFINED: u8 = Self::DRIVERS_ENABLED | Self::STOP_LATCHED;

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
    pub(super) finger_count: usize,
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
    pub(super) finger_count: usize,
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

pub(super) fn checked_finger_count(
    message: &'static str,
    count: usize,
) -> Result<usize, FrameError> {
    if (1..=MAX_FINGERS).contains(&count) {
        Ok(count)
    } else {
        Err(FrameError::FingerCount { message, count })
    }
}
