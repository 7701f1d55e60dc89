//! The driver layer: [`HandDriver`] (connect and handshake, exchange one period, safe stop) and
//! its implementation [`BoardDriver`] over any [`Link`](crate::transport::Link) (serial or UDP, see
//! [`crate::transport`]). Torques in N m go out as motor currents in A, clamped; encoder counts
//! and tactile counts come back as positions in m and forces in N, through the
//! [`Calibration`].

use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::calibration::Calibration;
use crate::lock::{HostLock, LockError};
use crate::protocol::{
    BoardInfo, BoardStatus, Command, CommandFlags, FaultFlags, FrameError, Hello, Message, State,
    MAX_FINGERS, MAX_FRAME_LENGTH, PROTOCOL_VERSION,
};
use crate::sync::lock;
use crate::telemetry::{Direction, Telemetry};
use crate::transport::{Device, FrameReceiver, LinkWriter, TransportError};

/// Timing of the driver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriverConfig {
    /// The control period the host runs at; the board must report the same.
    pub period: Duration,
    /// How long an exchange waits for its state frame.
    pub reply_timeout: Duration,
    /// How long the handshake waits for the board info.
    pub handshake_timeout: Duration,
    /// Bound on writing one frame to the link.
    pub write_timeout: Duration,
    /// Sent in the Hello: the board stops its drivers when no command arrives for this long.
    pub board_watchdog: Duration,
}

impl DriverConfig {
    /// Real-time defaults for `period`: a reply within one period, a frame written within one
    /// period, the board's watchdog at ten periods, one second for the handshake.
    pub fn for_period(period: Duration) -> DriverConfig {
        DriverConfig {
            period,
            reply_timeout: period,
            handshake_timeout: Duration::from_secs(1),
            write_timeout: period,
            board_watchdog: period * 10,
        }
    }
}

/// Why the handshake failed.
#[derive(Debug, thiserror::Error)]
pub enum HandshakeError {
    /// No board info arrived within the handshake timeout.
    #[error("no board info within {0:?}: is the board powered, and is this its device?")]
    Timeout(Duration),
    /// The board's answer is not a valid frame.
    #[error("malformed frame from the board: {0}")]
    Malformed(FrameError),
    /// The board answered with another message than its board info.
    #[error("the board sent a {0} frame where its board info was expected")]
    UnexpectedMessage(&'static str),
    #[error(
        "the board is in session {active:08x} with another host, whose last frame came {idle:?} \
         ago: one host per board; it accepts a new session once that one has ended (safe stop) \
         or been silent for its watchdog timeout"
    )]
    /// The board is in another host's session.
    SessionRefused {
        /// The other host's session id.
        active: u32,
        /// How long ago the other host's last frame came.
        idle: Duration,
    },
    /// The board speaks another protocol version.
    #[error("the board speaks protocol version {board}, this host speaks version {host}")]
    ProtocolVersion {
        /// The board's version.
        board: u16,
        /// This host's version.
        host: u16,
    },
    /// The board has another number of fingers than the calibration.
    #[error("the board has {board} fingers, the calibration {calibration}")]
    FingerCount {
        /// The board's finger count.
        board: usize,
        /// The calibration's finger count.
        calibration: usize,
    },
    /// The board reports another value of a quantity than the host expects.
    #[error("the board reports {quantity} = {board}, the host expects {host}")]
    Mismatch {
        /// Which quantity.
        quantity: &'static str,
        /// The board's value, as text.
        board: String,
        /// The host's value, as text.
        host: String,
    },
}

/// A driver failure; every variant names its cause.
#[derive(Debug, thiserror::Error)]
pub enum DriverError {
    /// The link failed.
    #[error("{device}: {source}")]
    Transport {
        /// The link, as its device string.
        device: String,
        /// The underlying error.
        source: TransportError,
    },
    /// The handshake failed.
    #[error("handshake with {device} failed: {problem}")]
    Handshake {
        /// The link, as its device string.
        device: String,
        /// What went wrong.
        problem: HandshakeError,
    },
    /// No state frame came within the reply timeout.
    #[error("no state frame for command {sequence} within {waited:?}")]
    Timeout {
        /// The command's sequence number.
        sequence: u32,
        /// How long the driver waited.
        waited: Duration,
    },
    /// The answer was not a valid frame.
    #[error("invalid frame in answer to command {sequence}: {error}")]
    InvalidFrame {
        /// The command's sequence number.
        sequence: u32,
        /// What is wrong with the frame.
        error: FrameError,
    },
    /// Another message than a state frame came in answer.
    #[error("a {message} frame arrived in answer to command {sequence}")]
    UnexpectedMessage {
        /// The command's sequence number.
        sequence: u32,
        /// The message type that came.
        message: &'static str,
    },
    /// A call gave another number of values than the hand has fingers.
    #[error("{what}: {got} values for {expected} fingers")]
    FingerCount {
        /// Which values.
        what: &'static str,
        /// How many the hand has.
        expected: usize,
        /// How many there were.
        got: usize,
    },
    #[error(
        "the state frame for command {sequence} carries {got} fingers, the hand has {expected}"
    )]
    /// The state frame carries another number of fingers than the hand has.
    StateFingerCount {
        /// The command's sequence number.
        sequence: u32,
        /// How many the hand has.
        expected: usize,
        /// How many there were.
        got: usize,
    },
    /// More fingers than the protocol carries.
    #[error("{0} fingers: the protocol carries at most {MAX_FINGERS}")]
    TooManyFingers(usize),
    /// A torque is not finite.
    #[error("torque[{finger}] = {value} is not finite")]
    InvalidTorque {
        /// The finger (0-based).
        finger: usize,
        /// The torque (N m).
        value: f64,
    },
    /// Writing the telemetry file failed.
    #[error("telemetry write failed: {0}")]
    Telemetry(std::io::Error),
    /// The board's host lock is held or cannot be taken.
    #[error("{0}")]
    Locked(#[from] LockError),
}

/// What one finger measured, in SI units.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FingerMeasurement {
    /// Fingertip position x_i = D_i phi_i (m).
    pub position: f64,
    /// Force of the fingertip on the object along +x from the tactile pad (N).
    pub tactile_force: f64,
    /// Contact centroid on the pad, along its two axes (m).
    pub contact_centroid: [f64; 2],
    /// Whether the pad reads any force.
    pub in_contact: bool,
    /// The motor current sent this period (A).
    pub current: f64,
    /// Whether the torque asked for more than the current limit.
    pub current_clamped: bool,
}

/// The outcome of one exchange.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandReading {
    /// The command's sequence number.
    pub sequence: u32,
    /// Board clock when the readings were sampled (s).
    pub board_time: f64,
    /// The board's fault flags at the sample.
    pub fault_flags: FaultFlags,
    /// The board's status at the sample.
    pub status: BoardStatus,
    /// From writing the command to decoding its state frame.
    pub round_trip: Duration,
    finger_count: usize,
    fingers: [FingerMeasurement; MAX_FINGERS],
}

impl HandReading {
    /// The measurements, one per finger.
    pub fn fingers(&self) -> &[FingerMeasurement] {
        &self.fingers[..self.finger_count]
    }
}

/// Connect and handshake, exchange one period, safe stop: what the HIL unit needs of a hand.
pub trait HandDriver: Send {
    /// Opens `device`, shakes hands and checks the board against the calibration and config.
    fn connect(
        device: &Device,
        calibration: Calibration,
        config: DriverConfig,
        telemetry: Option<Telemetry>,
    ) -> Result<Self, DriverError>
    where
        Self: Sized;

    /// What the board reported at handshake.
    fn board(&self) -> &BoardInfo;

    /// One control period: sends joint torques tau_i (N m, one per finger) as enabled current
    /// commands and waits for the answering state frame.
    fn exchange(&mut self, torques: &[f64]) -> Result<HandReading, DriverError>;

    /// One period with the drivers off (ENABLE clear, zero currents): reads the hand without
    /// driving it, for the initial outputs.
    fn read_disabled(&mut self) -> Result<HandReading, DriverError>;

    /// Sends the safe-stop command (zero currents, drivers off, stop latched on the board),
    /// once per session: the board keeps it latched until the next Hello, so a later request
    /// sends nothing.
    fn safe_stop(&mut self, reason: SafeStopReason) -> Result<(), DriverError>;

    /// Records a host event (a fault and its reason) in the telemetry, if any.
    fn record_event(&mut self, event: HostEvent, text: &str) -> Result<(), DriverError>;

    /// A handle that sends the safe-stop command from another thread (the watchdog's).
    fn safe_stop_sender(&self) -> SafeStopSender;
}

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
struct CommandChannel {
    writer: Arc<Mutex<Box<dyn LinkWriter>>>,
    sequence: Arc<AtomicU32>,
    stop_sent: Arc<AtomicBool>,
    telemetry: Option<Arc<Mutex<Telemetry>>>,
    device: String,
}

impl CommandChannel {
    /// Sends `message` as one frame and records it with `note`; returns when it was written.
    fn send(&self, message: &Message, note: &str) -> Result<Instant, DriverError> {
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

    fn record(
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

    fn record_event(&self, event: HostEvent, text: &str) -> Result<(), DriverError> {
        match &self.telemetry {
            Some(telemetry) => lock(telemetry)
                .record_event(Instant::now(), event.name(), text)
                .map_err(DriverError::Telemetry),
            None => Ok(()),
        }
    }

    fn record_rejected(&self, at: Instant, error: &FrameError) -> Result<(), DriverError> {
        match &self.telemetry {
            Some(telemetry) => lock(telemetry)
                .record_rejected(at, error)
                .map_err(DriverError::Telemetry),
            None => Ok(()),
        }
    }

    fn next_sequence(&self) -> u32 {
        self.sequence.fetch_add(1, Ordering::Relaxed)
    }
}

/// Sends the safe-stop command; cheap to clone, usable from any thread.
#[derive(Clone)]
pub struct SafeStopSender {
    channel: CommandChannel,
    finger_count: usize,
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

/// [`HandDriver`] over a serial or UDP link.
pub struct BoardDriver {
    receiver: FrameReceiver,
    channel: CommandChannel,
    board: BoardInfo,
    calibration: Calibration,
    config: DriverConfig,
    /// Last, so dropped last: the board stays this host's until the link is closed.
    _lock: HostLock,
}

impl BoardDriver {
    fn transport_error(&self, source: TransportError) -> DriverError {
        DriverError::Transport {
            device: self.channel.device.clone(),
            source,
        }
    }

    /// The calibration in use.
    pub fn calibration(&self) -> &Calibration {
        &self.calibration
    }

    /// Sends the Hello and waits for a valid board info.
    fn handshake(
        receiver: &mut FrameReceiver,
        channel: &CommandChannel,
        calibration: &Calibration,
        config: &DriverConfig,
    ) -> Result<BoardInfo, DriverError> {
        let failed = |problem| DriverError::Handshake {
            device: channel.device.clone(),
            problem,
        };
        let watchdog_timeout_us =
            u32::try_from(config.board_watchdog.as_micros()).unwrap_or(u32::MAX);
        let session_id = new_session_id();
        channel.send(
            &Message::Hello(Hello {
                protocol_version: PROTOCOL_VERSION,
                watchdog_timeout_us,
                session_id,
            }),
            "",
        )?;
        let deadline = Instant::now() + config.handshake_timeout;
        let info = loop {
            let frame = receiver
                .receive(deadline)
                .map_err(|source| DriverError::Transport {
                    device: channel.device.clone(),
                    source,
                })?;
            let now = Instant::now();
            match frame {
                None => return Err(failed(HandshakeError::Timeout(config.handshake_timeout))),
                Some(Err(error)) => {
                    channel.record_rejected(now, &error)?;
                    return Err(failed(HandshakeError::Malformed(error)));
                }
                Some(Ok(message)) => {
                    channel.record(now, Direction::Received, &message, "")?;
                    match message {
                        // A board of another protocol version may not echo the session.
                        Message::BoardInfo(info)
                            if info.session_id == session_id
                                || info.protocol_version != PROTOCOL_VERSION =>
                        {
                            break info
                        }
                        Message::SessionRefused(refused) if refused.session_id == session_id => {
                            return Err(failed(HandshakeError::SessionRefused {
                                active: refused.active_session_id,
                                idle: Duration::from_micros(u64::from(refused.idle_us)),
                            }))
                        }
                        // Late answers to a previous session's Hello or commands: not for us.
                        Message::BoardInfo(_) | Message::SessionRefused(_) | Message::State(_) => {
                            continue
                        }
                        other => {
                            return Err(failed(HandshakeError::UnexpectedMessage(other.name())))
                        }
                    }
                }
            }
        };
        check_board(&info, calibration, config).map_err(failed)?;
        Ok(info)
    }
}

/// A session id for a new Hello: nonzero, and different for every session of every host
/// (the standard library's per-process random hash keys, the process id and a counter).
fn new_session_id() -> u32 {
    use std::hash::{BuildHasher, Hasher};
    static COUNTER: AtomicU32 = AtomicU32::new(0);
    let mut hasher = std::collections::hash_map::RandomState::new().build_hasher();
    hasher.write_u32(std::process::id());
    hasher.write_u32(COUNTER.fetch_add(1, Ordering::Relaxed));
    (hasher.finish() as u32).max(1)
}

/// The board info against this host's protocol, calibration and period.
fn check_board(
    info: &BoardInfo,
    calibration: &Calibration,
    config: &DriverConfig,
) -> Result<(), HandshakeError> {
    if info.protocol_version != PROTOCOL_VERSION {
        return Err(HandshakeError::ProtocolVersion {
            board: info.protocol_version,
            host: PROTOCOL_VERSION,
        });
    }
    if usize::from(info.finger_count) != calibration.finger_count {
        return Err(HandshakeError::FingerCount {
            board: usize::from(info.finger_count),
            calibration: calibration.finger_count,
        });
    }
    let mismatch = |quantity, board: String, host: String| HandshakeError::Mismatch {
        quantity,
        board,
        host,
    };
    if info.counts_per_revolution != calibration.counts_per_revolution {
        return Err(mismatch(
            "counts_per_revolution",
            info.counts_per_revolution.to_string(),
            calibration.counts_per_revolution.to_string(),
        ));
    }
    let period_us = config.period.as_micros();
    if u128::from(info.period_us) != period_us {
        return Err(mismatch(
            "period",
            format!("{} us", info.period_us),
            format!("{period_us} us"),
        ));
    }
    for (quantity, board, host) in [
        (
            "tactile_force_scale",
            info.tactile_force_scale,
            calibration.tactile_force_scale,
        ),
        (
            "tactile_centroid_scale",
            info.tactile_centroid_scale,
            calibration.tactile_centroid_scale,
        ),
    ] {
        // The board sends f32: equal to its precision.
        if (f64::from(board) - host).abs() > 1e-6 * host.abs() {
            return Err(mismatch(quantity, board.to_string(), host.to_string()));
        }
    }
    if !(info.current_limit.is_finite() && info.current_limit > 0.0) {
        return Err(mismatch(
            "current_limit",
            format!("{} A", info.current_limit),
            "a finite limit > 0 A".into(),
        ));
    }
    if let Some(expected) = calibration.board_id {
        if info.board_id != expected {
            return Err(mismatch(
                "board_id",
                info.board_id.to_string(),
                expected.to_string(),
            ));
        }
    }
    Ok(())
}

impl HandDriver for BoardDriver {
    fn connect(
        device: &Device,
        calibration: Calibration,
        config: DriverConfig,
        telemetry: Option<Telemetry>,
    ) -> Result<BoardDriver, DriverError> {
        let lock = HostLock::acquire(device)?;
        let link = device
            .open(config.write_timeout)
            .map_err(|source| DriverError::Transport {
                device: device.to_string(),
                source,
            })?;
        let channel = CommandChannel {
            writer: Arc::new(Mutex::new(link.writer)),
            sequence: Arc::new(AtomicU32::new(1)),
            stop_sent: Arc::new(AtomicBool::new(false)),
            telemetry: telemetry.map(|telemetry| Arc::new(Mutex::new(telemetry))),
            device: link.description,
        };
        let mut receiver = FrameReceiver::new(link.reader);
        let board = BoardDriver::handshake(&mut receiver, &channel, &calibration, &config)?;
        Ok(BoardDriver {
            _lock: lock,
            receiver,
            channel,
            board,
            calibration,
            config,
        })
    }

    fn board(&self) -> &BoardInfo {
        &self.board
    }

    fn exchange(&mut self, torques: &[f64]) -> Result<HandReading, DriverError> {
        self.exchange_with(torques, CommandFlags::ENABLE)
    }

    fn read_disabled(&mut self) -> Result<HandReading, DriverError> {
        let count = self.calibration.finger_count;
        self.exchange_with(&[0.0; MAX_FINGERS][..count], 0)
    }

    fn safe_stop(&mut self, reason: SafeStopReason) -> Result<(), DriverError> {
        self.safe_stop_sender().send(reason)
    }

    fn record_event(&mut self, event: HostEvent, text: &str) -> Result<(), DriverError> {
        self.channel.record_event(event, text)
    }

    fn safe_stop_sender(&self) -> SafeStopSender {
        SafeStopSender {
            channel: self.channel.clone(),
            finger_count: self.calibration.finger_count,
        }
    }
}

impl BoardDriver {
    /// One period with `flags` (ENABLE or none): converts the torques (N m), sends the command
    /// and waits for its state frame.
    fn exchange_with(&mut self, torques: &[f64], flags: u8) -> Result<HandReading, DriverError> {
        let count = self.calibration.finger_count;
        if torques.len() != count {
            return Err(DriverError::FingerCount {
                what: "torques",
                expected: count,
                got: torques.len(),
            });
        }
        let mut fingers = [FingerMeasurement::default(); MAX_FINGERS];
        let mut currents = [0.0f32; MAX_FINGERS];
        for (finger, &torque) in torques.iter().enumerate() {
            let command = self
                .calibration
                .current_for_torque(finger, torque, f64::from(self.board.current_limit))
                .ok_or(DriverError::InvalidTorque {
                    finger: finger + 1,
                    value: torque,
                })?;
            currents[finger] = command.current as f32;
            fingers[finger].current = command.current;
            fingers[finger].current_clamped = command.clamped;
        }
        let sequence = self.channel.next_sequence();
        let command = Command::new(sequence, flags, &currents[..count])
            .map_err(|_| DriverError::TooManyFingers(count))?;
        let sent = self.channel.send(&Message::Command(command), "")?;
        let deadline = sent + self.config.reply_timeout;
        let state = loop {
            let frame = self
                .receiver
                .receive(deadline)
                .map_err(|source| self.transport_error(source))?;
            let now = Instant::now();
            match frame {
                None => {
                    return Err(DriverError::Timeout {
                        sequence,
                        waited: self.config.reply_timeout,
                    })
                }
                Some(Err(error)) => {
                    self.channel.record_rejected(now, &error)?;
                    return Err(DriverError::InvalidFrame { sequence, error });
                }
                Some(Ok(Message::State(state))) if state.sequence != sequence => {
                    // Late or duplicate: the answer to an earlier command (or a safe stop).
                    self.channel.record(
                        now,
                        Direction::Received,
                        &Message::State(state),
                        "stale",
                    )?;
                }
                Some(Ok(message)) => {
                    self.channel
                        .record(now, Direction::Received, &message, "")?;
                    match message {
                        Message::State(state) => break state,
                        other => {
                            return Err(DriverError::UnexpectedMessage {
                                sequence,
                                message: other.name(),
                            })
                        }
                    }
                }
            }
        };
        self.measure(sent, state, fingers)
    }

    /// Converts a state frame to SI units.
    fn measure(
        &self,
        sent: Instant,
        state: State,
        mut fingers: [FingerMeasurement; MAX_FINGERS],
    ) -> Result<HandReading, DriverError> {
        let count = self.calibration.finger_count;
        if state.finger_count() != count {
            return Err(DriverError::StateFingerCount {
                sequence: state.sequence,
                expected: count,
                got: state.finger_count(),
            });
        }
        let calibration = &self.calibration;
        for (finger, (measurement, reading)) in fingers.iter_mut().zip(state.readings()).enumerate()
        {
            measurement.position = calibration.finger_position(finger, reading.encoder_counts);
            measurement.tactile_force =
                calibration.tactile_force(finger, reading.tactile_force_counts);
            measurement.contact_centroid = reading
                .centroid_counts
                .map(|counts| calibration.centroid(counts));
            measurement.in_contact = reading.tactile_force_counts > 0;
        }
        Ok(HandReading {
            sequence: state.sequence,
            board_time: state.board_time_us as f64 * 1e-6,
            fault_flags: state.fault_flags,
            status: state.status,
            round_trip: sent.elapsed(),
            finger_count: count,
            fingers,
        })
    }
}
