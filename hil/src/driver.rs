//! The driver layer: [`HandDriver`] (connect and handshake, exchange one period, safe stop) and
//! its implementation [`BoardDriver`] over any [`Link`](crate::transport::Link) (serial or UDP, see
//! [`crate::transport`]). Torques in N m go out as motor currents in A, clamped; encoder counts
//! and tactile counts come back as positions in m and forces in N, through the
//! [`Calibration`].

mod channel;
mod error;

use std::sync::atomic::{AtomicU32, Ordering};
use std::time::{Duration, Instant};

use crate::calibration::Calibration;
use crate::lock::HostLock;
use crate::protocol::{
    BoardInfo, BoardStatus, Command, CommandFlags, FaultFlags, Hello, Message, State, MAX_FINGERS,
    PROTOCOL_VERSION,
};
use crate::telemetry::{Direction, Telemetry};
use crate::transport::{Device, FrameReceiver, TransportError};
use channel::CommandChannel;
pub use channel::{HostEvent, SafeStopReason, SafeStopSender};
pub use error::{DriverError, HandshakeError};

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
        let channel = CommandChannel::new(link.writer, telemetry, link.description);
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
