//! [`CanWire`], the one piece in which the CANopen backend's links differ: how a [`CanFrame`]
//! goes onto the link and comes off it (SLCAN's ASCII lines on a serial port, or SocketCAN's
//! 16-byte records on a CAN_RAW socket), and how the channel is opened and closed. The port,
//! the start-up and the driver are generic over it.

use std::time::Duration;

use super::frame::CanFrame;
use super::port::Port;
use crate::driver::DriverError;
use crate::transport::{Deframe, Device, Received};

/// Longest encoding of one frame on any wire (bytes): SLCAN's `tIIIL` + 16 digits + `\r`.
pub const MAX_ENCODED_LENGTH: usize = super::slcan::MAX_ENCODED_LENGTH;

const _: () = assert!(super::socketcan::RECORD_LENGTH <= MAX_ENCODED_LENGTH);

/// What one unit received from the link is to the CANopen layer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Incoming {
    /// A standard data frame from the bus.
    Frame(CanFrame),
    /// The adapter refused a command or a frame (SLCAN's `\a`).
    Refused,
    /// Something of the link's own that is no frame (an adapter's acknowledgement).
    Skip,
    /// A unit that could not be decoded, named.
    Malformed(&'static str),
}

/// How CAN frames go onto and come off one kind of link; the link's deframer.
pub trait CanWire: Deframe + Default + Send + Sized + 'static {
    /// What the link is, for messages ("the SLCAN adapter").
    const KIND: &'static str;

    /// Whether `device` is a link of this wire (`Device::open` opens it).
    fn speaks(device: &Device) -> bool;

    /// Writes `frame`'s encoding at the start of `buffer` (at least [`MAX_ENCODED_LENGTH`]
    /// bytes); returns its length (bytes).
    fn encode(frame: &CanFrame, buffer: &mut [u8]) -> usize;

    /// What a received unit is.
    fn classify(received: Received<Self>) -> Incoming;

    /// Readies the CAN channel at `bitrate` (bit/s) before the start-up's first frame; by
    /// default nothing (a SocketCAN interface's bitrate is set with `ip link`, and a down
    /// interface fails the first write, naming it).
    fn open_channel(
        _port: &mut Port<Self>,
        _bitrate: u32,
        _timeout: Duration,
    ) -> Result<(), DriverError> {
        Ok(())
    }

    /// Closes the channel when the driver is dropped, best effort; by default nothing.
    fn close_channel(_port: &mut Port<Self>) {}
}
