//! Byte links to the board: a serial line (termios through `libc`: raw mode, configurable baud,
//! exclusive open), UDP, or a SocketCAN interface's CAN_RAW socket (`socketcan`), and for the emulator the board side of both (a pseudo terminal or a
//! bound UDP socket). A link is split into a reader and a writer so that the watchdog thread can
//! send a safe stop while the control thread waits for a reply.
//!
//! The link and its frame receiver are in `link`, the device string in `device`, the two kinds
//! of link in `serial` (the crate's termios code) and `udp`; all re-exported here. Both need
//! Linux: elsewhere `unsupported` stands in for `serial`, refusing every open with the reason,
//! and the UDP link refuses its first wait.

mod device;
mod link;
#[cfg_attr(not(target_os = "linux"), path = "transport/unsupported.rs")]
mod serial;
#[cfg(target_os = "linux")]
mod socketcan;
mod udp;

pub use device::{
    Device, DeviceError, DEFAULT_BAUD, DEFAULT_CAN_BITRATE, DEFAULT_DYNAMIXEL_BAUD, SLCAN_BITRATES,
};
#[cfg(test)]
pub(crate) use link::deframe_all;
pub use link::{
    Deframe, FrameReceiver, LatestSender, Link, LinkReader, LinkWriter, Received, TransportError,
};
#[cfg(not(target_os = "linux"))]
pub use serial::open_socketcan;
pub use serial::{is_exclusive, open_pseudo_terminal, open_serial};
#[cfg(target_os = "linux")]
pub use socketcan::open_socketcan;
pub use udp::{bind_udp_board, open_udp, resolve_udp};
