//! The CANopen emulator: an SLCAN adapter (the Lawicel ASCII protocol on the link) with one
//! CiA 402 drive per finger behind it (node ids 1, 2, ...), the emulated hand behind the drives.
//!
//! The adapter answers `\r` to its commands (`S0`-`S8`, `O`, `L`, `C`, the empty line), `z\r`
//! to each frame it puts on the bus (`\a` while closed), and forwards every frame of the drives
//! as a `t` line. The drives see every frame the host sends (NMT, SYNC, SDO, RPDO, heartbeat).
//!
//! The drives run their control cycle locked to the SYNC, as CiA 402's cyclic synchronous modes
//! do: the hand advances one period per SYNC in both modes. Lockstep: the drives apply their
//! RPDOs, the hand advances, the TPDOs carry the state at the period's end; the drives' clock
//! is SYNCs x period. Real time: the TPDOs sample the drives at the SYNC (the torque that acted
//! until then), then the RPDOs act for the period the SYNC starts; the drives' clock (heartbeat
//! producer and consumer, injected fault times) runs on the monotonic clock, so a host that
//! goes silent is stopped by the drives. Sampling at the SYNC rather than at a free-running
//! tick matters for a hand without pads: its contact force is estimated from the reported
//! torque and the finger's motion (the observer), and a sample a fraction of a period off the
//! torque that acted misleads it by I*/D^2 (about 31 kg for the paper's finger) times the
//! acceleration change. The hand holds its grasp until the first enabled SYNC, in lockstep too.
//!
//! Fault injection acts on the answers to SYNC (the n-th SYNC is `sequence` n): drop both
//! drives' TPDOs, delay them, garble a hex digit of drive 1's TPDO1 line (the serial line's
//! corruption: CAN's own CRC never lets a corrupted frame through the adapter), stall (no TPDO
//! and no heartbeat, still listening), a drive fault (FAULT, EMCY) from a time, close the link.

use std::collections::VecDeque;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use super::drive::{DriveChange, DriveSample, EmulatedDrive};
use super::frame::{CanFrame, Service};
use super::slcan::{self, SlcanDeframer, SlcanLine, MAX_ENCODED_LENGTH};
use super::state::PowerState;
use crate::calibration::Calibration;
use crate::emulator::hand::EmulatedHand;
use crate::emulator::{
    EmulatorClock, EmulatorConfig, EmulatorError, EmulatorEvent, EmulatorReport, Mode,
};
use crate::protocol::FaultFlags;
use crate::transport::{FrameReceiver, Link, LinkWriter, TransportError};

/// Events kept in the report (all of them still reach the callback).
const REPORT_EVENT_LIMIT: usize = 10_000;
/// Bytes written to the link in one write, at most.
const WRITE_CHUNK: usize = 512;

/// A line waiting for its send time (fault injection: delay).
struct Pending {
    due: Instant,
    length: usize,
    line: [u8; MAX_ENCODED_LENGTH],
}

impl Pending {
    fn new(due: Instant, bytes: &[u8]) -> Pending {
        let mut line = [0; MAX_ENCODED_LENGTH];
        line[..bytes.len()].copy_from_slice(bytes);
        Pending {
            due,
            length: bytes.len(),
            line,
        }
    }
}

/// The EMCY error code a drive raises for an injected board fault flag (CiA 301/402 codes).
pub fn emergency_code(flags: FaultFlags) -> u16 {
    if flags.0 & FaultFlags::OVERCURRENT != 0 {
        0x2310 // continuous over-current
    } else if flags.0 & FaultFlags::ENCODER_ERROR != 0 {
        0x7305 // incremental sensor 1 fault
    } else if flags.0 & FaultFlags::WATCHDOG_TRIPPED != 0 {
        0x8130 // life guard or heartbeat error
    } else if flags.0 & FaultFlags::EMERGENCY_STOP != 0 {
        0x5441 // drive: enable input (safe torque off)
    } else {
        0x1000 // generic error
    }
}

/// The adapter, its drives and the hand.
struct Bus<'a> {
    config: &'a EmulatorConfig,
    hand: EmulatedHand,
    drives: Vec<EmulatedDrive>,
    /// The drives' unit of velocity actual (rad/s).
    velocity_unit: f64,
    adapter_open: bool,
    /// Drive clock (µs).
    time_us: u64,
    /// SYNCs received.
    syncs: u32,
    /// CAN frames the drives sent and the adapter has yet to forward.
    frames: Vec<CanFrame>,
    outgoing: VecDeque<Pending>,
    stall_reported: bool,
    fault_raised: bool,
    report: EmulatorReport,
}

fn micros(seconds: f64) -> u64 {
    (seconds * 1e6).round().max(0.0) as u64
}

impl<'a> Bus<'a> {
    fn new(config: &'a EmulatorConfig) -> Result<Bus<'a>, EmulatorError> {
        let faults = &config.faults;
        if faults.drop_every == Some(0) || faults.corrupt_crc_every == Some(0) {
            return Err(EmulatorError::Invalid(
                "drop and corrupt intervals must be >= 1 SYNC".into(),
            ));
        }
        let mut hand = EmulatedHand::new(config)?;
        // The host's initial reading is a SYNC with the drives switched on, not enabled: the
        // hand stays in its grasp until the first enabled SYNC (in lockstep it was released for
        // that period, which alone moved case E's object 4.4 um off the simulated loop).
        hand.hold_until_enabled();
        let calibration = &config.calibration;
        let canopen = calibration.canopen.as_ref().ok_or_else(|| {
            EmulatorError::Invalid("the calibration has no [canopen] section".into())
        })?;
        let rated = &canopen.rated_torque;
        let mut frames = Vec::with_capacity(64);
        let mut drives = Vec::with_capacity(rated.len());
        for (finger, rated) in rated.iter().enumerate() {
            // 0x6076 holds mN m.
            let mut drive = EmulatedDrive::new(finger as u8 + 1, (rated * 1e3).round() as u32);
            // Powered before the adapter opens: the boot-up frames are lost, as on a real bus.
            drive.boot(0, &mut |frame| frames.push(frame));
            drives.push(drive);
        }
        frames.clear();
        Ok(Bus {
            config,
            hand,
            drives,
            velocity_unit: canopen.velocity_unit,
            adapter_open: false,
            time_us: 0,
            syncs: 0,
            frames,
            outgoing: VecDeque::new(),
            stall_reported: false,
            fault_raised: false,
            report: EmulatorReport::default(),
        })
    }

    fn period_us(&self) -> u64 {
        self.config.period.as_micros() as u64
    }

    fn event(&mut self, event: EmulatorEvent, events: &mut dyn FnMut(&EmulatorEvent)) {
        events(&event);
        if self.report.events.len() < REPORT_EVENT_LIMIT {
            self.report.events.push(event);
        }
    }

    /// Runs `call` on drive `at` with the frames it sends queued; reports its change of power
    /// state and what else happened to it as events.
    fn drive(
        &mut self,
        at: usize,
        events: &mut dyn FnMut(&EmulatorEvent),
        call: impl FnOnce(&mut EmulatedDrive, &mut dyn FnMut(CanFrame)) -> Option<DriveChange>,
    ) {
        let drive = &mut self.drives[at];
        let (node, from) = (drive.node(), drive.power());
        let frames = &mut self.frames;
        let change = call(drive, &mut |frame| frames.push(frame));
        let to = drive.power();
        let drive_time_us = self.time_us;
        if from != to {
            let event = EmulatorEvent::DriveState {
                node,
                from: from.name(),
                to: to.name(),
                drive_time_us,
            };
            self.event(event, events);
        }
        let event = match change {
            None => return,
            Some(DriveChange::Fault(code)) => EmulatorEvent::DriveFault {
                node,
                code,
                drive_time_us,
            },
            Some(DriveChange::HeartbeatLost { silent_us }) => EmulatorEvent::HeartbeatLost {
                node,
                silent_us,
                drive_time_us,
            },
        };
        self.event(event, events);
    }

    fn stalled(&self) -> bool {
        self.config
            .faults
            .stall_after
            .is_some_and(|after| self.time_us >= micros(after))
    }

    /// The drives' clocks: heartbeats, consumer timeouts, the injected fault.
    fn tick(&mut self, events: &mut dyn FnMut(&EmulatorEvent)) {
        if let Some((flags, at)) = self.config.faults.fault_flags_at {
            if !self.fault_raised && self.time_us >= micros(at) {
                self.fault_raised = true;
                let board_time_us = self.time_us;
                let sequence = self.syncs;
                self.event(
                    EmulatorEvent::FaultInjected {
                        fault: "drive-fault",
                        sequence,
                        board_time_us,
                    },
                    events,
                );
                self.drive(0, events, |drive, send| {
                    drive.fault(emergency_code(flags), send)
                });
            }
        }
        let now_us = self.time_us;
        for at in 0..self.drives.len() {
            self.drive(at, events, |drive, send| drive.tick(now_us, send));
        }
    }

    /// One period of the hand with each drive's applied torque: per SYNC in both modes, as a
    /// drive in a cyclic synchronous mode runs its control cycle locked to the SYNC.
    fn advance_hand(&mut self) {
        let calibration = &self.config.calibration;
        let mut driving = false;
        for (finger, drive) in self.drives.iter().enumerate() {
            let per_mille = drive.applied_torque();
            driving |= drive.power() == PowerState::OperationEnabled;
            let rated = f64::from(drive.rated_torque()) * 1e-3;
            let torque = calibration.axis_sign[finger] * f64::from(per_mille) * 1e-3 * rated;
            self.hand.set_torque(finger, torque);
        }
        self.hand.advance(driving, driving);
    }

    /// What finger `finger`'s drive measures now, in its units.
    fn sample(&self, finger: usize) -> DriveSample {
        let calibration: &Calibration = &self.config.calibration;
        let truth = self.hand.finger(finger);
        let angular =
            calibration.axis_sign[finger] * truth.velocity / calibration.transmission[finger];
        DriveSample {
            position: calibration.encoder_counts(finger, truth.position),
            velocity: (angular / self.velocity_unit).round() as i32,
        }
    }

    /// A SYNC: in lockstep the RPDOs applied, the period advanced and the TPDOs sent (or
    /// faulted); in real time the TPDOs first, then the RPDOs applied.
    fn sync(&mut self, now: Instant, events: &mut dyn FnMut(&EmulatorEvent)) {
        self.syncs += 1;
        match self.config.mode {
            // The period the SYNC starts, with the torques it applies; the TPDOs at its end.
            Mode::Lockstep => {
                self.apply_rpdos(events);
                self.advance_hand();
                self.time_us += self.period_us();
                self.tick(events);
                self.answer(now, events);
            }
            // The TPDOs sample the drives at the SYNC (the torque that acted until now), then
            // the RPDOs act for the period the SYNC starts.
            Mode::RealTime => {
                self.answer(now, events);
                self.apply_rpdos(events);
                self.advance_hand();
                self.forward(now);
            }
        }
    }

    fn apply_rpdos(&mut self, events: &mut dyn FnMut(&EmulatorEvent)) {
        for at in 0..self.drives.len() {
            self.drive(at, events, |drive, send| {
                drive.sync(send);
                None
            });
        }
    }

    /// The TPDOs of the SYNC, or the fault injected on them.
    fn answer(&mut self, now: Instant, events: &mut dyn FnMut(&EmulatorEvent)) {
        if self.stalled() {
            if !self.stall_reported {
                self.stall_reported = true;
                self.inject("stall", events);
            }
            return;
        }
        let faults = self.config.faults;
        if faults
            .drop_every
            .is_some_and(|every| self.syncs % every == 0)
        {
            self.inject("drop", events);
            return;
        }
        let corrupt = faults
            .corrupt_crc_every
            .is_some_and(|every| self.syncs % every == 0);
        if corrupt {
            self.inject("corrupt-crc", events);
        }
        let due = now + faults.delay.unwrap_or_default();
        if faults.delay.is_some() && self.syncs == 1 {
            self.inject("delay", events);
        }
        self.forward(now);
        for finger in 0..self.drives.len() {
            let sample = self.sample(finger);
            self.drives[finger].transmit(&mut |frame| self.frames.push(frame), sample);
        }
        for (at, frame) in self.frames.drain(..).enumerate() {
            let mut line = [0; MAX_ENCODED_LENGTH];
            let length = slcan::encode_frame(&frame, &mut line);
            if corrupt && at == 0 {
                // A hex digit of the identifier becomes a letter that is not one.
                line[2] = b'G';
            }
            self.outgoing.push_back(Pending::new(due, &line[..length]));
        }
    }

    fn inject(&mut self, fault: &'static str, events: &mut dyn FnMut(&EmulatorEvent)) {
        let event = EmulatorEvent::FaultInjected {
            fault,
            sequence: self.syncs,
            board_time_us: self.time_us,
        };
        self.event(event, events);
    }

    /// Queues the drives' frames as lines (none while stalled or while the adapter is closed).
    fn forward(&mut self, now: Instant) {
        if !self.adapter_open || self.stalled() {
            self.frames.clear();
            return;
        }
        for frame in self.frames.drain(..) {
            let mut line = [0; MAX_ENCODED_LENGTH];
            let length = slcan::encode_frame(&frame, &mut line);
            self.outgoing.push_back(Pending::new(now, &line[..length]));
        }
    }

    /// A line from the host: an adapter command, or a frame for the bus.
    fn line(&mut self, line: SlcanLine, now: Instant, events: &mut dyn FnMut(&EmulatorEvent)) {
        let answer: &[u8] = match line {
            SlcanLine::Done => b"\r",
            SlcanLine::Close => {
                self.adapter_open = false;
                b"\r"
            }
            SlcanLine::Bitrate(_) if self.adapter_open => b"\x07",
            SlcanLine::Bitrate(_) => b"\r",
            SlcanLine::Open | SlcanLine::ListenOnly => {
                self.adapter_open = true;
                b"\r"
            }
            SlcanLine::Other(b'V') => b"V1013\r",
            SlcanLine::Other(b'N') => b"NSF01\r",
            SlcanLine::Other(b'F') => b"F00\r",
            SlcanLine::Frame(_) | SlcanLine::UnusedFrame(_) if !self.adapter_open => b"\x07",
            SlcanLine::Frame(frame) => {
                self.outgoing.push_back(Pending::new(now, b"z\r"));
                self.bus_frame(&frame, now, events);
                return;
            }
            SlcanLine::UnusedFrame(_) => b"z\r",
            _ => {
                self.report.rejected_frames += 1;
                b"\x07"
            }
        };
        self.outgoing.push_back(Pending::new(now, answer));
    }

    /// A frame the host put on the bus.
    fn bus_frame(
        &mut self,
        frame: &CanFrame,
        now: Instant,
        events: &mut dyn FnMut(&EmulatorEvent),
    ) {
        self.report.commands += u32::from(frame.service() == Service::Sync);
        if frame.service() == Service::Sync {
            return self.sync(now, events);
        }
        let now_us = self.time_us;
        for at in 0..self.drives.len() {
            self.drive(at, events, |drive, send| drive.receive(frame, now_us, send));
        }
        self.forward(now);
    }

    /// Sends every pending line that is due, in writes of up to [`WRITE_CHUNK`] bytes.
    fn flush(&mut self, writer: &mut dyn LinkWriter, now: Instant) -> Result<(), TransportError> {
        let mut chunk = [0u8; WRITE_CHUNK];
        let mut length = 0;
        while let Some(pending) = self.outgoing.front() {
            if pending.due > now {
                break;
            }
            if length + pending.length > WRITE_CHUNK {
                writer.write_frame(&chunk[..length])?;
                length = 0;
            }
            chunk[length..length + pending.length].copy_from_slice(&pending.line[..pending.length]);
            length += pending.length;
            self.outgoing.pop_front();
        }
        if length > 0 {
            writer.write_frame(&chunk[..length])?;
        }
        Ok(())
    }
}

/// Runs the emulated adapter and drives on `link` until `stop` is set or the injected close;
/// a link failure ends it with an error. `events` sees each event as it happens.
pub fn run(
    config: &EmulatorConfig,
    link: Link,
    stop: &AtomicBool,
    events: &mut dyn FnMut(&EmulatorEvent),
) -> Result<EmulatorReport, EmulatorError> {
    let mut bus = Bus::new(config)?;
    let Link {
        reader, mut writer, ..
    } = link;
    let mut receiver = FrameReceiver::with_deframer(reader, SlcanDeframer::default());
    let mut clock = EmulatorClock::new(config);
    let close_at = config.faults.close_at.map(micros);
    while !stop.load(Ordering::Relaxed) {
        let now = Instant::now();
        if clock.tick_due(now) {
            bus.time_us += bus.period_us();
            bus.tick(events);
            bus.forward(now);
        }
        if close_at.is_some_and(|at| bus.time_us >= at) {
            break;
        }
        let due = bus.outgoing.front().map(|pending| pending.due);
        match receiver.receive(clock.receive_deadline(now, due))? {
            None => {}
            Some(Err(_)) => {
                bus.report.rejected_frames += 1;
                bus.outgoing
                    .push_back(Pending::new(Instant::now(), b"\x07"));
            }
            Some(Ok(line)) => bus.line(line, Instant::now(), events),
        }
        bus.flush(writer.as_mut(), Instant::now())?;
    }
    let board_time_us = bus.time_us;
    if !stop.load(Ordering::Relaxed) {
        bus.event(EmulatorEvent::LinkClosed { board_time_us }, events);
    }
    Ok(bus.report)
}
