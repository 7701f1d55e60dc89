//! The hand emulator: behaves as the I/O board wired to the hand, with the physics core's plant
//! behind it. Motor currents are limited to the board's limit and turned into joint torques
//! through the calibration; encoder and tactile readings are quantised to whole counts.
//!
//! Two modes: real time (the plant advances one period per tick of the monotonic clock and each
//! command is answered at once with the latest sample) and lockstep (each command frame
//! advances the plant by exactly one period and is answered with the state at its end; board
//! time is then the number of commands times the period, so runs are deterministic).
//!
//! Fault injection acts on the state frames the board sends: drop every n-th, delay each by a
//! fixed time, corrupt the CRC of every n-th, stall (stop answering, still listening) after a
//! board time, raise fault flags from a board time, close the link at a board time.

mod clock;
mod config;
pub mod hand;
pub mod outgoing;
mod report;

use std::net::SocketAddr;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use crate::protocol::{
    BoardInfo, BoardStatus, Command, CommandFlags, FaultFlags, FingerReading, Hello, Message,
    SessionRefused, State, MAX_FINGERS, MAX_FRAME_LENGTH,
};
use crate::transport::{FrameReceiver, LatestSender, Link};
pub use clock::EmulatorClock;
pub use config::{EmulatorConfig, EmulatorError, FaultInjection, Mode, DEFAULT_SCENARIO};
use hand::EmulatedHand;
use outgoing::Outgoing;
pub use report::{EmulatorEvent, EmulatorReport};

/// Events kept in the report (all of them still reach the callback): a long real-time run
/// with a periodic fault must not grow without bound.
const REPORT_EVENT_LIMIT: usize = 10_000;
/// Board watchdog timeout when the Hello leaves it to the board (µs).
const DEFAULT_BOARD_WATCHDOG_US: u64 = 20_000;

/// The session the board serves.
#[derive(Clone, Copy, Debug)]
struct BoardSession {
    id: u32,
    /// The host's address (UDP); none on a serial line, which has one peer.
    host: Option<SocketAddr>,
    /// When the latest frame of the session's host arrived.
    last_frame: Instant,
}

/// The emulated board.
struct Board<'a> {
    config: &'a EmulatorConfig,
    hand: EmulatedHand,
    /// Motor drivers on (ENABLE, no stop latched, no fault).
    enabled: bool,
    stop_latched: bool,
    session: Option<BoardSession>,
    board_watchdog_us: u64,
    board_watchdog_tripped: bool,
    /// Board clock (µs): periods advanced x period.
    board_time_us: u64,
    /// Board clock of the last command (µs).
    last_command_us: u64,
    stall_reported: bool,
    fault_flags_reported: bool,
    /// State frames waiting for their send times (fault injection: delay).
    outgoing: Outgoing<MAX_FRAME_LENGTH>,
    report: EmulatorReport,
}

fn micros(seconds: f64) -> u64 {
    (seconds * 1e6).round().max(0.0) as u64
}

impl<'a> Board<'a> {
    fn new(config: &'a EmulatorConfig) -> Result<Board<'a>, EmulatorError> {
        let hand = EmulatedHand::new(config)?;
        if config.calibration.pads().is_none() {
            return Err(EmulatorError::Invalid(
                "the board emulator reads tactile pads: the calibration needs their scales".into(),
            ));
        }
        let faults = &config.faults;
        if faults.drop_every == Some(0) || faults.corrupt_crc_every == Some(0) {
            return Err(EmulatorError::Invalid(
                "drop and corrupt intervals must be >= 1 command".into(),
            ));
        }
        if !(config.current_limit.is_finite() && config.current_limit > 0.0) {
            return Err(EmulatorError::Invalid(format!(
                "current limit {} A must be finite and > 0",
                config.current_limit
            )));
        }
        Ok(Board {
            config,
            hand,
            enabled: false,
            stop_latched: false,
            session: None,
            board_watchdog_us: DEFAULT_BOARD_WATCHDOG_US,
            board_watchdog_tripped: false,
            board_time_us: 0,
            last_command_us: 0,
            stall_reported: false,
            fault_flags_reported: false,
            outgoing: Outgoing::default(),
            report: EmulatorReport::default(),
        })
    }

    fn period_us(&self) -> u64 {
        self.config.period.as_micros() as u64
    }

    /// Injected fault flags active now.
    fn injected_flags(&self) -> FaultFlags {
        match self.config.faults.fault_flags_at {
            Some((flags, at)) if self.board_time_us >= micros(at) => flags,
            _ => FaultFlags(0),
        }
    }

    fn fault_flags(&self) -> FaultFlags {
        let watchdog = if self.board_watchdog_tripped {
            FaultFlags::WATCHDOG_TRIPPED
        } else {
            0
        };
        FaultFlags(self.injected_flags().0 | watchdog)
    }

    /// Advances the board clock by one period, and the hand with the held torques.
    fn advance_period(&mut self) {
        let drive = self.enabled && self.fault_flags().0 == 0;
        self.hand.advance(self.enabled, drive);
        self.board_time_us += self.period_us();
    }

    /// Real time: the board's own watchdog, armed while the drivers are on (with them off
    /// there is nothing to stop, and a host may take its time between its first reading and
    /// its first control period).
    fn check_board_watchdog(&mut self, events: &mut dyn FnMut(&EmulatorEvent)) {
        if self.session.is_some()
            && !self.board_watchdog_tripped
            && self.enabled
            && self.board_time_us.saturating_sub(self.last_command_us) > self.board_watchdog_us
        {
            self.board_watchdog_tripped = true;
            self.enabled = false;
            self.event(
                EmulatorEvent::BoardWatchdogTripped {
                    board_time_us: self.board_time_us,
                },
                events,
            );
        }
    }

    fn event(&mut self, event: EmulatorEvent, events: &mut dyn FnMut(&EmulatorEvent)) {
        events(&event);
        if self.report.events.len() < REPORT_EVENT_LIMIT {
            self.report.events.push(event);
        }
    }

    fn sample(&self, sequence: u32) -> State {
        let calibration = &self.config.calibration;
        let mut readings = [FingerReading::default(); MAX_FINGERS];
        let fingers = self.hand.finger_count();
        for (finger, reading) in readings[..fingers].iter_mut().enumerate() {
            let truth = self.hand.finger(finger);
            *reading = FingerReading {
                encoder_counts: calibration.encoder_counts(finger, truth.position),
                tactile_force_counts: calibration.tactile_counts(finger, truth.contact_force),
                // The planar contact sits at the pad's centre.
                centroid_counts: [0, 0],
            };
        }
        let mut status = 0;
        if self.enabled && self.fault_flags().0 == 0 {
            status |= BoardStatus::DRIVERS_ENABLED;
        }
        if self.stop_latched {
            status |= BoardStatus::STOP_LATCHED;
        }
        // `fingers` is within 1..=MAX_FINGERS by the plant's own validation.
        State::new(
            sequence,
            self.board_time_us,
            self.fault_flags(),
            BoardStatus(status),
            &readings[..fingers],
        )
        .unwrap_or_else(|_| unreachable!("the plant has 1 to {MAX_FINGERS} fingers"))
    }

    /// Applies a command from `sender` (UDP); returns whether to close the link.
    fn command(
        &mut self,
        command: &Command,
        sender: Option<SocketAddr>,
        now: Instant,
        events: &mut dyn FnMut(&EmulatorEvent),
    ) -> bool {
        let Some(session) = &mut self.session else {
            return false;
        };
        if session.host != sender {
            self.report.rejected_frames += 1;
            let sequence = command.sequence;
            self.event(EmulatorEvent::ForeignCommand { sequence }, events);
            return false;
        }
        session.last_frame = now;
        self.report.commands += 1;
        let sequence = command.sequence;
        if command.flags.contains(CommandFlags::STOP) {
            self.stop_latched = true;
            let board_time_us = self.board_time_us;
            self.event(
                EmulatorEvent::SafeStopReceived {
                    sequence,
                    board_time_us,
                },
                events,
            );
        }
        self.enabled = command.flags.contains(CommandFlags::ENABLE)
            && !self.stop_latched
            && !self.board_watchdog_tripped;
        let limit = self.config.current_limit;
        for (finger, &current) in command.currents().iter().enumerate() {
            let current = if current.is_finite() {
                f64::from(current).clamp(-limit, limit)
            } else {
                0.0
            };
            let torque = self.config.calibration.torque_for_current(finger, current);
            self.hand.set_torque(finger, torque);
        }
        self.last_command_us = self.board_time_us;
        if self.config.mode == Mode::Lockstep {
            self.advance_period();
        }
        if let Some(at) = self.config.faults.close_at {
            if self.board_time_us >= micros(at) {
                return true;
            }
        }
        self.answer(sequence, now, events);
        false
    }

    /// Sends (or, by fault injection, drops, corrupts, delays) the state frame for `sequence`.
    fn answer(&mut self, sequence: u32, now: Instant, events: &mut dyn FnMut(&EmulatorEvent)) {
        let faults = self.config.faults;
        let board_time_us = self.board_time_us;
        let mut inject = |board: &mut Board, fault| {
            board.event(
                EmulatorEvent::FaultInjected {
                    fault,
                    sequence,
                    board_time_us,
                },
                events,
            );
        };
        if self.injected_flags().0 != 0 && !self.fault_flags_reported {
            self.fault_flags_reported = true;
            inject(self, "fault-flag");
        }
        if let Some(after) = faults.stall_after {
            if board_time_us >= micros(after) {
                if !self.stall_reported {
                    self.stall_reported = true;
                    inject(self, "stall");
                }
                return;
            }
        }
        let count = self.report.commands;
        if faults.drop_every.is_some_and(|every| count % every == 0) {
            inject(self, "drop");
            return;
        }
        let crc_xor = if faults
            .corrupt_crc_every
            .is_some_and(|every| count % every == 0)
        {
            inject(self, "corrupt-crc");
            0xA5A5_A5A5
        } else {
            0
        };
        let mut frame = [0u8; MAX_FRAME_LENGTH];
        let length =
            Message::State(self.sample(sequence)).encode_frame_with_crc_xor(&mut frame, crc_xor);
        if let Some(delay) = faults.delay {
            if self.outgoing.is_empty() {
                inject(self, "delay");
            }
            self.outgoing.push(now + delay, frame, length);
        } else {
            self.outgoing.push(now, frame, length);
        }
    }

    /// Whether the session has ended (a safe stop, the board's watchdog) or timed out (its
    /// host silent for the session's watchdog timeout): a new session may then open.
    fn session_over(&self, now: Instant) -> bool {
        self.session.is_none_or(|session| {
            self.stop_latched
                || self.board_watchdog_tripped
                || now.duration_since(session.last_frame)
                    > Duration::from_micros(self.board_watchdog_us)
        })
    }

    /// A Hello from `sender`: opens its session, or names the live session it is refused for.
    fn hello(
        &mut self,
        hello: &Hello,
        sender: Option<SocketAddr>,
        now: Instant,
        events: &mut dyn FnMut(&EmulatorEvent),
    ) -> Result<(), SessionRefused> {
        if let Some(active) = self.session {
            if active.id != hello.session_id && !self.session_over(now) {
                let refused = SessionRefused {
                    session_id: hello.session_id,
                    active_session_id: active.id,
                    idle_us: u32::try_from(now.duration_since(active.last_frame).as_micros())
                        .unwrap_or(u32::MAX),
                };
                self.event(
                    EmulatorEvent::SessionRefused {
                        session: hello.session_id,
                        active: active.id,
                    },
                    events,
                );
                return Err(refused);
            }
        }
        self.session = Some(BoardSession {
            id: hello.session_id,
            host: sender,
            last_frame: now,
        });
        self.stop_latched = false;
        self.board_watchdog_tripped = false;
        self.enabled = false;
        self.board_watchdog_us = match hello.watchdog_timeout_us {
            0 => DEFAULT_BOARD_WATCHDOG_US,
            timeout => u64::from(timeout),
        };
        self.last_command_us = self.board_time_us;
        self.event(
            EmulatorEvent::Handshake {
                host_version: hello.protocol_version,
                session: hello.session_id,
            },
            events,
        );
        Ok(())
    }
}

/// Runs the emulated board on `link` until `stop` is set or the injected close; a link failure
/// ends it with an error. `events` sees each event as it happens. Commands that arrive before
/// the first Hello are ignored (no answer), as a board that has not opened a session would.
pub fn run(
    config: &EmulatorConfig,
    link: Link,
    stop: &AtomicBool,
    events: &mut dyn FnMut(&EmulatorEvent),
) -> Result<EmulatorReport, EmulatorError> {
    let mut board = Board::new(config)?;
    let info = config.board_info()?;
    let Link {
        reader,
        mut writer,
        sender,
        ..
    } = link;
    let mut receiver = FrameReceiver::new(reader);
    // Who sent the frame just received (UDP; one frame per datagram).
    let peer = || sender.as_ref().and_then(LatestSender::get);
    let mut clock = EmulatorClock::new(config);
    while !stop.load(Ordering::Relaxed) {
        let now = Instant::now();
        if clock.tick_due(now) {
            board.advance_period();
            board.check_board_watchdog(events);
            if let Some(at) = config.faults.close_at {
                if board.board_time_us >= micros(at) {
                    break;
                }
            }
            continue;
        }
        let frame = receiver.receive(clock.receive_deadline(now, board.outgoing.next_due()))?;
        let now = Instant::now();
        match frame {
            None => {}
            Some(Err(_)) => board.report.rejected_frames += 1,
            Some(Ok(Message::Hello(hello))) => {
                let answer = match board.hello(&hello, peer(), now, events) {
                    Ok(()) => Message::BoardInfo(BoardInfo {
                        session_id: hello.session_id,
                        ..info
                    }),
                    Err(refused) => Message::SessionRefused(refused),
                };
                let mut frame = [0u8; MAX_FRAME_LENGTH];
                let length = answer.encode_frame(&mut frame);
                writer.write_frame(&frame[..length])?;
            }
            Some(Ok(Message::Command(command)))
                if command.finger_count() != config.calibration.finger_count =>
            {
                board.report.rejected_frames += 1
            }
            Some(Ok(Message::Command(command))) if board.command(&command, peer(), now, events) => {
                break
            }
            Some(Ok(Message::Command(_))) => {}
            // Board-to-host messages looped back: not for the board.
            Some(Ok(Message::BoardInfo(_) | Message::State(_) | Message::SessionRefused(_))) => {
                board.report.rejected_frames += 1
            }
        }
        board.outgoing.flush(writer.as_mut(), Instant::now())?;
    }
    let board_time_us = board.board_time_us;
    if !stop.load(Ordering::Relaxed) {
        board.event(EmulatorEvent::LinkClosed { board_time_us }, events);
    }
    // Dropping the receiver and writer closes the link.
    Ok(board.report)
}
