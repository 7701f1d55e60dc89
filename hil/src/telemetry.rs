//! Telemetry: one CSV row per frame sent or received (and per frame rejected), with the host
//! time and, for state frames, the board time. Each row is formatted into a reused buffer and
//! handed to the kernel with a single write(2) on a file opened with O_APPEND before the call
//! that produced it returns, so a kill -9 of the host loses at most the row of the frame being
//! handled at that instant (docs/hil-protocol.md, "Telemetry"). Nothing is buffered in user
//! space; the file is fsync'ed when the writer is dropped, not per row.

use std::fs::{File, OpenOptions};
use std::io::{self, Write};
use std::path::Path;
use std::time::Instant;

use crate::protocol::{FrameError, Message};

/// Whether a row is a frame the host sent or received, or something that happened on the
/// host (a fault, with its reason).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// A frame the host sent.
    Sent,
    /// A frame the host received.
    Received,
    /// Something that happened on the host.
    Host,
}

impl Direction {
    fn name(self) -> &'static str {
        match self {
            Direction::Sent => "sent",
            Direction::Received => "received",
            Direction::Host => "host",
        }
    }
}

/// The CSV telemetry file of one connection.
pub struct Telemetry {
    file: File,
    line: Vec<u8>,
    epoch: Instant,
    finger_count: usize,
}

impl Telemetry {
    /// Creates (truncates) `path` and writes the header row for `finger_count` fingers; host
    /// times are measured from `epoch`.
    pub fn create(path: &Path, finger_count: usize, epoch: Instant) -> io::Result<Telemetry> {
        let file = OpenOptions::new()
            .create(true)
            .write(true)
            .truncate(true)
            .open(path)?;
        // Reopened in append mode so that each row lands whole at the end, whoever writes.
        drop(file);
        let file = OpenOptions::new().append(true).open(path)?;
        let mut telemetry = Telemetry {
            file,
            line: Vec::with_capacity(512),
            epoch,
            finger_count,
        };
        telemetry.write_header()?;
        Ok(telemetry)
    }

    fn write_header(&mut self) -> io::Result<()> {
        self.line.clear();
        self.line.extend_from_slice(
            b"host_time_us,direction,message,sequence,command_flags,board_time_us,fault_flags,status",
        );
        for column in [
            "current",
            "encoder_counts",
            "tactile_force_counts",
            "centroid_u_counts",
            "centroid_v_counts",
        ] {
            for finger in 1..=self.finger_count {
                write!(self.line, ",{column}[{finger}]")?;
            }
        }
        self.line.extend_from_slice(b",note\n");
        self.flush_line()
    }

    fn flush_line(&mut self) -> io::Result<()> {
        self.file.write_all(&self.line)
    }

    fn start_row(&mut self, at: Instant, direction: Direction, message: &str) -> io::Result<()> {
        self.line.clear();
        let host_time_us = at.saturating_duration_since(self.epoch).as_micros();
        write!(self.line, "{host_time_us},{},{message}", direction.name())
    }

    fn empty_columns(&mut self, count: usize) {
        for _ in 0..count {
            self.line.push(b',');
        }
    }

    /// Records a valid frame; `note` is one word or empty (e.g. "stale" for a state frame
    /// that answered an earlier command).
    pub fn record(
        &mut self,
        at: Instant,
        direction: Direction,
        message: &Message,
        note: &str,
    ) -> io::Result<()> {
        self.start_row(at, direction, message.name())?;
        let fingers = self.finger_count;
        match message {
            Message::Hello(hello) => {
                self.empty_columns(5 + 5 * fingers);
                write!(
                    self.line,
                    ",version={} watchdog_us={} session={:08x}",
                    hello.protocol_version, hello.watchdog_timeout_us, hello.session_id
                )?;
            }
            Message::BoardInfo(info) => {
                self.empty_columns(5 + 5 * fingers);
                write!(
                    self.line,
                    ",version={} fingers={} counts_per_revolution={} force_scale={} \
                     centroid_scale={} current_limit={} period_us={} board_id={} session={:08x}",
                    info.protocol_version,
                    info.finger_count,
                    info.counts_per_revolution,
                    info.tactile_force_scale,
                    info.tactile_centroid_scale,
                    info.current_limit,
                    info.period_us,
                    info.board_id,
                    info.session_id
                )?;
            }
            Message::SessionRefused(refused) => {
                self.empty_columns(5 + 5 * fingers);
                write!(
                    self.line,
                    ",session={:08x} active_session={:08x} idle_us={}",
                    refused.session_id, refused.active_session_id, refused.idle_us
                )?;
            }
            Message::Command(command) => {
                write!(self.line, ",{},{}", command.sequence, command.flags.0)?;
                self.empty_columns(3);
                for finger in 0..fingers {
                    match command.currents().get(finger) {
                        Some(current) => write!(self.line, ",{current}")?,
                        None => self.empty_columns(1),
                    }
                }
                self.empty_columns(4 * fingers);
                write!(self.line, ",{note}")?;
            }
            Message::State(state) => {
                write!(
                    self.line,
                    ",{},,{},{},{}",
                    state.sequence, state.board_time_us, state.fault_flags.0, state.status.0
                )?;
                self.empty_columns(fingers);
                let readings = state.readings();
                let columns: [fn(&crate::protocol::FingerReading) -> i64; 4] = [
                    |reading| i64::from(reading.encoder_counts),
                    |reading| i64::from(reading.tactile_force_counts),
                    |reading| i64::from(reading.centroid_counts[0]),
                    |reading| i64::from(reading.centroid_counts[1]),
                ];
                for column in columns {
                    for finger in 0..fingers {
                        match readings.get(finger) {
                            Some(reading) => write!(self.line, ",{}", column(reading))?,
                            None => self.empty_columns(1),
                        }
                    }
                }
                write!(self.line, ",{note}")?;
            }
        }
        self.line.push(b'\n');
        self.flush_line()
    }

    /// Records a host event (`message`: `fault`, `safe_stop_failed`) with its reason as the
    /// note; commas and line breaks in `reason` become ';' and ' ' so the row stays one CSV row.
    pub fn record_event(&mut self, at: Instant, message: &str, reason: &str) -> io::Result<()> {
        self.start_row(at, Direction::Host, message)?;
        self.empty_columns(5 + 5 * self.finger_count);
        self.line.push(b',');
        self.line.extend(reason.bytes().map(|byte| match byte {
            b',' => b';',
            b'\n' | b'\r' => b' ',
            other => other,
        }));
        self.line.push(b'\n');
        self.flush_line()
    }

    /// Records a received frame that failed to decode; the note names the problem.
    pub fn record_rejected(&mut self, at: Instant, error: &FrameError) -> io::Result<()> {
        self.start_row(at, Direction::Received, "rejected")?;
        self.empty_columns(5 + 5 * self.finger_count);
        writeln!(self.line, ",{}", error.code())?;
        self.flush_line()
    }
}

impl Drop for Telemetry {
    fn drop(&mut self) {
        // Best effort: a failure here has nobody left to report to.
        let _ = self.file.sync_all();
    }
}
