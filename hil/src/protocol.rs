//! The board protocol (docs/hil-protocol.md): five messages, byte-exact little-endian payloads,
//! a CRC-32/ISO-HDLC per frame and COBS framing with a 0x00 delimiter.
//!
//! Every decode returns a [`FrameError`] naming what is wrong; nothing here panics on bytes from
//! the wire and nothing allocates: messages and frames live in fixed-size arrays.

//!
//! The vocabulary (constants, messages, flags, errors) is in `message`, the byte encoding in
//! `codec`; both are re-exported here.

mod codec;
mod message;

pub use codec::Deframer;
pub use message::*;
