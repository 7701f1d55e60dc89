//! A link to the hand as the rest of the crate sees it: its reader and writer halves, its
//! [`TransportError`], the UDP sender the board answers, and the [`FrameReceiver`] that turns
//! the reader's bytes into frames of any protocol through that protocol's [`Deframe`].

use std::io;
use std::net::SocketAddr;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::protocol::Deframer;
use crate::sync::lock;

/// A link failure.
#[derive(Debug, thiserror::Error)]
pub enum TransportError {
    /// The other side closed the link.
    #[error("the link was closed by the other side ({0})")]
    Closed(&'static str),
    /// A system call on the link failed.
    #[error("{operation} failed: {source}")]
    Io {
        /// Which operation.
        operation: &'static str,
        /// The underlying error.
        source: io::Error,
    },
    /// The host of a UDP device has no address.
    #[error("cannot resolve host {address}: {source}")]
    Resolve {
        /// The device's HOST:PORT.
        address: String,
        /// The resolver's error.
        source: io::Error,
    },
    /// The kernel cannot open a CAN socket.
    #[error(
        "the kernel has no CAN support (PF_CAN: {0}): load the can and can_raw modules \
         (modprobe can_raw), or use a kernel built with CONFIG_CAN_RAW"
    )]
    NoCanSupport(io::Error),
    /// No network interface has the device's name.
    #[error(
        "no CAN interface {interface:?} ({source}): list them with `ip -details link show type \
         can`, bring one up with `ip link set {interface} up type can bitrate 1000000`"
    )]
    NoInterface {
        /// The interface name as given.
        interface: String,
        /// The kernel's error.
        source: io::Error,
    },
    /// Writing a frame did not complete within the write timeout.
    #[error("writing a frame did not complete within {0:?}")]
    WriteTimeout(Duration),
}

impl TransportError {
    pub(super) fn io(operation: &'static str, source: io::Error) -> TransportError {
        match source.kind() {
            io::ErrorKind::ConnectionRefused => TransportError::Closed("connection refused"),
            _ => TransportError::Io { operation, source },
        }
    }
}

/// The receiving half of a link.
pub trait LinkReader: Send {
    /// Reads the bytes available, waiting at most `timeout` for the first; Ok(0) when none came.
    fn read_some(&mut self, buffer: &mut [u8], timeout: Duration) -> Result<usize, TransportError>;
}

/// The sending half of a link.
pub trait LinkWriter: Send {
    /// Writes one whole frame.
    fn write_frame(&mut self, frame: &[u8]) -> Result<(), TransportError>;
}

/// An open link, split.
pub struct Link {
    /// The receiving half.
    pub reader: Box<dyn LinkReader>,
    /// The sending half.
    pub writer: Box<dyn LinkWriter>,
    /// Where the link goes, for messages.
    pub description: String,
    /// The board side of UDP: who sent the latest datagram (and gets the next answer); none
    /// on links with a single peer.
    pub sender: Option<LatestSender>,
}

/// The address of the latest datagram's sender on the board side of UDP, which the writer
/// answers; shared by the link's reader and writer, read by the board for its session's host.
#[derive(Clone, Debug, Default)]
pub struct LatestSender(Arc<Mutex<Option<SocketAddr>>>);

impl LatestSender {
    /// The sender of the latest datagram, if any came.
    pub fn get(&self) -> Option<SocketAddr> {
        *lock(&self.0)
    }

    pub(super) fn set(&self, address: SocketAddr) {
        *lock(&self.0) = Some(address);
    }
}

/// A protocol's byte-stream parser: takes the link's bytes one at a time and says when one
/// completes a frame (decoded, or what is wrong with it). It resynchronises by itself after
/// garbage, never panics on any byte sequence and allocates nothing.
pub trait Deframe {
    /// A decoded frame.
    type Frame;
    /// What is wrong with a frame that could not be decoded.
    type Error;

    /// Takes one byte; returns the frame (or its error) when `byte` ends one.
    fn push(&mut self, byte: u8) -> Option<Result<Self::Frame, Self::Error>>;
}

impl Deframe for Deframer {
    type Frame = crate::protocol::Message;
    type Error = crate::protocol::FrameError;

    fn push(&mut self, byte: u8) -> Option<Result<Self::Frame, Self::Error>> {
        Deframer::push(self, byte)
    }
}

/// A frame of the protocol `D` as its deframer cut it: decoded, or what is wrong with it.
pub type Received<D> = Result<<D as Deframe>::Frame, <D as Deframe>::Error>;

/// Every frame `deframer` cuts from `bytes`, in order (for the codecs' tests).
#[cfg(test)]
pub(crate) fn deframe_all<D: Deframe>(mut deframer: D, bytes: &[u8]) -> Vec<Received<D>> {
    bytes
        .iter()
        .filter_map(|&byte| deframer.push(byte))
        .collect()
}

/// Bytes read from the link in one call, at most: several frames of any protocol here, and a
/// whole UDP datagram of the longest board frame.
const CHUNK_LENGTH: usize = 4 * crate::protocol::MAX_FRAME_LENGTH;

/// Turns a link's byte stream into frames of the protocol `D` (the board protocol's by
/// default).
pub struct FrameReceiver<D: Deframe = Deframer> {
    reader: Box<dyn LinkReader>,
    chunk: [u8; CHUNK_LENGTH],
    chunk_length: usize,
    chunk_position: usize,
    deframer: D,
}

impl FrameReceiver<Deframer> {
    /// Receives the board protocol's frames that arrive on `reader`.
    pub fn new(reader: Box<dyn LinkReader>) -> FrameReceiver<Deframer> {
        FrameReceiver::with_deframer(reader, Deframer::default())
    }
}

impl<D: Deframe> FrameReceiver<D> {
    /// Receives the frames that `deframer` cuts from the bytes arriving on `reader`.
    pub fn with_deframer(reader: Box<dyn LinkReader>, deframer: D) -> FrameReceiver<D> {
        FrameReceiver {
            reader,
            chunk: [0; CHUNK_LENGTH],
            chunk_length: 0,
            chunk_position: 0,
            deframer,
        }
    }

    /// The next frame, waiting until `deadline`; Ok(None) when none completed in time.
    pub fn receive(&mut self, deadline: Instant) -> Result<Option<Received<D>>, TransportError> {
        loop {
            while self.chunk_position < self.chunk_length {
                let byte = self.chunk[self.chunk_position];
                self.chunk_position += 1;
                if let Some(frame) = self.deframer.push(byte) {
                    return Ok(Some(frame));
                }
            }
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Ok(None);
            }
            self.chunk_length = self.reader.read_some(&mut self.chunk, left)?;
            self.chunk_position = 0;
        }
    }
}
