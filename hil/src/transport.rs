//! Byte links to the board: a serial line (termios through `libc`: raw mode, configurable baud,
//! exclusive open) or UDP, and for the emulator the board side of both (a pseudo terminal or a
//! bound UDP socket). A link is split into a reader and a writer so that the watchdog thread can
//! send a safe stop while the control thread waits for a reply.
// Unsafe code allowed: termios, openpty and ppoll through `libc` on file descriptors.
#![allow(unsafe_code)]

use std::io;
use std::net::{IpAddr, Ipv4Addr, Ipv6Addr, SocketAddr, ToSocketAddrs, UdpSocket};
use std::os::fd::{AsRawFd, FromRawFd, OwnedFd, RawFd};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::protocol::{Deframer, FrameError, Message, MAX_FRAME_LENGTH};
use crate::sync::lock;

/// A link failure.
#[derive(Debug, thiserror::Error)]
pub enum TransportError {
    /// The other side closed the link.
    #[error("the link was closed by the other side ({0})")]
    Closed(&'static str),
    /// A system call on the link failed.
    #[error("{operation} failed: {source}")]
    Io {
        /// Which operation.
        operation: &'static str,
        /// The underlying error.
        source: io::Error,
    },
    /// Writing a frame did not complete within the write timeout.
    #[error("writing a frame did not complete within {0:?}")]
    WriteTimeout(Duration),
}

impl TransportError {
    fn io(operation: &'static str, source: io::Error) -> TransportError {
        match source.kind() {
            io::ErrorKind::ConnectionRefused => TransportError::Closed("connection refused"),
            _ => TransportError::Io { operation, source },
        }
    }
}

/// The receiving half of a link.
pub trait LinkReader: Send {
    /// Reads the bytes available, waiting at most `timeout` for the first; Ok(0) when none came.
    fn read_some(&mut self, buffer: &mut [u8], timeout: Duration) -> Result<usize, TransportError>;
}

/// The sending half of a link.
pub trait LinkWriter: Send {
    /// Writes one whole frame.
    fn write_frame(&mut self, frame: &[u8]) -> Result<(), TransportError>;
}

/// An open link, split.
pub struct Link {
    /// The receiving half.
    pub reader: Box<dyn LinkReader>,
    /// The sending half.
    pub writer: Box<dyn LinkWriter>,
    /// Where the link goes, for messages.
    pub description: String,
    /// The board side of UDP: who sent the latest datagram (and gets the next answer); none
    /// on links with a single peer.
    pub sender: Option<LatestSender>,
}

/// The address of the latest datagram's sender on the board side of UDP, which the writer
/// answers; shared by the link's reader and writer, read by the board for its session's host.
#[derive(Clone, Debug, Default)]
pub struct LatestSender(Arc<Mutex<Option<SocketAddr>>>);

impl LatestSender {
    /// The sender of the latest datagram, if any came.
    pub fn get(&self) -> Option<SocketAddr> {
        *lock(&self.0)
    }

    fn set(&self, address: SocketAddr) {
        *lock(&self.0) = Some(address);
    }
}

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

/// The termios speed constant of a baud rate.
fn baud_constant(baud: u32) -> Result<libc::speed_t, &'static str> {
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

/// Opens a serial device: non-blocking, raw, exclusive (TIOCEXCL: further opens fail with
/// EBUSY, except for CAP_SYS_ADMIN), at `baud`.
pub fn open_serial(path: &str, baud: u32, write_timeout: Duration) -> Result<Link, TransportError> {
    let speed = baud_constant(baud).map_err(|problem| TransportError::Io {
        operation: "serial open",
        source: io::Error::new(io::ErrorKind::InvalidInput, problem),
    })?;
    let c_path = std::ffi::CString::new(path).map_err(|_| TransportError::Io {
        operation: "serial open",
        source: io::Error::new(io::ErrorKind::InvalidInput, "path contains a NUL byte"),
    })?;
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

fn fd_link(
    fd: OwnedFd,
    companion: Option<OwnedFd>,
    write_timeout: Duration,
    description: String,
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
        }),
        description,
        sender: None,
    })
}

/// Waits until `fd` is ready for `events` or `timeout` passes; Ok(false) on timeout.
fn wait_ready(fd: RawFd, events: libc::c_short, timeout: Duration) -> Result<bool, TransportError> {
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
}

impl LinkWriter for FdWriter {
    fn write_frame(&mut self, frame: &[u8]) -> Result<(), TransportError> {
        let deadline = Instant::now() + self.timeout;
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
                (io::ErrorKind::WouldBlock, _) => {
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

/// Opens a UDP link to the board at `address` from an ephemeral port of the same family.
pub fn open_udp(address: &str) -> Result<Link, TransportError> {
    let remote = address
        .to_socket_addrs()
        .map_err(|source| TransportError::io("resolve", source))?
        .next()
        .ok_or_else(|| TransportError::Io {
            operation: "resolve",
            source: io::Error::new(io::ErrorKind::NotFound, "no address"),
        })?;
    let unspecified = if remote.is_ipv4() {
        IpAddr::V4(Ipv4Addr::UNSPECIFIED)
    } else {
        IpAddr::V6(Ipv6Addr::UNSPECIFIED)
    };
    let local = SocketAddr::new(unspecified, 0);
    let socket = UdpSocket::bind(local).map_err(|source| TransportError::io("bind", source))?;
    socket
        .connect(remote)
        .map_err(|source| TransportError::io("connect", source))?;
    udp_link(socket, Side::Host, format!("udp:{remote}"))
}

/// The board side of UDP: bound at `address`, it answers the sender of the latest datagram
/// (the board decides whom it serves: docs/hil-protocol.md, Session).
pub fn bind_udp_board(address: &str) -> Result<(Link, SocketAddr), TransportError> {
    let socket = UdpSocket::bind(address).map_err(|source| TransportError::io("bind", source))?;
    let local = socket
        .local_addr()
        .map_err(|source| TransportError::io("local_addr", source))?;
    Ok((
        udp_link(socket, Side::Board, format!("udp:{local}"))?,
        local,
    ))
}

/// Which end of a UDP link a socket is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Side {
    /// Connected to the board: a refused port (ICMP port unreachable) means the board is gone.
    Host,
    /// Connects to the first host that sends; a refused port only loses that datagram (the
    /// host may have closed its socket before a late answer), as any UDP loss would.
    Board,
}

fn udp_link(socket: UdpSocket, side: Side, description: String) -> Result<Link, TransportError> {
    socket
        .set_nonblocking(true)
        .map_err(|source| TransportError::io("set_nonblocking", source))?;
    let writer = socket
        .try_clone()
        .map_err(|source| TransportError::io("dup", source))?;
    let sender = (side == Side::Board).then(LatestSender::default);
    Ok(Link {
        reader: Box::new(UdpReader {
            socket,
            side,
            sender: sender.clone(),
        }),
        writer: Box::new(UdpWriter {
            socket: writer,
            side,
            sender: sender.clone(),
        }),
        description,
        sender,
    })
}

/// Whether an error only means that the peer's port was closed.
fn refused(error: &io::Error) -> bool {
    error.kind() == io::ErrorKind::ConnectionRefused
}

/// One datagram carries one frame with its delimiter.
struct UdpReader {
    socket: UdpSocket,
    side: Side,
    /// The board side records each datagram's sender; the host's socket is connected.
    sender: Option<LatestSender>,
}

impl LinkReader for UdpReader {
    fn read_some(&mut self, buffer: &mut [u8], timeout: Duration) -> Result<usize, TransportError> {
        // ppoll waits to the nanosecond (SO_RCVTIMEO rounds up to the kernel's tick, several
        // ms past a reply deadline); the socket is non-blocking, so the read never waits.
        if !wait_ready(self.socket.as_raw_fd(), libc::POLLIN, timeout)? {
            return Ok(0);
        }
        let received = match &self.sender {
            None => self.socket.recv(buffer),
            Some(sender) => self.socket.recv_from(buffer).map(|(count, peer)| {
                sender.set(peer);
                count
            }),
        };
        match received {
            Ok(count) => Ok(count),
            Err(error) if self.side == Side::Board && refused(&error) => Ok(0),
            Err(error)
                if matches!(
                    error.kind(),
                    io::ErrorKind::WouldBlock | io::ErrorKind::Interrupted
                ) =>
            {
                Ok(0)
            }
            Err(error) => Err(TransportError::io("recv", error)),
        }
    }
}

struct UdpWriter {
    socket: UdpSocket,
    side: Side,
    sender: Option<LatestSender>,
}

impl LinkWriter for UdpWriter {
    fn write_frame(&mut self, frame: &[u8]) -> Result<(), TransportError> {
        let sent = match &self.sender {
            None => self.socket.send(frame),
            Some(sender) => match sender.get() {
                Some(peer) => self.socket.send_to(frame, peer),
                // Nobody has sent anything yet: nobody to answer.
                None => Ok(0),
            },
        };
        match sent {
            Ok(_) => Ok(()),
            Err(error) if self.side == Side::Board && refused(&error) => Ok(()),
            Err(error) => Err(TransportError::io("send", error)),
        }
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
    let link = fd_link(master, Some(slave), write_timeout, format!("pty:{path}"))?;
    Ok((link, path))
}

/// Turns a link's byte stream into frames.
pub struct FrameReceiver {
    reader: Box<dyn LinkReader>,
    chunk: [u8; MAX_FRAME_LENGTH * 4],
    chunk_length: usize,
    chunk_position: usize,
    deframer: Deframer,
}

impl FrameReceiver {
    /// Receives the frames that arrive on `reader`.
    pub fn new(reader: Box<dyn LinkReader>) -> FrameReceiver {
        FrameReceiver {
            reader,
            chunk: [0; MAX_FRAME_LENGTH * 4],
            chunk_length: 0,
            chunk_position: 0,
            deframer: Deframer::default(),
        }
    }

    /// The next frame, waiting until `deadline`; Ok(None) when none completed in time.
    pub fn receive(
        &mut self,
        deadline: Instant,
    ) -> Result<Option<Result<Message, FrameError>>, TransportError> {
        loop {
            while self.chunk_position < self.chunk_length {
                let byte = self.chunk[self.chunk_position];
                self.chunk_position += 1;
                if let Some(frame) = self.deframer.push(byte) {
                    return Ok(Some(frame));
                }
            }
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Ok(None);
            }
            self.chunk_length = self.reader.read_some(&mut self.chunk, left)?;
            self.chunk_position = 0;
        }
    }
}
