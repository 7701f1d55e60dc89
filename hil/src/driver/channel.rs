//! The sending side of a session, shared by the control thread and the watchdog: the command
//! channel (one writer, one sequence counter, one telemetry file), the [`SafeStopSender`], and
//! the reasons and host events recorded with what is sent.

use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use super::error::DriverError;
use crate::protocol::{Command, FrameError, Message, MAX_FRAME_LENGTH};
use crate::sync::lock;
use crate::telemetry::{Direction, Telemetry};
use crate::transport::LinkWriter;

/// Why a safe stop is sent; its word is the note of the command's telemetry row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SafeStopReason {
    /// A fault (the fault's own telemetry row says which).
    Fault,
    /// The host watchdog saw no control period within its timeout.
    Watchdog,
    /// The unit was terminated, reset or freed, or the master ended the run.
    SessionEnd,
    /// The process is exiting (an atexit handler).
    ProcessExit,
}

impl SafeStopReason {
    /// The telemetry note of the safe-stop command.
    pub fn word(self) -> &'static str {
        match self {
            SafeStopReason::Fault => "safe_stop:fault",
            SafeStopReason::Watchdog => "safe_stop:watchdog",
            SafeStopReason::SessionEnd => "safe_stop:session_end",
            SafeStopReason::ProcessExit => "safe_stop:process_exit",
        }
    }
}

/// A telemetry row that is not a frame: what happened on the host, with its reason.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HostEvent {
    /// A fault was latched (the note has its code, cause and message; a closed link is
    /// `LinkClosed`).
    Fault,
    /// The safe stop could not be sent (the note says why).
    SafeStopFailed,
}

impl HostEvent {
    /// The telemetry `message` column of the row.
    pub fn name(self) -> &'static str {
        match self {
            HostEvent::Fault => "fault",
            HostEvent::SafeStopFailed => "safe_stop_failed",
        }
    }
}

/// The sending side shared by the control thread and the watchdog: one writer, one sequence
/// counter, one telemetry file, and whether this session's safe stop has gone out.
#[derive(Clone)]
pub(super) struct CommandChannel {
    writer: Arc<Mutex<Box<dyn LinkWriter>>>,
    sequence: Arc<AtomicU32>,
    stop_sent: Arc<AtomicBool>,
    telemetry: Option<Arc<Mutex<Telemetry>>>,
    /// The link, as its device string, for the errors.
    pub(super) device: String,
}

impl CommandChannel {
    /// A channel over `writer`, its sequence numbers from 1, no safe stop sent yet.
    pub(super) fn new(
        writer: Box<dyn LinkWriter>,
        telemetry: Option<Telemetry>,
        device: String,
    ) -> CommandChannel {
        CommandChannel {
            writer: Arc::new(Mutex::new(writer)),
            sequence: Arc::new(AtomicU32::new(1)),
            stop_sent: Arc::new(AtomicBool::new(false)),
            telemetry: telemetry.map(|telemetry| Arc::new(Mutex::new(telemetry))),
            device,
        }
    }

    /// Sends `message` as one frame and records it with `note`; returns when it was written.
    pub(super) fn send(&self, message: &Message, note: &str) -> Result<Instant, DriverError> {
        let mut frame = [0u8; MAX_FRAME_LENGTH];
        let length = message.encode_frame(&mut frame);
        let sent = {
            let mut writer = lock(&self.writer);
            writer
                .write_frame(&frame[..length])
                .map_err(|source| DriverError::Transport {
                    device: self.device.clone(),
                    source,
                })?;
            Instant::now()
        };
        self.record(sent, Direction::Sent, message, note)?;
        Ok(sent)
    }

    pub(super) fn record(
        &self,
        at: Instant,
        direction: Direction,
        message: &Message,
        note: &str,
    ) -> Result<(), DriverError> {
        match &self.telemetry {
            Some(telemetry) => lock(telemetry)
                .record(at, direction, message, note)
                .map_err(DriverError::Telemetry),
            None => Ok(()),
        }
    }

    pub(super) fn record_event(&self, event: HostEvent, text: &str) -> Result<(), DriverError> {
        match &self.telemetry {
            Some(telemetry) => lock(telemetry)
                .record_event(Instant::now(), event.name(), text)
                .map_err(DriverError::Telemetry),
            None => Ok(()),
        }
    }

    pub(super) fn record_rejected(
        &self,
        at: Instant,
        error: &FrameError,
    ) -> Result<(), DriverError> {
        match &self.telemetry {
            Some(telemetry) => lock(telemetry)
                .record_rejected(at, error)
                .map_err(DriverError::Telemetry),
            None => Ok(()),
        }
    }

    pub(super) fn next_sequence(&self) -> u32 {
        self.sequence.fetch_add(1, Ordering::Relaxed)
    }
}

/// Sends the safe-stop command; cheap to clone, usable from any thread.
#[derive(Clone)]
pub struct SafeStopSender {
    pub(super) channel: CommandChannel,
    pub(super) finger_count: usize,
}

impl SafeStopSender {
    /// Sends zero currents with ENABLE clear and STOP set, as one frame, unless this session's
    /// safe stop has already gone out (the board latches it until the next Hello; one stop per
    /// session keeps the watchdog and a fault from sending two). A failed send is recorded and
    /// may be retried.
    pub fn send(&self, reason: SafeStopReason) -> Result<(), DriverError> {
        if self.channel.stop_sent.swap(true, Ordering::AcqRel) {
            return Ok(());
        }
        let sequence = self.channel.next_sequence();
        let command = Command::safe_stop(sequence, self.finger_count)
            .map_err(|_| DriverError::TooManyFingers(self.finger_count))?;
        let result = self
            .channel
            .send(&Message::Command(command), reason.word())
            .map(|_| ());
        if let Err(error) = &result {
            self.channel.stop_sent.store(false, Ordering::Release);
            // The error itself goes to the caller; the row only keeps the file complete.
            let _ = self
                .channel
                .record_event(HostEvent::SafeStopFailed, &error.to_string());
        }
        result
    }

    /// Whether this session's safe stop has been sent.
    pub fn sent(&self) -> bool {
        self.channel.stop_sent.load(Ordering::Acquire)
    }
}
