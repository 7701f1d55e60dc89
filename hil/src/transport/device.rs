//! Where the board is: the [`Device`] string (`serial:PATH[?baud=N]` or `udp:HOST:PORT`), parsed
//! with a [`DeviceError`] naming the problem, and opened as a link.

use std::time::Duration;

use super::link::{Link, TransportError};
use super::serial::{baud_constant, open_serial};
use super::udp::open_udp;

/// Where the board is: `serial:/dev/ttyACM0?baud=1000000` or `udp:127.0.0.1:7000`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Device {
    /// A serial line.
    Serial {
        /// The device file, e.g. /dev/ttyACM0.
        path: String,
        /// The baud rate.
        baud: u32,
    },
    /// A board on UDP.
    Udp {
        /// The board's HOST:PORT.
        address: String,
    },
}

/// Baud rate of a serial device given without `?baud=`.
pub const DEFAULT_BAUD: u32 = 1_000_000;

/// A device string that cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("device {device:?}: {problem} (expected serial:PATH[?baud=N] or udp:HOST:PORT)")]
pub struct DeviceError {
    /// The device string as given.
    pub device: String,
    /// What is wrong with it.
    pub problem: String,
}

impl Device {
    /// Parses a device string.
    pub fn parse(device: &str) -> Result<Device, DeviceError> {
        let error = |problem: String| DeviceError {
            device: device.to_owned(),
            problem,
        };
        if let Some(rest) = device.strip_prefix("serial:") {
            let (path, options) = rest.split_once('?').unwrap_or((rest, ""));
            if path.is_empty() {
                return Err(error("no path".into()));
            }
            let mut baud = DEFAULT_BAUD;
            for option in options.split('&').filter(|option| !option.is_empty()) {
                match option.split_once('=') {
                    Some(("baud", value)) => {
                        baud = value
                            .parse()
                            .map_err(|_| error(format!("baud {value:?} is not a number")))?;
                        baud_constant(baud).map_err(|problem| error(problem.to_string()))?;
                    }
                    _ => return Err(error(format!("unknown option {option:?}"))),
                }
            }
            Ok(Device::Serial {
                path: path.to_owned(),
                baud,
            })
        } else if let Some(address) = device.strip_prefix("udp:") {
            if address.rsplit_once(':').is_none() {
                return Err(error("no port".into()));
            }
            Ok(Device::Udp {
                address: address.to_owned(),
            })
        } else {
            Err(error("unknown scheme".into()))
        }
    }

    /// Opens the link; `write_timeout` bounds every frame write.
    pub fn open(&self, write_timeout: Duration) -> Result<Link, TransportError> {
        match self {
            Device::Serial { path, baud } => open_serial(path, *baud, write_timeout),
            Device::Udp { address } => open_udp(address),
        }
    }
}

impl std::fmt::Display for Device {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Device::Serial { path, baud } => write!(formatter, "serial:{path}?baud={baud}"),
            Device::Udp { address } => write!(formatter, "udp:{address}"),
        }
    }
}
