//! The serial module on systems other than Linux: the serial line needs termios with Linux's
//! baud rates and pseudo terminals, and both links wait on ppoll, so every serial open and the
//! UDP link's first wait are refused with the reason (the HIL unit then answers fmi2Error saying
//! so; the simulation units do not use this module).

use std::io;
use std::time::Duration;

use super::link::{Link, TransportError};

/// Why a link cannot be opened here.
const REFUSAL: &str = "the HIL links need Linux (termios, ppoll, openpty); this build is not for \
                       Linux, so the HIL unit cannot reach a board here";

/// The error of a refused `operation`.
pub(super) fn refused(operation: &'static str) -> TransportError {
    TransportError::io(
        operation,
        io::Error::new(io::ErrorKind::Unsupported, REFUSAL),
    )
}

/// Accepts every baud rate: which ones the terminal supports is Linux's to say, and the open is
/// refused anyway.
pub(super) fn baud_constant(baud: u32) -> Result<u32, &'static str> {
    Ok(baud)
}

/// Refused: serial links need Linux.
pub fn open_serial(
    _path: &str,
    _baud: u32,
    _write_timeout: Duration,
) -> Result<Link, TransportError> {
    Err(refused("serial open"))
}

/// Refused: terminals' exclusive mode is Linux's here.
pub fn is_exclusive(_fd: std::ffi::c_int) -> io::Result<bool> {
    Err(io::Error::new(io::ErrorKind::Unsupported, REFUSAL))
}

/// Refused: pseudo terminals need Linux.
pub fn open_pseudo_terminal(_write_timeout: Duration) -> Result<(Link, String), TransportError> {
    Err(refused("openpty"))
}

/// Refused: SocketCAN is Linux's.
pub fn open_socketcan(_interface: &str, _write_timeout: Duration) -> Result<Link, TransportError> {
    Err(refused("socketcan open"))
}
