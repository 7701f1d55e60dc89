//! SLCAN, the Lawicel ASCII protocol of USB-CAN adapters (CANable, USBtin, CANUSB): each command
//! and each received frame is one line ended by `\r`; the adapter answers `\r` (done) or `\a`
//! (refused). One [`SlcanDeframer`] parses both directions (the host reads the adapter's lines,
//! the emulated adapter the host's), resynchronising at the next terminator after any garbage,
//! without allocating.

use super::frame::{CanFrame, MAX_DATA_LENGTH, MAX_STANDARD_ID};
use crate::transport::Deframe;

/// The terminator of a line the adapter accepted, and of every command.
pub const CARRIAGE_RETURN: u8 = b'\r';
/// The adapter's answer to a command it refused.
pub const BELL: u8 = 0x07;
/// Longest line the deframer keeps: an extended frame with 8 bytes and a 4-digit timestamp
/// (`T` + 8 + 1 + 16 + 4 characters).
pub const MAX_LINE_LENGTH: usize = 30;
/// Longest encoded line this module writes: `tIIIL` + 16 data digits + `\r`.
pub const MAX_ENCODED_LENGTH: usize = 22;

/// The SLCAN bitrate commands `S0` to `S8`, by bitrate (bit/s).
pub const BITRATES: [(u32, u8); 9] = [
    (10_000, b'0'),
    (20_000, b'1'),
    (50_000, b'2'),
    (100_000, b'3'),
    (125_000, b'4'),
    (250_000, b'5'),
    (500_000, b'6'),
    (800_000, b'7'),
    (1_000_000, b'8'),
];

/// The command digit of a bitrate (bit/s), if SLCAN has one.
pub fn bitrate_digit(bitrate: u32) -> Option<u8> {
    BITRATES
        .iter()
        .find(|(rate, _)| *rate == bitrate)
        .map(|(_, digit)| *digit)
}

/// One line of either direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SlcanLine {
    /// An empty line: the adapter's "done", or an empty command (python-can sends one after
    /// the bitrate).
    Done,
    /// `\a`: the adapter refused the command.
    Refused,
    /// `z` or `Z`: the adapter queued a transmitted frame (Lawicel's acknowledgement).
    Transmitted,
    /// `tIIIL<data>`: a data frame with an 11-bit identifier (a trailing timestamp is dropped).
    Frame(CanFrame),
    /// `TIIIIIIIIL<data>`, `r...` or `R...`: an extended-id or remote frame, which CANopen's
    /// predefined connection set does not use; kept as its type letter.
    UnusedFrame(u8),
    /// `Sn`: set the bitrate to the n-th of [`BITRATES`].
    Bitrate(u8),
    /// `O`: open the channel.
    Open,
    /// `L`: open the channel listen-only.
    ListenOnly,
    /// `C`: close the channel.
    Close,
    /// Another command or answer (`V`, `N`, `F`, `s`, `Z1`, ...), by its letter.
    Other(u8),
}

/// A line that is not SLCAN.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SlcanError {
    /// More than [`MAX_LINE_LENGTH`] characters before the terminator.
    LineTooLong,
    /// A byte that is not printable ASCII inside a line.
    NotText,
    /// A character where a hexadecimal digit belongs.
    NotHexadecimal,
    /// A `t` frame whose three identifier digits exceed 0x7FF.
    IdentifierTooLarge,
    /// A length digit over 8, or a line shorter than its length digit says.
    WrongLength,
    /// A bitrate command other than `S0` to `S8`.
    UnknownBitrate,
}

impl SlcanError {
    /// What is wrong, as a static string (for errors that carry no allocation).
    pub fn describe(self) -> &'static str {
        match self {
            SlcanError::LineTooLong => "SLCAN line longer than 30 characters",
            SlcanError::NotText => "SLCAN line with a byte that is not printable ASCII",
            SlcanError::NotHexadecimal => {
                "SLCAN frame with a character that is not a hexadecimal digit"
            }
            SlcanError::IdentifierTooLarge => "SLCAN standard frame with an identifier over 0x7FF",
            SlcanError::WrongLength => "SLCAN frame whose length digit does not match its data",
            SlcanError::UnknownBitrate => "SLCAN bitrate command other than S0 to S8",
        }
    }
}

impl std::fmt::Display for SlcanError {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter.write_str(self.describe())
    }
}

impl std::error::Error for SlcanError {}

/// Cuts a byte stream into [`SlcanLine`]s.
#[derive(Clone, Debug)]
pub struct SlcanDeframer {
    line: [u8; MAX_LINE_LENGTH],
    length: usize,
    /// What spoils the line being read, reported at its terminator.
    spoiled: Option<SlcanError>,
}

impl Default for SlcanDeframer {
    fn default() -> SlcanDeframer {
        SlcanDeframer {
            line: [0; MAX_LINE_LENGTH],
            length: 0,
            spoiled: None,
        }
    }
}

impl SlcanDeframer {
    /// Takes one byte; returns a line (or why it is not one) at each terminator.
    pub fn push(&mut self, byte: u8) -> Option<Result<SlcanLine, SlcanError>> {
        match byte {
            CARRIAGE_RETURN => {
                let result = match self.spoiled.take() {
                    Some(error) => Err(error),
                    None => parse_line(&self.line[..self.length]),
                };
                self.length = 0;
                Some(result)
            }
            BELL if self.length == 0 && self.spoiled.is_none() => Some(Ok(SlcanLine::Refused)),
            BELL => {
                // A refusal right after garbage: report the garbage, resynchronised.
                self.length = 0;
                self.spoiled.take().map(Err)
            }
            // A line feed between lines (some tools send CR LF) is not part of any line.
            b'\n' if self.length == 0 && self.spoiled.is_none() => None,
            _ if self.spoiled.is_some() => None,
            0x20..=0x7E if self.length < MAX_LINE_LENGTH => {
                self.line[self.length] = byte;
                self.length += 1;
                None
            }
            0x20..=0x7E => {
                self.spoiled = Some(SlcanError::LineTooLong);
                None
            }
            _ => {
                self.spoiled = Some(SlcanError::NotText);
                None
            }
        }
    }
}

impl Deframe for SlcanDeframer {
    type Frame = SlcanLine;
    type Error = SlcanError;

    fn push(&mut self, byte: u8) -> Option<Result<SlcanLine, SlcanError>> {
        SlcanDeframer::push(self, byte)
    }
}

fn hex_value(digit: u8) -> Result<u8, SlcanError> {
    match digit {
        b'0'..=b'9' => Ok(digit - b'0'),
        b'a'..=b'f' => Ok(digit - b'a' + 10),
        b'A'..=b'F' => Ok(digit - b'A' + 10),
        _ => Err(SlcanError::NotHexadecimal),
    }
}

fn hex_number(digits: &[u8]) -> Result<u32, SlcanError> {
    digits.iter().try_fold(0u32, |value, &digit| {
        Ok(value << 4 | u32::from(hex_value(digit)?))
    })
}

/// A `tIIIL<data>[TTTT]` line (without its terminator).
fn parse_standard_frame(line: &[u8]) -> Result<SlcanLine, SlcanError> {
    if line.len() < 5 {
        return Err(SlcanError::WrongLength);
    }
    let id = hex_number(&line[1..4])?;
    let length = usize::from(hex_value(line[4])?);
    let data_digits = &line[5..];
    // The data, optionally followed by a 4-digit timestamp (the adapter's `Z1` mode).
    if length > MAX_DATA_LENGTH
        || (data_digits.len() != 2 * length && data_digits.len() != 2 * length + 4)
    {
        return Err(SlcanError::WrongLength);
    }
    hex_number(data_digits.get(2 * length..).unwrap_or_default())?;
    let mut data = [0u8; MAX_DATA_LENGTH];
    for (byte, pair) in data
        .iter_mut()
        .zip(data_digits.chunks_exact(2))
        .take(length)
    {
        *byte = hex_value(pair[0])? << 4 | hex_value(pair[1])?;
    }
    if id > u32::from(MAX_STANDARD_ID) {
        return Err(SlcanError::IdentifierTooLarge);
    }
    CanFrame::new(id as u16, &data[..length])
        .map(SlcanLine::Frame)
        .ok_or(SlcanError::WrongLength)
}

fn parse_line(line: &[u8]) -> Result<SlcanLine, SlcanError> {
    let Some(&letter) = line.first() else {
        return Ok(SlcanLine::Done);
    };
    match (letter, line.len()) {
        (b't', _) => parse_standard_frame(line),
        (b'T' | b'r' | b'R', _) => Ok(SlcanLine::UnusedFrame(letter)),
        (b'z' | b'Z', 1) => Ok(SlcanLine::Transmitted),
        (b'S', 2) => match line[1] {
            digit @ b'0'..=b'8' => Ok(SlcanLine::Bitrate(digit - b'0')),
            _ => Err(SlcanError::UnknownBitrate),
        },
        (b'S', _) => Err(SlcanError::UnknownBitrate),
        (b'O', 1) => Ok(SlcanLine::Open),
        (b'L', 1) => Ok(SlcanLine::ListenOnly),
        (b'C', 1) => Ok(SlcanLine::Close),
        _ => Ok(SlcanLine::Other(letter)),
    }
}

const HEX_DIGITS: &[u8; 16] = b"0123456789ABCDEF";

/// Writes `frame` as `tIIIL<data>\r` into `buffer`; returns the line's length (bytes).
pub fn encode_frame(frame: &CanFrame, buffer: &mut [u8; MAX_ENCODED_LENGTH]) -> usize {
    buffer[0] = b't';
    for (position, shift) in [(1, 8), (2, 4), (3, 0)] {
        buffer[position] = HEX_DIGITS[usize::from((frame.id >> shift) & 0xF)];
    }
    let data = frame.data();
    buffer[4] = HEX_DIGITS[data.len()];
    let mut length = 5;
    for byte in data {
        buffer[length] = HEX_DIGITS[usize::from(byte >> 4)];
        buffer[length + 1] = HEX_DIGITS[usize::from(byte & 0xF)];
        length += 2;
    }
    buffer[length] = CARRIAGE_RETURN;
    length + 1
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines(bytes: &[u8]) -> Vec<Result<SlcanLine, SlcanError>> {
        crate::transport::deframe_all(SlcanDeframer::default(), bytes)
    }

    fn frame(id: u16, data: &[u8]) -> SlcanLine {
        SlcanLine::Frame(CanFrame::new(id, data).unwrap())
    }

    #[test]
    fn frames_round_trip_through_their_lines() {
        for (id, data) in [
            (0x000, &[0x01, 0x00][..]),
            (0x080, &[][..]),
            (0x7FF, &[0xDE, 0xAD, 0xBE, 0xEF, 0x00, 0x11, 0x22, 0x33][..]),
        ] {
            let original = CanFrame::new(id, data).unwrap();
            let mut buffer = [0; MAX_ENCODED_LENGTH];
            let length = encode_frame(&original, &mut buffer);
            assert_eq!(lines(&buffer[..length]), [Ok(SlcanLine::Frame(original))]);
        }
    }

    #[test]
    fn the_lawicel_examples_parse_as_documented() {
        // The Lawicel manual's examples: t10021133 is id 0x100 with the bytes 11 33.
        assert_eq!(lines(b"t10021133\r"), [Ok(frame(0x100, &[0x11, 0x33]))]);
        assert_eq!(lines(b"t0200\r"), [Ok(frame(0x020, &[]))]);
        // With a timestamp (Z1 mode), which is dropped.
        assert_eq!(lines(b"t10021133EA5F\r"), [Ok(frame(0x100, &[0x11, 0x33]))]);
        let mut buffer = [0; MAX_ENCODED_LENGTH];
        let length = encode_frame(&CanFrame::new(0x100, &[0x11, 0x33]).unwrap(), &mut buffer);
        assert_eq!(&buffer[..length], b"t10021133\r");
        assert_eq!(
            lines(b"C\rS8\r\rO\rz\r\x07V\rT1234567820000\r"),
            [
                Ok(SlcanLine::Close),
                Ok(SlcanLine::Bitrate(8)),
                Ok(SlcanLine::Done),
                Ok(SlcanLine::Open),
                Ok(SlcanLine::Transmitted),
                Ok(SlcanLine::Refused),
                Ok(SlcanLine::Other(b'V')),
                Ok(SlcanLine::UnusedFrame(b'T')),
            ]
        );
        assert_eq!(bitrate_digit(1_000_000), Some(b'8'));
        assert_eq!(bitrate_digit(1_000), None);
    }

    #[test]
    fn every_malformed_line_is_named() {
        assert_eq!(lines(b"t1G00\r"), [Err(SlcanError::NotHexadecimal)]);
        assert_eq!(
            lines(b"t10091122334455667788\r"),
            [Err(SlcanError::WrongLength)]
        );
        assert_eq!(lines(b"t100211\r"), [Err(SlcanError::WrongLength)]);
        assert_eq!(lines(b"t10\r"), [Err(SlcanError::WrongLength)]);
        assert_eq!(lines(b"t1002113X\r"), [Err(SlcanError::NotHexadecimal)]);
        assert_eq!(lines(b"t8000\r"), [Err(SlcanError::IdentifierTooLarge)]);
        assert_eq!(lines(b"S9\r"), [Err(SlcanError::UnknownBitrate)]);
        assert_eq!(lines(b"t10\x0021133\r"), [Err(SlcanError::NotText)]);
        assert_eq!(lines(&[b'x'; 40]).len(), 0);
        let mut long = vec![b't'; 40];
        long.push(b'\r');
        assert_eq!(lines(&long), [Err(SlcanError::LineTooLong)]);
    }

    #[test]
    fn the_deframer_resynchronises_after_garbage() {
        let mut stream = b"\xFF\xFEgarbage\x01".to_vec();
        stream.extend_from_slice(b"\rt1811AB\r\nt1810\r");
        assert_eq!(
            lines(&stream),
            [
                Err(SlcanError::NotText),
                Ok(frame(0x181, &[0xAB])),
                Ok(frame(0x181, &[])),
            ]
        );
        // Garbage ended by a refusal: the garbage is reported, the next line is clean.
        assert_eq!(
            lines(b"\x80\x07t0800\r"),
            [Err(SlcanError::NotText), Ok(frame(0x080, &[]))]
        );
    }

    #[test]
    fn no_byte_sequence_panics() {
        let mut deframer = SlcanDeframer::default();
        let mut state = 0x1234_5678u32;
        for _ in 0..200_000 {
            state = state.wrapping_mul(1_103_515_245).wrapping_add(12_345);
            let byte = match state >> 28 {
                0 => b'\r',
                1 => b't',
                2..=7 => HEX_DIGITS[(state >> 20) as usize & 0xF],
                _ => (state >> 16) as u8,
            };
            let _ = deframer.push(byte);
        }
    }
}
