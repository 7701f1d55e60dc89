//! A SocketCAN interface as a link, through `libc`: a non-blocking CAN_RAW socket bound to the
//! interface, with a filter that passes only standard data frames (CANopen's predefined
//! connection set), read through the serial line's ppoll-bounded reader and written one
//! 16-byte `struct can_frame` record per system call.

#![allow(unsafe_code)] // socket, if_nametoindex, setsockopt and bind are C calls.

use std::io;
use std::os::fd::{AsRawFd, FromRawFd, OwnedFd};
use std::time::Duration;

use super::link::{Link, TransportError};
use super::serial::{c_string, fd_link};

/// The error of a failed socket(PF_CAN): the kernel's missing CAN support named as such.
pub(super) fn socket_error(source: io::Error) -> TransportError {
    match source.raw_os_error() {
        Some(libc::EAFNOSUPPORT | libc::EPROTONOSUPPORT) => TransportError::NoCanSupport(source),
        _ => TransportError::io("socket(PF_CAN)", source),
    }
}

/// The error of a failed look-up or bind of `interface`: an unknown name named as such.
pub(super) fn interface_error(
    interface: &str,
    operation: &'static str,
    source: io::Error,
) -> TransportError {
    match source.raw_os_error() {
        Some(libc::ENODEV | libc::ENXIO) => TransportError::NoInterface {
            interface: interface.to_owned(),
            source,
        },
        _ => TransportError::io(operation, source),
    }
}

/// Opens a CAN_RAW socket on `interface` (its bitrate is set with `ip link`); `write_timeout`
/// bounds every write, a full transmit queue included.
pub fn open_socketcan(interface: &str, write_timeout: Duration) -> Result<Link, TransportError> {
    let name = c_string(interface, "socketcan open")?;
    // SAFETY: socket takes three integers and returns a new descriptor or -1.
    let raw = unsafe {
        libc::socket(
            libc::PF_CAN,
            libc::SOCK_RAW | libc::SOCK_NONBLOCK | libc::SOCK_CLOEXEC,
            libc::CAN_RAW,
        )
    };
    if raw < 0 {
        return Err(socket_error(io::Error::last_os_error()));
    }
    // SAFETY: `raw` is a descriptor just returned by socket and owned by nobody else.
    let fd = unsafe { OwnedFd::from_raw_fd(raw) };
    // SAFETY: `name` is a valid NUL-terminated string for the duration of the call.
    let index = unsafe { libc::if_nametoindex(name.as_ptr()) };
    if index == 0 {
        return Err(interface_error(
            interface,
            "if_nametoindex",
            io::Error::last_os_error(),
        ));
    }
    // Only standard data frames: the extended and remote flags must be clear.
    let filter = libc::can_filter {
        can_id: 0,
        can_mask: libc::CAN_EFF_FLAG | libc::CAN_RTR_FLAG,
    };
    // SAFETY: the option value points to one can_filter, valid for the call, of the length given.
    let filtered = unsafe {
        libc::setsockopt(
            fd.as_raw_fd(),
            libc::SOL_CAN_RAW,
            libc::CAN_RAW_FILTER,
            (&filter as *const libc::can_filter).cast(),
            std::mem::size_of::<libc::can_filter>() as libc::socklen_t,
        )
    };
    if filtered != 0 {
        return Err(TransportError::io(
            "setsockopt(CAN_RAW_FILTER)",
            io::Error::last_os_error(),
        ));
    }
    // SAFETY: sockaddr_can is plain data, for which all zeroes is a valid value.
    let mut address: libc::sockaddr_can = unsafe { std::mem::zeroed() };
    address.can_family = libc::AF_CAN as libc::sa_family_t;
    address.can_ifindex = index as libc::c_int;
    // SAFETY: the address points to one sockaddr_can, valid for the call, of the length given.
    let bound = unsafe {
        libc::bind(
            fd.as_raw_fd(),
            (&address as *const libc::sockaddr_can).cast(),
            std::mem::size_of::<libc::sockaddr_can>() as libc::socklen_t,
        )
    };
    if bound != 0 {
        return Err(interface_error(
            interface,
            "bind",
            io::Error::last_os_error(),
        ));
    }
    fd_link(
        fd,
        None,
        write_timeout,
        format!("socketcan:{interface}"),
        Some(libc::CAN_MTU),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_kernel_without_can_and_an_unknown_interface_are_named() {
        let error = socket_error(io::Error::from_raw_os_error(libc::EAFNOSUPPORT)).to_string();
        assert!(
            error.contains("the kernel has no CAN support (PF_CAN")
                && error.contains("load the can and can_raw modules"),
            "{error}"
        );
        let error =
            interface_error("can7", "bind", io::Error::from_raw_os_error(libc::ENODEV)).to_string();
        assert!(
            error.contains("no CAN interface \"can7\"") && error.contains("ip link set can7 up"),
            "{error}"
        );
        let error = socket_error(io::Error::from_raw_os_error(libc::EMFILE)).to_string();
        assert!(error.starts_with("socket(PF_CAN) failed"), "{error}");
    }

    #[test]
    fn opening_a_socket_here_fails_with_a_named_error_or_succeeds() {
        // This machine's kernel has no PF_CAN; one that has it has no interface of this name.
        match open_socketcan("nosuchcan0", Duration::from_millis(10)) {
            Err(TransportError::NoCanSupport(_) | TransportError::NoInterface { .. }) => {}
            Err(other) => panic!("unexpected error: {other}"),
            Ok(_) => panic!("an interface named nosuchcan0 exists"),
        }
    }
}
