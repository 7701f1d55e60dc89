//! CANopen CiA 402 drives behind an SLCAN adapter (a USB-CAN adapter speaking the Lawicel ASCII
//! protocol) or on a SocketCAN interface, the third and fourth backends of the drive layer
//! (docs/hil-drives.md): the CAN frames and COB-IDs ([`frame`]), the piece in which the two
//! links differ (`port::CanWire`), the SLCAN codec ([`slcan`]), SocketCAN's record codec
//! ([`socketcan`]), expedited SDO ([`sdo`]), the CiA 402 and
//! NMT state machines ([`state`]), the emulated drive's object dictionary ([`dictionary`]) and the
//! emulated drive itself ([`drive`]), and the bus time a period takes ([`budget`]).

pub mod budget;
pub mod dictionary;
pub mod drive;
mod driver;
pub mod emulator;
pub mod frame;
pub mod port;
pub mod sdo;
pub mod slcan;
pub mod socketcan;
mod startup;
pub mod state;

pub use driver::{CanDriver, CanopenDriver, SocketcanDriver};
