//! Hardware-in-the-loop layer of the soft-fingertip two-finger hand (Kim, Sec. 4.2, Fig. 12):
//! the board protocol ([`protocol`], specified in docs/hil-protocol.md), serial and UDP links
//! ([`transport`]), the calibration ([`calibration`]), the driver ([`driver`]), the fail-safe
//! primitives ([`failsafe`]), telemetry ([`telemetry`]) and the hand emulator ([`emulator`],
//! binary `softfinger-hand-emulator`).
//!
//! Unsafe code is confined to the `libc` calls of [`transport`] (termios, openpty, ppoll) and
//! [`realtime`] (clock_nanosleep, sched_setscheduler, mlockall) and the flock of [`lock`].

pub mod calibration;
pub mod driver;
pub mod emulator;
pub mod failsafe;
pub mod lock;
pub mod protocol;
pub mod realtime;
pub mod telemetry;
pub mod transport;

pub use calibration::Calibration;
pub use driver::{
    BoardDriver, DriverConfig, DriverError, HandDriver, HandReading, HostEvent, SafeStopReason,
};
pub use failsafe::{FailSafeHand, FailSafePolicy, Fault, FaultCause, Watchdog};
pub use transport::Device;
