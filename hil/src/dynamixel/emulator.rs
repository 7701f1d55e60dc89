//! The Dynamixel emulator: X-series servos (ids 1 and 2 by default, Model Number 1020, the
//! XM430-W350) on one bus, answering Protocol 2.0 instruction packets ([`super::servo`]) with
//! the emulated hand behind them: each servo's driven Goal Current (current units) becomes a
//! joint torque through the calibration, and the hand's finger positions and velocities come
//! back as Present Position and Velocity.
//!
//! Real time: the hand advances one period per tick of the monotonic clock, each servo's Bus
//! Watchdog is checked every tick. Lockstep: the hand advances one period each time every
//! servo of the hand has had its Goal Current written (one torque command of the whole hand,
//! a Sync Write usually), before anything later is answered.
//!
//! Each answer leaves after its servo's Return Delay Time (2 µs units, 500 µs at power-on),
//! one servo after the other as on a half-duplex bus. Fault injection acts on the answers to
//! the Sync Reads (drop every n-th, corrupt the CRC of every n-th, delay each), stalls every
//! answer after a time, raises Hardware Error Status bits of one servo from a time (the servo
//! shuts down and sets the Alert bit), or closes the link.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use super::control_table::hardware_error;
use super::packet::{instruction, Packet, PacketDeframer, MAX_PACKET_LENGTH};
use super::servo::{Answer, GoalWrites, Servo, ServoBus};
use crate::calibration::{Calibration, DynamixelCalibration};
use crate::emulator::hand::EmulatedHand;
use crate::emulator::outgoing::Outgoing;
use crate::emulator::{
    EmulatorClock, EmulatorConfig, EmulatorError, EmulatorEvent, EmulatorReport, Mode,
};
use crate::transport::{FrameReceiver, Link};

/// Events kept in the report (all of them reach the callback).
const REPORT_EVENT_LIMIT: usize = 10_000;

/// What is particular to the Dynamixel bus.
#[derive(Clone, Debug, PartialEq)]
pub struct BusSettings {
    /// The servos' ids, in finger order.
    pub ids: Vec<u8>,
    /// The Model Number they report.
    pub model_number: u16,
    /// Their Current Limit (38) at power-on (current units; 1193 on the XM430-W350).
    pub current_limit: u16,
    /// Hardware Error Status bits to raise on one servo from a time: (bits, id, s).
    pub hardware_error_at: Option<(u8, u8, f64)>,
}

impl BusSettings {
    /// Two XM430-W350 servos, ids 1 and 2, no hardware error.
    pub fn xm430_pair() -> BusSettings {
        BusSettings {
            ids: vec![1, 2],
            model_number: 1020,
            current_limit: 1193,
            hardware_error_at: None,
        }
    }
}

/// The emulated bus with the hand behind it.
struct Emulator<'a> {
    config: &'a EmulatorConfig,
    /// The configuration's calibration with the hand's own transmissions D_i, as the HIL unit
    /// takes its parameters D[i].
    calibration: Calibration,
    units: DynamixelCalibration,
    settings: &'a BusSettings,
    hand: EmulatedHand,
    bus: ServoBus,
    /// Goal Currents written since the last torque command of the whole hand.
    goals: GoalWrites,
    /// Torque Enable of each servo after the previous instruction.
    torque: Vec<bool>,
    /// Emulator clock: periods advanced x period (µs).
    board_time_us: u64,
    /// Torque commands of the whole hand received: the host's exchange count.
    commands: u32,
    /// Sync Reads received, which fault injection counts.
    sync_reads: u32,
    hardware_error_raised: bool,
    stall_reported: bool,
    delay_reported: bool,
    /// Status packets waiting for their send times.
    outgoing: Outgoing<MAX_PACKET_LENGTH>,
    /// The answers of the instruction being executed (kept to reuse its allocation).
    answers: Vec<Answer>,
    report: EmulatorReport,
}

fn micros(seconds: f64) -> u64 {
    (seconds * 1e6).round().max(0.0) as u64
}

impl<'a> Emulator<'a> {
    fn new(
        config: &'a EmulatorConfig,
        settings: &'a BusSettings,
    ) -> Result<Emulator<'a>, EmulatorError> {
        let units = config.calibration.dynamixel.clone().ok_or_else(|| {
            EmulatorError::Invalid("the calibration has no [dynamixel] section".into())
        })?;
        if settings.ids.len() != config.calibration.finger_count {
            return Err(EmulatorError::Invalid(format!(
                "{} servo ids for {} fingers",
                settings.ids.len(),
                config.calibration.finger_count
            )));
        }
        let faults = &config.faults;
        if faults.drop_every == Some(0) || faults.corrupt_crc_every == Some(0) {
            return Err(EmulatorError::Invalid(
                "drop and corrupt intervals must be >= 1 sync read".into(),
            ));
        }
        let servos = settings
            .ids
            .iter()
            .map(|&id| Servo::new(id, settings.model_number, settings.current_limit))
            .collect();
        let mut calibration = config.calibration.clone();
        for (transmission, finger) in calibration
            .transmission
            .iter_mut()
            .zip(&config.parameters.fingers)
        {
            *transmission = finger.transmission;
        }
        let mut emulator = Emulator {
            config,
            calibration,
            units,
            settings,
            hand: EmulatedHand::new(config)?,
            bus: ServoBus { servos },
            goals: GoalWrites::default(),
            torque: vec![false; settings.ids.len()],
            board_time_us: 0,
            commands: 0,
            sync_reads: 0,
            hardware_error_raised: false,
            stall_reported: false,
            delay_reported: false,
            outgoing: Outgoing::default(),
            answers: Vec::new(),
            report: EmulatorReport::default(),
        };
        emulator.measure();
        Ok(emulator)
    }

    fn event(&mut self, event: EmulatorEvent, events: &mut dyn FnMut(&EmulatorEvent)) {
        events(&event);
        if self.report.events.len() < REPORT_EVENT_LIMIT {
            self.report.events.push(event);
        }
    }

    /// One period: the driven currents into the hand, the hand advanced, its motion back into
    /// the servos; in real time the Bus Watchdogs; the injected hardware error when due.
    fn advance_period(&mut self, events: &mut dyn FnMut(&EmulatorEvent)) {
        let mut driven = false;
        for (finger, servo) in self.bus.servos.iter().enumerate() {
            let current = f64::from(servo.drive_current()) * self.units.current_unit;
            driven |= servo.torque_enabled();
            let torque = self.calibration.torque_for_current(finger, current);
            self.hand.set_torque(finger, torque);
        }
        // The servos drive what they drive; a shut-down servo's current is already 0.
        self.hand.advance(driven, true);
        self.board_time_us += self.config.period.as_micros() as u64;
        if self.config.mode == Mode::RealTime {
            for index in 0..self.bus.servos.len() {
                if self.bus.servos[index].check_bus_watchdog(self.board_time_us) {
                    let id = self.bus.servos[index].id;
                    let board_time_us = self.board_time_us;
                    self.event(
                        EmulatorEvent::BusWatchdogTripped { id, board_time_us },
                        events,
                    );
                }
            }
        }
        self.inject_hardware_error(events);
        self.measure();
        self.note_torque(events);
    }

    fn inject_hardware_error(&mut self, events: &mut dyn FnMut(&EmulatorEvent)) {
        let Some((bits, id, at)) = self.settings.hardware_error_at else {
            return;
        };
        if self.hardware_error_raised || self.board_time_us < micros(at) {
            return;
        }
        self.hardware_error_raised = true;
        if let Some(servo) = self.bus.servos.iter_mut().find(|servo| servo.id == id) {
            servo.raise_hardware_error(bits);
        }
        let (sequence, board_time_us) = (self.commands, self.board_time_us);
        self.event(
            EmulatorEvent::FaultInjected {
                fault: "hardware-error",
                sequence,
                board_time_us,
            },
            events,
        );
    }

    /// The hand's motion into each servo's Present Current, Velocity and Position.
    fn measure(&mut self) {
        let calibration = &self.calibration;
        for (finger, servo) in self.bus.servos.iter_mut().enumerate() {
            let truth = self.hand.finger(finger);
            let position = calibration.encoder_counts(finger, truth.position);
            // Joint rate phi' = x'/D (rad/s) in rev/min units of the servo.
            let joint_rate =
                calibration.axis_sign[finger] * truth.velocity / calibration.transmission[finger];
            let velocity = (joint_rate * 60.0 / std::f64::consts::TAU / self.units.velocity_unit)
                .round() as i32;
            servo.set_present(servo.drive_current(), velocity, position);
        }
    }

    /// Events for the servos whose Torque Enable changed, and the safe stop once every servo's
    /// torque is off again after it had been on.
    fn note_torque(&mut self, events: &mut dyn FnMut(&EmulatorEvent)) {
        let was_on = self.torque.iter().any(|&on| on);
        for index in 0..self.bus.servos.len() {
            let enabled = self.bus.servos[index].torque_enabled();
            if enabled != self.torque[index] {
                self.torque[index] = enabled;
                let id = self.bus.servos[index].id;
                let board_time_us = self.board_time_us;
                self.event(
                    EmulatorEvent::TorqueEnable {
                        id,
                        enabled,
                        board_time_us,
                    },
                    events,
                );
            }
        }
        if was_on && self.torque.iter().all(|&on| !on) {
            let (sequence, board_time_us) = (self.commands, self.board_time_us);
            self.event(
                EmulatorEvent::SafeStopReceived {
                    sequence,
                    board_time_us,
                },
                events,
            );
        }
    }

    /// An instruction packet from the host: executed, answered after the servos' Return Delay
    /// Times, and in lockstep one period when it completes a torque command of the whole hand.
    fn instruction(
        &mut self,
        packet: &Packet,
        now: Instant,
        events: &mut dyn FnMut(&EmulatorEvent),
    ) {
        let mut answers = std::mem::take(&mut self.answers);
        answers.clear();
        let goals = self.bus.execute(packet, self.board_time_us, &mut |answer| {
            answers.push(answer)
        });
        self.note_torque(events);
        self.goals = self.goals.union(goals);
        if self.settings.ids.iter().all(|&id| self.goals.contains(id)) {
            self.goals = GoalWrites::default();
            self.commands += 1;
            self.report.commands = self.commands;
            if self.config.mode == Mode::Lockstep {
                self.advance_period(events);
            }
        }
        self.answer(packet.instruction, &answers, now, events);
        self.answers = answers;
    }

    /// Queues the status packets of one instruction, one servo after the other, or by fault
    /// injection drops, corrupts, delays or withholds them.
    fn answer(
        &mut self,
        instruction: u8,
        answers: &[Answer],
        now: Instant,
        events: &mut dyn FnMut(&EmulatorEvent),
    ) {
        if answers.is_empty() {
            return;
        }
        let faults = self.config.faults;
        let (sequence, board_time_us) = (self.commands, self.board_time_us);
        let mut inject = |emulator: &mut Emulator, fault| {
            emulator.event(
                EmulatorEvent::FaultInjected {
                    fault,
                    sequence,
                    board_time_us,
                },
                events,
            )
        };
        if faults
            .stall_after
            .is_some_and(|after| board_time_us >= micros(after))
        {
            if !self.stall_reported {
                self.stall_reported = true;
                inject(self, "stall");
            }
            return;
        }
        let mut corrupt = false;
        if instruction == instruction::SYNC_READ {
            self.sync_reads += 1;
            let count = self.sync_reads;
            if faults.drop_every.is_some_and(|every| count % every == 0) {
                inject(self, "drop");
                return;
            }
            corrupt = faults
                .corrupt_crc_every
                .is_some_and(|every| count % every == 0);
            if corrupt {
                inject(self, "corrupt-crc");
            }
        }
        let mut due = now;
        if let Some(delay) = faults.delay {
            if !self.delay_reported {
                self.delay_reported = true;
                inject(self, "delay");
            }
            due += delay;
        }
        for (index, answer) in answers.iter().enumerate() {
            due += Duration::from_micros(answer.return_delay_us);
            let mut bytes = [0; MAX_PACKET_LENGTH];
            let length = answer.packet.encode(&mut bytes);
            if corrupt && index + 1 == answers.len() {
                bytes[length - 1] ^= 0xA5;
            }
            self.outgoing.push(due, bytes, length);
        }
    }

    /// Whether the injected close is due.
    fn closing(&self) -> bool {
        self.config
            .faults
            .close_at
            .is_some_and(|at| self.board_time_us >= micros(at))
    }
}

/// Runs the emulated bus on `link` until `stop` is set or the injected close; a link failure
/// ends it with an error. `events` sees each event as it happens.
pub fn run(
    config: &EmulatorConfig,
    settings: &BusSettings,
    link: Link,
    stop: &AtomicBool,
    events: &mut dyn FnMut(&EmulatorEvent),
) -> Result<EmulatorReport, EmulatorError> {
    let mut emulator = Emulator::new(config, settings)?;
    let Link {
        reader, mut writer, ..
    } = link;
    let mut receiver = FrameReceiver::with_deframer(reader, PacketDeframer::default());
    let mut clock = EmulatorClock::new(config);
    while !stop.load(Ordering::Relaxed) && !emulator.closing() {
        let now = Instant::now();
        if clock.tick_due(now) {
            emulator.advance_period(events);
            continue;
        }
        let due = emulator.outgoing.next_due();
        match receiver.receive(clock.receive_deadline(now, due))? {
            None => {}
            // Status packets are the servos' own (an echo); a broken packet is not answered.
            Some(Ok(packet)) if packet.instruction != instruction::STATUS => {
                emulator.instruction(&packet, Instant::now(), events)
            }
            Some(_) => emulator.report.rejected_frames += 1,
        }
        emulator.outgoing.flush(writer.as_mut(), Instant::now())?;
    }
    if !stop.load(Ordering::Relaxed) {
        let board_time_us = emulator.board_time_us;
        emulator.event(EmulatorEvent::LinkClosed { board_time_us }, events);
    }
    Ok(emulator.report)
}

/// The bit of a `--hardware-error` name, or a message listing the names.
pub fn hardware_error_bit(name: &str) -> Result<u8, String> {
    hardware_error::from_name(name).ok_or_else(|| {
        let known: Vec<&str> = hardware_error::NAMES
            .iter()
            .map(|(_, name)| *name)
            .collect();
        format!(
            "unknown hardware error {name:?}: one of {}",
            known.join(", ")
        )
    })
}
