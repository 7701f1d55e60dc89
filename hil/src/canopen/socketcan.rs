//! SocketCAN's wire: the kernel's 16-byte `struct can_frame` records that a CAN_RAW socket reads
//! and writes, one per system call (identifier and flags in host byte order, the length, three
//! padding bytes, eight data bytes). The codec refuses what CANopen's predefined connection set
//! does not use (extended identifiers, remote and error frames) with a message; the socket is
//! opened with a filter that keeps those out anyway (`transport::open_socketcan`, which
//! `Device::open` calls).

use super::frame::{CanFrame, MAX_DATA_LENGTH, MAX_STANDARD_ID};
use super::port::{CanWire, Incoming};
use crate::transport::{Deframe, Device, Received};

/// Length of one `struct can_frame` record (bytes): the kernel's CAN_MTU.
pub const RECORD_LENGTH: usize = 16;
/// Identifier flag of an extended (29-bit) frame.
pub const EXTENDED_FLAG: u32 = 0x8000_0000;
/// Identifier flag of a remote transmission request.
pub const REMOTE_FLAG: u32 = 0x4000_0000;
/// Identifier flag of an error frame (the controller's report, not a bus frame).
pub const ERROR_FLAG: u32 = 0x2000_0000;

const _: () = assert!(RECORD_LENGTH == std::mem::size_of::<libc::can_frame>());
// A record fits the port's encoding buffer.
const _: () = assert!(RECORD_LENGTH <= super::port::MAX_ENCODED_LENGTH);

/// A record that is not a standard data frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RecordError {
    /// An extended (29-bit) identifier.
    Extended,
    /// A remote transmission request.
    Remote,
    /// An error frame of the CAN controller.
    ErrorFrame,
    /// A length over 8 bytes.
    WrongLength,
}

impl RecordError {
    /// What is wrong, as a static string (for errors that carry no allocation).
    pub fn describe(self) -> &'static str {
        match self {
            RecordError::Extended => "CAN record with an extended (29-bit) identifier",
            RecordError::Remote => "CAN record of a remote transmission request",
            RecordError::ErrorFrame => "CAN error frame (the controller reports a bus error)",
            RecordError::WrongLength => "CAN record whose length is over 8 bytes",
        }
    }
}

/// `frame` as a `struct can_frame` record.
pub fn encode_record(frame: &CanFrame) -> [u8; RECORD_LENGTH] {
    let mut record = [0u8; RECORD_LENGTH];
    record[..4].copy_from_slice(&u32::from(frame.id).to_ne_bytes());
    let data = frame.data();
    record[4] = data.len() as u8;
    record[8..8 + data.len()].copy_from_slice(data);
    record
}

/// The standard data frame of a `struct can_frame` record.
pub fn decode_record(record: &[u8; RECORD_LENGTH]) -> Result<CanFrame, RecordError> {
    let id = u32::from_ne_bytes([record[0], record[1], record[2], record[3]]);
    if id & ERROR_FLAG != 0 {
        return Err(RecordError::ErrorFrame);
    }
    if id & EXTENDED_FLAG != 0 {
        return Err(RecordError::Extended);
    }
    if id & REMOTE_FLAG != 0 {
        return Err(RecordError::Remote);
    }
    let length = usize::from(record[4]);
    if length > MAX_DATA_LENGTH {
        return Err(RecordError::WrongLength);
    }
    // Without the flags, the identifier is 11 bits (the EFF flag is clear).
    let id = (id & u32::from(MAX_STANDARD_ID)) as u16;
    CanFrame::new(id, &record[8..8 + length]).ok_or(RecordError::WrongLength)
}

/// Cuts a CAN_RAW socket's bytes into records: every read returns whole records, so counting
/// to 16 keeps the alignment.
#[derive(Clone, Debug, Default)]
pub struct RecordDeframer {
    record: [u8; RECORD_LENGTH],
    length: usize,
}

impl Deframe for RecordDeframer {
    type Frame = CanFrame;
    type Error = RecordError;

    fn push(&mut self, byte: u8) -> Option<Result<CanFrame, RecordError>> {
        self.record[self.length] = byte;
        self.length += 1;
        if self.length < RECORD_LENGTH {
            return None;
        }
        self.length = 0;
        Some(decode_record(&self.record))
    }
}

impl CanWire for RecordDeframer {
    const KIND: &'static str = "the SocketCAN interface";

    fn speaks(device: &Device) -> bool {
        matches!(device, Device::CanopenSocketcan { .. })
    }

    fn encode(frame: &CanFrame, buffer: &mut [u8]) -> usize {
        buffer[..RECORD_LENGTH].copy_from_slice(&encode_record(frame));
        RECORD_LENGTH
    }

    fn classify(received: Received<Self>) -> Incoming {
        match received {
            Ok(frame) => Incoming::Frame(frame),
            Err(error) => Incoming::Malformed(error.describe()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standard_frames_of_every_length_round_trip_through_their_records() {
        let data = [0xDE, 0xAD, 0xBE, 0xEF, 0x00, 0x11, 0x22, 0x33];
        for (id, length) in [(0x000, 0), (0x080, 0), (0x181, 8), (0x7FF, 3), (0x601, 8)] {
            for length in [length, 1, 5] {
                let frame = CanFrame::new(id, &data[..length]).unwrap();
                let record = encode_record(&frame);
                assert_eq!(decode_record(&record), Ok(frame));
                assert_eq!(usize::from(record[4]), length);
                assert_eq!(&record[5..8], [0, 0, 0], "padding");
            }
        }
        // Two records in one stream, as two reads return them.
        let first = CanFrame::new(0x701, &[0x05]).unwrap();
        let second = CanFrame::new(0x281, &[1, 2, 3, 4]).unwrap();
        let mut stream = encode_record(&first).to_vec();
        stream.extend_from_slice(&encode_record(&second));
        assert_eq!(
            crate::transport::deframe_all(RecordDeframer::default(), &stream),
            [Ok(first), Ok(second)]
        );
    }

    #[test]
    fn the_record_layout_is_the_kernels() {
        // struct can_frame of id 0x123, 2 bytes AB CD: can_id in host order, len at byte 4.
        let record = encode_record(&CanFrame::new(0x123, &[0xAB, 0xCD]).unwrap());
        let mut expected = [0u8; RECORD_LENGTH];
        expected[..4].copy_from_slice(&0x123u32.to_ne_bytes());
        expected[4] = 2;
        expected[8] = 0xAB;
        expected[9] = 0xCD;
        assert_eq!(record, expected);
    }

    #[test]
    fn extended_remote_error_and_overlong_records_are_refused_with_a_message() {
        let with_id = |id: u32, length: u8| {
            let mut record = [0u8; RECORD_LENGTH];
            record[..4].copy_from_slice(&id.to_ne_bytes());
            record[4] = length;
            record
        };
        for (record, error, message) in [
            (
                with_id(EXTENDED_FLAG | 0x1234_5678 & 0x1FFF_FFFF, 0),
                RecordError::Extended,
                "extended (29-bit) identifier",
            ),
            (
                with_id(REMOTE_FLAG | 0x181, 0),
                RecordError::Remote,
                "remote transmission request",
            ),
            (
                with_id(ERROR_FLAG | 0x40, 8),
                RecordError::ErrorFrame,
                "error frame",
            ),
            (with_id(0x181, 9), RecordError::WrongLength, "over 8 bytes"),
            (with_id(0x181, 15), RecordError::WrongLength, "over 8 bytes"),
        ] {
            assert_eq!(decode_record(&record), Err(error));
            assert!(error.describe().contains(message), "{}", error.describe());
            assert_eq!(
                RecordDeframer::classify(Err(error)),
                Incoming::Malformed(error.describe())
            );
        }
    }
}
