//! Hardware-in-the-loop layer of the soft-fingertip two-finger hand (Kim, Sec. 4.2, Fig. 12):
//! the board protocol ([`protocol`], specified in docs/hil-protocol.md), serial and UDP links
//! ([`transport`]), the calibration ([`calibration`]), the driver ([`driver`]), the fail-safe
//! primitives ([`failsafe`]), telemetry ([`telemetry`]), the hand emulator ([`emulator`],
//! binary `softfinger-hand-emulator`), and what a host session of the HIL unit is made of: the
//! object estimate ([`estimate`], without pads through the [`observer`]), the real-time pacing ([`pacing`]) and the session with its
//! process-exit stop ([`session`]).
//!
//! Unsafe code is confined to the `libc` calls of [`transport`] (termios, openpty, ppoll) and
//! [`realtime`] (clock_nanosleep, sched_setscheduler, mlockall) and the flock of [`lock`]. The
//! links and the real-time primitives are Linux's; elsewhere they refuse with the reason
//! (docs/release.md, What runs where).
//!
//! A board is named by a device string, the HIL unit's `device` parameter:
//!
//! ```
//! use softfinger_hil::transport::{Device, DEFAULT_BAUD};
//!
//! let board = Device::parse("serial:/dev/ttyACM0").expect("a serial line");
//! assert_eq!(board, Device::Serial { path: "/dev/ttyACM0".into(), baud: DEFAULT_BAUD });
//! let board = Device::parse("udp:127.0.0.1:7000").expect("a UDP board");
//! assert_eq!(board.to_string(), "udp:127.0.0.1:7000");
//! let error = Device::parse("tcp:127.0.0.1:7000").unwrap_err();
//! assert!(error.to_string().contains("tcp:127.0.0.1:7000"), "{error}");
//! ```

pub mod calibration;
pub mod canopen;
pub mod connect;
pub mod driver;
pub mod dynamixel;
pub mod emulator;
pub mod estimate;
pub mod failsafe;
pub mod lock;
pub mod observer;
pub mod pacing;
pub mod protocol;
pub mod realtime;
pub mod session;
pub mod sync;
pub mod telemetry;
pub mod transport;

pub use calibration::Calibration;
pub use connect::connect;
pub use driver::{
    BoardDriver, DriverConfig, DriverError, HandDriver, HandReading, HostEvent, SafeStopReason,
};
pub use failsafe::{FailSafeHand, FailSafePolicy, Fault, FaultCause, Watchdog};
pub use transport::Device;
