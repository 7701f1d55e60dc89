//! Where the hand is and which protocol drives it: the [`Device`] string, parsed with a
//! [`DeviceError`] naming the problem, and opened as a link.
//!
//! | string | backend |
//! |---|---|
//! | `serial:PATH[?baud=N]`, `udp:HOST:PORT` | the board protocol (docs/hil-protocol.md) |
//! | `dynamixel:PATH[?baud=N&ids=1,2]` | Dynamixel Protocol 2.0 servos, ids in finger order |
//! | `canopen-slcan:PATH[?bitrate=N&nodes=1,2]` | CiA 402 drives on CAN through an SLCAN adapter, node ids in finger order |
//! | `canopen-socketcan:IFACE[?nodes=1,2]` | the same drives on a SocketCAN interface (its bitrate set with `ip link`) |

use std::time::Duration;

use super::link::{Link, TransportError};
use super::open_socketcan;
use super::serial::{baud_constant, open_serial};
use super::udp::open_udp;

/// Where the hand is: `serial:/dev/ttyACM0?baud=1000000`, `udp:127.0.0.1:7000`,
/// `dynamixel:/dev/ttyUSB0?baud=57600&ids=1,2` or `canopen-slcan:/dev/ttyACM0?nodes=1,2`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Device {
    /// The board protocol on a serial line.
    Serial {
        /// The device file, e.g. /dev/ttyACM0.
        path: String,
        /// The baud rate (bit/s).
        baud: u32,
    },
    /// The board protocol on UDP.
    Udp {
        /// The board's HOST:PORT.
        address: String,
    },
    /// Dynamixel Protocol 2.0 servos on a serial bus (RS-485 or TTL through a USB adapter).
    Dynamixel {
        /// The adapter's device file, e.g. /dev/ttyUSB0.
        path: String,
        /// The bus's baud rate (bit/s), as set in every servo.
        baud: u32,
        /// The servo ids, in finger order.
        ids: Vec<u8>,
    },
    /// CANopen CiA 402 drives on a CAN bus reached through an SLCAN (Lawicel) adapter.
    CanopenSlcan {
        /// The adapter's device file, e.g. /dev/ttyACM0.
        path: String,
        /// The CAN bus's bit rate (bit/s).
        bitrate: u32,
        /// The drives' node ids, in finger order.
        nodes: Vec<u8>,
    },
    /// CANopen CiA 402 drives on a SocketCAN interface, at the bitrate set with `ip link`.
    CanopenSocketcan {
        /// The network interface, e.g. can0.
        interface: String,
        /// The drives' node ids, in finger order.
        nodes: Vec<u8>,
    },
}

/// Longest network interface name (IFNAMSIZ less the NUL), in bytes.
pub const MAX_INTERFACE_NAME: usize = 15;

/// Baud rate of a board serial device given without `?baud=` (bit/s).
pub const DEFAULT_BAUD: u32 = 1_000_000;
/// Baud rate of a Dynamixel bus given without `?baud=`: the servos' factory setting (bit/s).
pub const DEFAULT_DYNAMIXEL_BAUD: u32 = 57_600;
/// Bit rate of a CAN bus given without `?bitrate=` (bit/s).
pub const DEFAULT_CAN_BITRATE: u32 = 1_000_000;
/// The CAN bit rates an SLCAN adapter can be set to (`S0` to `S8`), in bit/s.
pub const SLCAN_BITRATES: [u32; 9] = [
    10_000, 20_000, 50_000, 100_000, 125_000, 250_000, 500_000, 800_000, 1_000_000,
];

/// The forms a device string may take, for the error messages.
const FORMS: &str = "serial:PATH[?baud=N], udp:HOST:PORT, dynamixel:PATH[?baud=N&ids=1,2], \
                     canopen-slcan:PATH[?bitrate=N&nodes=1,2] or canopen-socketcan:IFACE[?nodes=1,2]";

/// A device string that cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("device {device:?}: {problem} (expected {FORMS})")]
pub struct DeviceError {
    /// The device string as given.
    pub device: String,
    /// What is wrong with it.
    pub problem: String,
}

/// The options after `?` of a device string, `key=value` separated by `&`.
struct Options<'a> {
    pairs: Vec<(&'a str, &'a str)>,
}

impl<'a> Options<'a> {
    /// Splits `PATH?options` into the path and the options; the path must not be empty and
    /// every option is `key=value` with a key in `known`.
    fn split(rest: &'a str, known: &[&str]) -> Result<(&'a str, Options<'a>), String> {
        let (path, options) = rest.split_once('?').unwrap_or((rest, ""));
        if path.is_empty() {
            return Err("no path".into());
        }
        let mut pairs = Vec::new();
        for option in options.split('&').filter(|option| !option.is_empty()) {
            match option.split_once('=') {
                Some((key, value)) if known.contains(&key) => pairs.push((key, value)),
                _ => return Err(format!("unknown option {option:?}")),
            }
        }
        Ok((path, Options { pairs }))
    }

    fn value(&self, key: &str) -> Option<&'a str> {
        self.pairs
            .iter()
            .rev()
            .find(|(name, _)| *name == key)
            .map(|(_, value)| *value)
    }

    /// The number `key` names, or `default`.
    fn number(&self, key: &str, default: u32) -> Result<u32, String> {
        match self.value(key) {
            None => Ok(default),
            Some(value) => value
                .parse()
                .map_err(|_| format!("{key} {value:?} is not a number")),
        }
    }

    /// The list of bus ids `key` names (1 to `highest` each, no repeats), or 1, 2.
    fn ids(&self, key: &str, highest: u8) -> Result<Vec<u8>, String> {
        let Some(value) = self.value(key) else {
            return Ok(vec![1, 2]);
        };
        let mut ids = Vec::new();
        for item in value.split(',') {
            let id: u8 = item
                .trim()
                .parse()
                .ok()
                .filter(|id| (1..=highest).contains(id))
                .ok_or_else(|| format!("{key}: {item:?} is not an id from 1 to {highest}"))?;
            if ids.contains(&id) {
                return Err(format!("{key}: id {id} is given twice"));
            }
            ids.push(id);
        }
        Ok(ids)
    }
}

impl Device {
    /// Parses a device string.
    pub fn parse(device: &str) -> Result<Device, DeviceError> {
        Device::parse_scheme(device).map_err(|problem| DeviceError {
            device: device.to_owned(),
            problem,
        })
    }

    fn parse_scheme(device: &str) -> Result<Device, String> {
        let (scheme, rest) = device
            .split_once(':')
            .ok_or_else(|| "no scheme".to_owned())?;
        match scheme {
            "serial" => {
                let (path, options) = Options::split(rest, &["baud"])?;
                let baud = options.number("baud", DEFAULT_BAUD)?;
                baud_constant(baud).map_err(|problem| problem.to_string())?;
                Ok(Device::Serial {
                    path: path.to_owned(),
                    baud,
                })
            }
            "udp" => {
                if rest.rsplit_once(':').is_none() {
                    return Err("no port".into());
                }
                Ok(Device::Udp {
                    address: rest.to_owned(),
                })
            }
            "dynamixel" => {
                let (path, options) = Options::split(rest, &["baud", "ids"])?;
                let baud = options.number("baud", DEFAULT_DYNAMIXEL_BAUD)?;
                baud_constant(baud).map_err(|problem| problem.to_string())?;
                // 253 is the highest id Protocol 2.0 gives a servo (254 is broadcast).
                let ids = options.ids("ids", 252)?;
                Ok(Device::Dynamixel {
                    path: path.to_owned(),
                    baud,
                    ids,
                })
            }
            "canopen-slcan" => {
                let (path, options) = Options::split(rest, &["bitrate", "nodes"])?;
                let bitrate = options.number("bitrate", DEFAULT_CAN_BITRATE)?;
                if !SLCAN_BITRATES.contains(&bitrate) {
                    return Err(format!(
                        "bitrate {bitrate} is not one an SLCAN adapter can be set to \
                         ({SLCAN_BITRATES:?} bit/s)"
                    ));
                }
                // CANopen node ids are 1 to 127.
                let nodes = options.ids("nodes", 127)?;
                Ok(Device::CanopenSlcan {
                    path: path.to_owned(),
                    bitrate,
                    nodes,
                })
            }
            "canopen-socketcan" => parse_socketcan(rest),
            _ => Err(format!("unknown scheme {scheme:?}")),
        }
    }

    /// The serial device file, for the links that are serial lines (every kind but UDP).
    pub fn serial_path(&self) -> Option<&str> {
        match self {
            Device::Serial { path, .. }
            | Device::Dynamixel { path, .. }
            | Device::CanopenSlcan { path, .. } => Some(path),
            Device::Udp { .. } | Device::CanopenSocketcan { .. } => None,
        }
    }

    /// The number of motors the device string names, for the backends that name them.
    pub fn motor_count(&self) -> Option<usize> {
        match self {
            Device::Dynamixel { ids, .. } => Some(ids.len()),
            Device::CanopenSlcan { nodes, .. } | Device::CanopenSocketcan { nodes, .. } => {
                Some(nodes.len())
            }
            Device::Serial { .. } | Device::Udp { .. } => None,
        }
    }

    /// Opens the link; `write_timeout` bounds every frame write. An SLCAN adapter is a USB
    /// serial device whose line speed does not matter; it is opened at [`DEFAULT_BAUD`].
    pub fn open(&self, write_timeout: Duration) -> Result<Link, TransportError> {
        match self {
            Device::Serial { path, baud } | Device::Dynamixel { path, baud, .. } => {
                open_serial(path, *baud, write_timeout)
            }
            Device::CanopenSlcan { path, .. } => open_serial(path, DEFAULT_BAUD, write_timeout),
            Device::Udp { address } => open_udp(address),
            Device::CanopenSocketcan { interface, .. } => open_socketcan(interface, write_timeout),
        }
    }
}

/// `IFACE[?nodes=1,2]`: the interface carries the bitrate, so the string has none.
fn parse_socketcan(rest: &str) -> Result<Device, String> {
    let (interface, options) = Options::split(rest, &["nodes", "bitrate"])
        .map_err(|problem| problem.replace("no path", "no interface name"))?;
    if options.value("bitrate").is_some() {
        return Err(format!(
            "a SocketCAN interface carries its own bitrate: set it with `ip link set {interface} \
             up type can bitrate N`, not in the device string"
        ));
    }
    if interface.len() > MAX_INTERFACE_NAME
        || interface.contains(|character: char| character == '/' || character.is_whitespace())
    {
        return Err(format!(
            "{interface:?} is not a network interface name (at most {MAX_INTERFACE_NAME} bytes, \
             no '/' or blanks)"
        ));
    }
    Ok(Device::CanopenSocketcan {
        interface: interface.to_owned(),
        nodes: options.ids("nodes", 127)?,
    })
}

/// Writes `ids` as `1,2`.
fn join(ids: &[u8]) -> String {
    ids.iter().map(u8::to_string).collect::<Vec<_>>().join(",")
}

impl std::fmt::Display for Device {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Device::Serial { path, baud } => write!(formatter, "serial:{path}?baud={baud}"),
            Device::Udp { address } => write!(formatter, "udp:{address}"),
            Device::Dynamixel { path, baud, ids } => {
                write!(formatter, "dynamixel:{path}?baud={baud}&ids={}", join(ids))
            }
            Device::CanopenSlcan {
                path,
                bitrate,
                nodes,
            } => write!(
                formatter,
                "canopen-slcan:{path}?bitrate={bitrate}&nodes={}",
                join(nodes)
            ),
            Device::CanopenSocketcan { interface, nodes } => {
                write!(
                    formatter,
                    "canopen-socketcan:{interface}?nodes={}",
                    join(nodes)
                )
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_backend_parses_with_its_defaults_and_prints_back() {
        for (text, device) in [
            (
                "serial:/dev/ttyACM0",
                Device::Serial {
                    path: "/dev/ttyACM0".into(),
                    baud: DEFAULT_BAUD,
                },
            ),
            (
                "dynamixel:/dev/ttyUSB0",
                Device::Dynamixel {
                    path: "/dev/ttyUSB0".into(),
                    baud: 57_600,
                    ids: vec![1, 2],
                },
            ),
            (
                "dynamixel:/dev/ttyUSB0?baud=1000000&ids=3,1",
                Device::Dynamixel {
                    path: "/dev/ttyUSB0".into(),
                    baud: 1_000_000,
                    ids: vec![3, 1],
                },
            ),
            (
                "canopen-socketcan:can0",
                Device::CanopenSocketcan {
                    interface: "can0".into(),
                    nodes: vec![1, 2],
                },
            ),
            (
                "canopen-socketcan:can1?nodes=3,4",
                Device::CanopenSocketcan {
                    interface: "can1".into(),
                    nodes: vec![3, 4],
                },
            ),
            (
                "canopen-slcan:/dev/ttyACM0?nodes=5,6",
                Device::CanopenSlcan {
                    path: "/dev/ttyACM0".into(),
                    bitrate: 1_000_000,
                    nodes: vec![5, 6],
                },
            ),
        ] {
            let parsed = Device::parse(text).unwrap();
            assert_eq!(parsed, device, "{text}");
            assert_eq!(Device::parse(&parsed.to_string()).unwrap(), device);
        }
    }

    #[test]
    fn bad_device_strings_name_their_problem() {
        for (text, problem) in [
            ("ttyUSB0", "no scheme"),
            ("can:/dev/x", "unknown scheme \"can\""),
            ("dynamixel:", "no path"),
            ("dynamixel:/dev/x?ids=1,1", "id 1 is given twice"),
            ("dynamixel:/dev/x?ids=0", "\"0\" is not an id from 1 to 252"),
            ("dynamixel:/dev/x?ids=a", "\"a\" is not an id"),
            ("dynamixel:/dev/x?baud=12345", "baud"),
            ("dynamixel:/dev/x?bitrate=1", "unknown option \"bitrate=1\""),
            (
                "canopen-slcan:/dev/x?nodes=128",
                "\"128\" is not an id from 1 to 127",
            ),
            (
                "canopen-slcan:/dev/x?bitrate=2000000",
                "not one an SLCAN adapter",
            ),
            ("udp:localhost", "no port"),
            ("canopen-socketcan:", "no interface name"),
            (
                "canopen-socketcan:can0?nodes=",
                "\"\" is not an id from 1 to 127",
            ),
            (
                "canopen-socketcan:can0?nodes=0,1",
                "\"0\" is not an id from 1 to 127",
            ),
            ("canopen-socketcan:can0?nodes=1,x", "\"x\" is not an id"),
            ("canopen-socketcan:can0?nodes=2,2", "id 2 is given twice"),
            (
                "canopen-socketcan:can0?bitrate=1000000",
                "set it with `ip link set can0 up type can bitrate N`",
            ),
            ("canopen-socketcan:can0?baud=1", "unknown option \"baud=1\""),
            (
                "canopen-socketcan:/dev/can0",
                "\"/dev/can0\" is not a network interface name",
            ),
            ("canopen-socketcan:a_very_long_can_name", "at most 15 bytes"),
        ] {
            let error = Device::parse(text).unwrap_err();
            assert!(
                error.problem.contains(problem),
                "{text}: {:?} should contain {problem:?}",
                error.problem
            );
            assert!(error.to_string().contains("dynamixel:PATH"));
        }
    }
}
