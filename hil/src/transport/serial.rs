//! The serial line through `libc`: termios raw mode at a configurable baud, exclusive open,
//! ppoll-bounded reads and writes (the ppoll wait serves the UDP reader too), and for the
//! emulator the board side, a pseudo terminal.

#![allow(unsafe_code)] // termios, ioctl, ppoll, read, write and openpty are C calls.

use std::ffi::CString;
use std::io;
use std::os::fd::{AsRawFd, FromRawFd, OwnedFd, RawFd};
use std::time::{Duration, Instant};

use super::link::{Link, LinkReader, LinkWriter, TransportError};

/// The termios speed constant of a baud rate.
pub(super) fn baud_constant(baud: u32) -> Result<libc::speed_t, &'static str> {
    Ok(match baud {
        9600 => libc::B9600,
        19200 => libc::B19200,
        38400 => libc::B38400,
        57600 => libc::B57600,
        115200 => libc::B115200,
        230400 => libc::B230400,
        460800 => libc::B460800,
        500000 => libc::B500000,
        576000 => libc::B576000,
        921600 => libc::B921600,
        1000000 => libc::B1000000,
        1152000 => libc::B1152000,
        1500000 => libc::B1500000,
        2000000 => libc::B2000000,
        2500000 => libc::B2500000,
        3000000 => libc::B3000000,
        3500000 => libc::B3500000,
        4000000 => libc::B4000000,
        _ => return Err("baud must be a standard rate from 9600 to 4000000"),
    })
}

fn last_error(operation: &'static str) -> TransportError {
    TransportError::io(operation, io::Error::last_os_error())
}

/// Puts a terminal into raw mode (8N1, no echo, no line discipline, no flow control, reads
/// return what is there) at `baud`, and discards whatever waits in its queues.
fn make_raw(fd: RawFd, baud: libc::speed_t) -> Result<(), TransportError> {
    // SAFETY: termios is plain data; tcgetattr fills it for a valid descriptor, and every call
    // below only reads or writes that struct or acts on `fd`, which the caller keeps open.
    unsafe {
        let mut settings: libc::termios = std::mem::zeroed();
        if libc::tcgetattr(fd, &mut settings) != 0 {
            return Err(last_error("tcgetattr"));
        }
        libc::cfmakeraw(&mut settings);
        settings.c_cflag |= libc::CLOCAL | libc::CREAD;
        settings.c_cflag &= !(libc::CRTSCTS | libc::CSTOPB);
        settings.c_cc[libc::VMIN] = 0;
        settings.c_cc[libc::VTIME] = 0;
        if libc::cfsetispeed(&mut settings, baud) != 0
            || libc::cfsetospeed(&mut settings, baud) != 0
        {
            return Err(last_error("cfsetspeed"));
        }
        if libc::tcsetattr(fd, libc::TCSANOW, &settings) != 0 {
            return Err(last_error("tcsetattr"));
        }
        if libc::tcflush(fd, libc::TCIOFLUSH) != 0 {
            return Err(last_error("tcflush"));
        }
    }
    Ok(())
}

/// `text` (a path or a name) as a C string for `operation`; a NUL byte in it is refused.
pub(super) fn c_string(text: &str, operation: &'static str) -> Result<CString, TransportError> {
    CString::new(text).map_err(|_| TransportError::Io {
        operation,
        source: io::Error::new(io::ErrorKind::InvalidInput, "it contains a NUL byte"),
    })
}

/// Opens a serial device: non-blocking, raw, exclusive (TIOCEXCL: further opens fail with
/// EBUSY, except for CAP_SYS_ADMIN), at `baud`.
pub fn open_serial(path: &str, baud: u32, write_timeout: Duration) -> Result<Link, TransportError> {
    let speed = baud_constant(baud).map_err(|problem| TransportError::Io {
        operation: "serial open",
        source: io::Error::new(io::ErrorKind::InvalidInput, problem),
    })?;
    let c_path = c_string(path, "serial open")?;
    // SAFETY: `c_path` is a valid NUL-terminated string for the duration of the call.
    let raw = unsafe {
        libc::open(
            c_path.as_ptr(),
            libc::O_RDWR | libc::O_NOCTTY | libc::O_NONBLOCK | libc::O_CLOEXEC,
        )
    };
    if raw < 0 {
        return Err(last_error("serial open"));
    }
    // SAFETY: `raw` is a descriptor just returned by open and owned by nobody else.
    let fd = unsafe { OwnedFd::from_raw_fd(raw) };
    // SAFETY: TIOCEXCL takes no argument and acts on the open terminal `fd`.
    if unsafe { libc::ioctl(fd.as_raw_fd(), libc::TIOCEXCL) } != 0 {
        return Err(last_error("ioctl(TIOCEXCL)"));
    }
    make_raw(fd.as_raw_fd(), speed)?;
    fd_link(
        fd,
        None,
        write_timeout,
        format!("serial:{path}?baud={baud}"),
        None,
    )
}

/// Whether a terminal is in exclusive mode (TIOCGEXCL).
pub fn is_exclusive(fd: RawFd) -> io::Result<bool> {
    let mut exclusive: libc::c_int = 0;
    // SAFETY: TIOCGEXCL writes one int through the pointer, which is valid for the call.
    if unsafe { libc::ioctl(fd, libc::TIOCGEXCL, &mut exclusive) } != 0 {
        return Err(io::Error::last_os_error());
    }
    Ok(exclusive != 0)
}

/// The link on `fd`; `record_length` splits each written frame into records of that many bytes,
/// one system call each (a CAN_RAW socket's), None writes it as one stream.
pub(super) fn fd_link(
    fd: OwnedFd,
    companion: Option<OwnedFd>,
    write_timeout: Duration,
    description: String,
    record_length: Option<usize>,
) -> Result<Link, TransportError> {
    let writer = fd
        .try_clone()
        .map_err(|source| TransportError::io("dup", source))?;
    Ok(Link {
        reader: Box::new(FdReader {
            fd,
            _companion: companion,
        }),
        writer: Box::new(FdWriter {
            fd: writer,
            timeout: write_timeout,
            record_length,
        }),
        description,
        sender: None,
    })
}

/// Waits until `fd` is ready for `events` or `timeout` passes; Ok(false) on timeout.
pub(super) fn wait_ready(
    fd: RawFd,
    events: libc::c_short,
    timeout: Duration,
) -> Result<bool, TransportError> {
    let mut poll = libc::pollfd {
        fd,
        events,
        revents: 0,
    };
    let limit = libc::timespec {
        tv_sec: timeout.as_secs().min(i32::MAX as u64) as libc::time_t,
        tv_nsec: libc::c_long::from(timeout.subsec_nanos() as i32),
    };
    loop {
        // SAFETY: one valid pollfd, a valid timespec and no signal mask.
        let ready = unsafe { libc::ppoll(&mut poll, 1, &limit, std::ptr::null()) };
        if ready >= 0 {
            return Ok(ready > 0);
        }
        let error = io::Error::last_os_error();
        if error.kind() != io::ErrorKind::Interrupted {
            return Err(TransportError::io("ppoll", error));
        }
    }
}

/// Reads a terminal (or a pseudo terminal's master); `_companion` keeps another descriptor
/// (the emulator's own slave end) open for as long as the reader lives.
struct FdReader {
    fd: OwnedFd,
    _companion: Option<OwnedFd>,
}

impl LinkReader for FdReader {
    fn read_some(&mut self, buffer: &mut [u8], timeout: Duration) -> Result<usize, TransportError> {
        if !wait_ready(self.fd.as_raw_fd(), libc::POLLIN, timeout)? {
            return Ok(0);
        }
        // SAFETY: `buffer` is valid for writes of its length.
        let count = unsafe {
            libc::read(
                self.fd.as_raw_fd(),
                buffer.as_mut_ptr().cast(),
                buffer.len(),
            )
        };
        match count {
            0 => Err(TransportError::Closed("end of file")),
            count if count > 0 => Ok(count as usize),
            _ => {
                let error = io::Error::last_os_error();
                match (error.kind(), error.raw_os_error()) {
                    (io::ErrorKind::WouldBlock | io::ErrorKind::Interrupted, _) => Ok(0),
                    (_, Some(libc::EIO)) => Err(TransportError::Closed("hang-up")),
                    _ => Err(TransportError::io("read", error)),
                }
            }
        }
    }
}

struct FdWriter {
    fd: OwnedFd,
    timeout: Duration,
    record_length: Option<usize>,
}

impl LinkWriter for FdWriter {
    fn write_frame(&mut self, frame: &[u8]) -> Result<(), TransportError> {
        let deadline = Instant::now() + self.timeout;
        let unit = self.record_length.unwrap_or(frame.len()).max(1);
        frame
            .chunks(unit)
            .try_for_each(|record| self.write_all(record, deadline))
    }
}

impl FdWriter {
    /// Writes `frame` whole before `deadline`.
    fn write_all(&mut self, frame: &[u8], deadline: Instant) -> Result<(), TransportError> {
        let mut written = 0;
        while written < frame.len() {
            let rest = &frame[written..];
            // SAFETY: `rest` is valid for reads of its length.
            let count =
                unsafe { libc::write(self.fd.as_raw_fd(), rest.as_ptr().cast(), rest.len()) };
            if count >= 0 {
                written += count as usize;
                continue;
            }
            let error = io::Error::last_os_error();
            match (error.kind(), error.raw_os_error()) {
                (io::ErrorKind::Interrupted, _) => {}
                // ENOBUFS: a CAN interface's transmit queue is full; it drains at the bus's pace.
                (io::ErrorKind::WouldBlock, _) | (_, Some(libc::ENOBUFS)) => {
                    let left = deadline.saturating_duration_since(Instant::now());
                    if left.is_zero() || !wait_ready(self.fd.as_raw_fd(), libc::POLLOUT, left)? {
                        return Err(TransportError::WriteTimeout(self.timeout));
                    }
                }
                (_, Some(libc::EIO)) => return Err(TransportError::Closed("hang-up")),
                _ => return Err(TransportError::io("write", error)),
            }
        }
        Ok(())
    }
}

/// The board side of a serial line: a new pseudo terminal in raw mode. Returns the link on the
/// master and the path of the slave for the host to open.
pub fn open_pseudo_terminal(write_timeout: Duration) -> Result<(Link, String), TransportError> {
    let mut master: libc::c_int = -1;
    let mut slave: libc::c_int = -1;
    // SAFETY: openpty writes two descriptors; name, termios and winsize may be null.
    let result = unsafe {
        libc::openpty(
            &mut master,
            &mut slave,
            std::ptr::null_mut(),
            std::ptr::null(),
            std::ptr::null(),
        )
    };
    if result != 0 {
        return Err(last_error("openpty"));
    }
    // SAFETY: both descriptors were just returned by openpty and are owned by nobody else.
    let (master, slave) = unsafe { (OwnedFd::from_raw_fd(master), OwnedFd::from_raw_fd(slave)) };
    for fd in [&master, &slave] {
        // SAFETY: F_GETFL/F_SETFL on a valid descriptor with integer flags.
        unsafe {
            let flags = libc::fcntl(fd.as_raw_fd(), libc::F_GETFL);
            libc::fcntl(fd.as_raw_fd(), libc::F_SETFL, flags | libc::O_NONBLOCK);
            libc::fcntl(fd.as_raw_fd(), libc::F_SETFD, libc::FD_CLOEXEC);
        }
    }
    make_raw(slave.as_raw_fd(), libc::B1000000)?;
    let mut name = [0 as libc::c_char; 128];
    // SAFETY: `name` is valid for writes of its length; ttyname_r NUL-terminates on success.
    if unsafe { libc::ttyname_r(slave.as_raw_fd(), name.as_mut_ptr(), name.len()) } != 0 {
        return Err(last_error("ttyname_r"));
    }
    // SAFETY: ttyname_r succeeded, so `name` holds a NUL-terminated string.
    let path = unsafe { std::ffi::CStr::from_ptr(name.as_ptr()) }
        .to_string_lossy()
        .into_owned();
    let link = fd_link(
        master,
        Some(slave),
        write_timeout,
        format!("pty:{path}"),
        None,
    )?;
    Ok((link, path))
}
