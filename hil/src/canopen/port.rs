//! The host's side of the CAN link, generic over its [`CanWire`], the one piece in which the
//! CANopen backend's links differ (how a [`CanFrame`] goes onto the link and comes off it:
//! SLCAN's ASCII lines on a serial port, or SocketCAN's 16-byte records on a CAN_RAW socket,
//! and how the channel is opened and closed; the start-up and the driver are generic over it
//! too): frames out (several in one write), expedited SDO transfers with their answers, every
//! receive through the drive layer's one receive loop ([`receive_until`]), and the safe-stop
//! line the watchdog thread writes on; for SLCAN also the adapter's commands (its [`CanWire`]
//! implementation).

use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use super::frame::{CanFrame, Service, SDO_REQUEST_BASE};
use super::sdo::{abort_meaning, Address, SdoRequest, SdoResponse, SdoValue};
use super::slcan::{self, bitrate_digit, SlcanDeframer, SlcanLine};
use super::state::{CONTROL_DISABLE_VOLTAGE, CONTROL_QUICK_STOP};
use crate::driver::receive::{receive_until, Verdict};
use crate::driver::{DriverError, SafeStopReason, StopLine};
use crate::sync::lock;
use crate::transport::{Deframe, Device, FrameReceiver, LinkWriter, Received};

/// Longest encoding of one frame on any wire (bytes): SLCAN's `tIIIL` + 16 digits + `\r`.
pub const MAX_ENCODED_LENGTH: usize = super::slcan::MAX_ENCODED_LENGTH;

/// What one unit received from the link is to the CANopen layer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Incoming {
    /// A standard data frame from the bus.
    Frame(CanFrame),
    /// The adapter refused a command or a frame (SLCAN's `\a`).
    Refused,
    /// Something of the link's own that is no frame (an adapter's acknowledgement).
    Skip,
    /// A unit that could not be decoded, named.
    Malformed(&'static str),
}

/// How CAN frames go onto and come off one kind of link; the link's deframer.
pub trait CanWire: Deframe + Default + Send + Sized + 'static {
    /// What the link is, for messages ("the SLCAN adapter").
    const KIND: &'static str;

    /// Whether `device` is a link of this wire (`Device::open` opens it).
    fn speaks(device: &Device) -> bool;

    /// Writes `frame`'s encoding at the start of `buffer` (at least [`MAX_ENCODED_LENGTH`]
    /// bytes); returns its length (bytes).
    fn encode(frame: &CanFrame, buffer: &mut [u8]) -> usize;

    /// What a received unit is.
    fn classify(received: Received<Self>) -> Incoming;

    /// Readies the CAN channel at `bitrate` (bit/s) before the start-up's first frame; by
    /// default nothing (a SocketCAN interface's bitrate is set with `ip link`, and a down
    /// interface fails the first write, naming it).
    fn open_channel(
        _port: &mut Port<Self>,
        _bitrate: u32,
        _timeout: Duration,
    ) -> Result<(), DriverError> {
        Ok(())
    }

    /// Closes the channel when the driver is dropped, best effort; by default nothing.
    fn close_channel(_port: &mut Port<Self>) {}
}

/// Most frames sent in one write (one period: an RPDO per node, SYNC, the host's heartbeat).
pub const MAX_FRAMES_PER_WRITE: usize = 16;

/// The writer, shared by the control thread and the watchdog's stop line.
pub type SharedWriter = Arc<Mutex<Box<dyn LinkWriter>>>;

/// Writes `frames` encoded by the wire `W` in one write; returns when it was written.
pub fn write_frames<W: CanWire>(
    writer: &SharedWriter,
    device: &str,
    frames: &[CanFrame],
) -> Result<Instant, DriverError> {
    let mut buffer = [0u8; MAX_FRAMES_PER_WRITE * MAX_ENCODED_LENGTH];
    let mut length = 0;
    for frame in frames.iter().take(MAX_FRAMES_PER_WRITE) {
        length += W::encode(frame, &mut buffer[length..]);
    }
    write_bytes(writer, device, &buffer[..length])
}

fn write_bytes(writer: &SharedWriter, device: &str, bytes: &[u8]) -> Result<Instant, DriverError> {
    lock(writer)
        .write_frame(bytes)
        .map_err(|source| DriverError::Transport {
            device: device.to_owned(),
            source,
        })?;
    Ok(Instant::now())
}

/// An SDO download of `value` (`length` bytes) to `address` of `node`.
pub fn sdo_write_frame(node: u8, address: Address, value: u32, length: usize) -> CanFrame {
    let value = SdoValue::new(value, length).unwrap_or_else(|| unreachable!("length {length}"));
    sdo_frame(node, SdoRequest::Download(address, value))
}

fn sdo_frame(node: u8, request: SdoRequest) -> CanFrame {
    CanFrame::new(SDO_REQUEST_BASE + u16::from(node), &request.encode())
        .unwrap_or_else(|| unreachable!("node {node} is at most 127"))
}

/// The host's end of the link: the receiver of its frames and the shared writer.
pub struct Port<W: CanWire> {
    /// The link's frames, as the wire decodes them.
    pub receiver: FrameReceiver<W>,
    /// The writer, shared with the stop line.
    pub writer: SharedWriter,
    /// The device string, for messages.
    pub device: String,
}

impl Port<SlcanDeframer> {
    /// Sends an adapter command (`C`, `S8`, `O`) and waits for its answer: Ok(true) for done,
    /// Ok(false) for refused; a startup error when nothing answers within `timeout`.
    pub fn command(&mut self, command: &[u8], timeout: Duration) -> Result<bool, DriverError> {
        let mut line = [0u8; 8];
        line[..command.len()].copy_from_slice(command);
        line[command.len()] = slcan::CARRIAGE_RETURN;
        write_bytes(&self.writer, &self.device, &line[..=command.len()])?;
        let answer = receive_until(
            &mut self.receiver,
            Instant::now() + timeout,
            &self.device,
            |_, line| match line {
                Ok(SlcanLine::Done) => Verdict::Accept(true),
                Ok(SlcanLine::Refused) => Verdict::Accept(false),
                // Frames from the bus before the channel closed; garbage of an earlier session.
                _ => Verdict::Skip,
            },
        )?;
        answer.ok_or_else(|| DriverError::Startup {
            device: self.device.clone(),
            problem: format!(
                "no SLCAN adapter answered {:?} within {timeout:?}: is this the port of a USB-CAN \
                 adapter that speaks SLCAN (CANable, USBtin, CANUSB)?",
                String::from_utf8_lossy(command)
            ),
        })
    }
}

impl CanWire for SlcanDeframer {
    const KIND: &'static str = "the SLCAN adapter";

    fn speaks(device: &Device) -> bool {
        matches!(device, Device::CanopenSlcan { .. })
    }

    fn encode(frame: &CanFrame, buffer: &mut [u8]) -> usize {
        let mut line = [0; slcan::MAX_ENCODED_LENGTH];
        let length = slcan::encode_frame(frame, &mut line);
        buffer[..length].copy_from_slice(&line[..length]);
        length
    }

    fn classify(received: Received<Self>) -> Incoming {
        match received {
            Ok(SlcanLine::Frame(frame)) => Incoming::Frame(frame),
            Ok(SlcanLine::Refused) => Incoming::Refused,
            Ok(_) => Incoming::Skip,
            Err(error) => Incoming::Malformed(error.describe()),
        }
    }

    /// `C` (its answer either way: the channel may be closed already), `Sn`, `O`.
    fn open_channel(
        port: &mut Port<Self>,
        bitrate: u32,
        timeout: Duration,
    ) -> Result<(), DriverError> {
        let failed = |port: &Port<Self>, problem: String| DriverError::Startup {
            device: port.device.clone(),
            problem,
        };
        let digit = bitrate_digit(bitrate).ok_or_else(|| {
            failed(
                port,
                format!("bitrate {bitrate} bit/s is not an SLCAN bitrate"),
            )
        })?;
        port.command(b"C", timeout)?;
        if !port.command(&[b'S', digit], timeout)? {
            return Err(failed(
                port,
                format!(
                    "the adapter refused the bitrate {bitrate} bit/s (S{})",
                    digit as char
                ),
            ));
        }
        if !port.command(b"O", timeout)? {
            return Err(failed(
                port,
                "the adapter refused to open the CAN channel (O)".into(),
            ));
        }
        Ok(())
    }

    /// `C`: the drives' heartbeat consumers then stop them if nothing else did.
    fn close_channel(port: &mut Port<Self>) {
        let _ = port.command(b"C", Duration::from_millis(10));
    }
}

impl<W: CanWire> Port<W> {
    /// Sends `frames` in one write; returns when it was written.
    pub fn send(&self, frames: &[CanFrame]) -> Result<Instant, DriverError> {
        write_frames::<W>(&self.writer, &self.device, frames)
    }

    /// Sends `frames` and waits until `judge` accepts a frame from the bus or `timeout` ends
    /// (Ok(None)); adapter acknowledgements and malformed units are skipped.
    pub fn request<T>(
        &mut self,
        frames: &[CanFrame],
        timeout: Duration,
        mut judge: impl FnMut(&CanFrame) -> Option<Result<T, DriverError>>,
    ) -> Result<Option<T>, DriverError> {
        self.send(frames)?;
        receive_until(
            &mut self.receiver,
            Instant::now() + timeout,
            &self.device,
            |_, received| match W::classify(received) {
                Incoming::Frame(frame) => match judge(&frame) {
                    Some(Ok(value)) => Verdict::Accept(value),
                    Some(Err(error)) => Verdict::Fail(error),
                    None => Verdict::Skip,
                },
                _ => Verdict::Skip,
            },
        )
    }

    /// One expedited SDO transfer with `node`: its answer, or a startup error naming the node
    /// and the entry (no answer, an abort with its meaning).
    pub fn sdo(
        &mut self,
        node: u8,
        request: SdoRequest,
        timeout: Duration,
    ) -> Result<SdoResponse, DriverError> {
        let address = match request {
            SdoRequest::Upload(address)
            | SdoRequest::Download(address, _)
            | SdoRequest::Abort(address, _)
            | SdoRequest::Unsupported(address) => address,
        };
        let device = self.device.clone();
        let failed = |problem: String| DriverError::Startup {
            device: device.clone(),
            problem: format!("node {node}, SDO {address}: {problem}"),
        };
        let answer = self.request(&[sdo_frame(node, request)], timeout, |frame| {
            (frame.service() == Service::SdoResponse(node)).then(|| {
                SdoResponse::decode(frame.data())
                    .map_err(|error| failed(error.describe().to_owned()))
            })
        })?;
        match answer {
            None => Err(failed(format!("no answer within {timeout:?}"))),
            Some(SdoResponse::Abort(_, code)) => Err(failed(format!(
                "aborted with 0x{code:08X} ({})",
                abort_meaning(code)
            ))),
            Some(response) if response.address() != address => Err(failed(format!(
                "the answer is about {}",
                response.address()
            ))),
            Some(response) => Ok(response),
        }
    }

    /// Reads `address` of `node` by SDO.
    pub fn read(
        &mut self,
        node: u8,
        address: Address,
        timeout: Duration,
    ) -> Result<u32, DriverError> {
        match self.sdo(node, SdoRequest::Upload(address), timeout)? {
            SdoResponse::Upload(_, value) => Ok(value.value()),
            other => Err(DriverError::Startup {
                device: self.device.clone(),
                problem: format!("node {node}, SDO {address}: {other:?} in answer to a read"),
            }),
        }
    }

    /// Writes `value` (`length` bytes) to `address` of `node` by SDO.
    pub fn write(
        &mut self,
        node: u8,
        address: Address,
        value: u32,
        length: usize,
        timeout: Duration,
    ) -> Result<(), DriverError> {
        let value = SdoValue::new(value, length).ok_or_else(|| DriverError::Startup {
            device: self.device.clone(),
            problem: format!("node {node}, SDO {address}: {length} bytes"),
        })?;
        self.sdo(node, SdoRequest::Download(address, value), timeout)
            .map(|_| ())
    }
}

/// The drives' safe stop, written from any thread: controlword quick stop, then disable
/// voltage, by SDO to every node (an SDO acts at once, without waiting for a SYNC, and in
/// pre-operational too); the answers are left to the control thread's next receive.
pub struct CanopenStopLine<W: CanWire> {
    /// The shared writer.
    pub writer: SharedWriter,
    /// The node ids, in finger order.
    pub nodes: Vec<u8>,
    /// The device string, for messages.
    pub device: String,
    /// The wire the frames are written in.
    pub wire: std::marker::PhantomData<fn() -> W>,
}

impl<W: CanWire> StopLine for CanopenStopLine<W> {
    fn send_stop(&self, _reason: SafeStopReason) -> Result<(), DriverError> {
        let controlword = super::dictionary::object::CONTROLWORD;
        let mut frames =
            [CanFrame::new(0, &[]).unwrap_or_else(|| unreachable!()); MAX_FRAMES_PER_WRITE];
        let mut count = 0;
        for command in [CONTROL_QUICK_STOP, CONTROL_DISABLE_VOLTAGE] {
            for &node in self.nodes.iter().take(MAX_FRAMES_PER_WRITE / 2) {
                frames[count] = sdo_write_frame(node, controlword, u32::from(command), 2);
                count += 1;
            }
        }
        write_frames::<W>(&self.writer, &self.device, &frames[..count]).map(|_| ())
    }

    fn record_failure(&self, _text: &str) {}
}
