//! [`DynamixelDriver`]: the HIL unit's [`HandDriver`] over a Dynamixel Protocol 2.0 bus, one
//! X-series servo per finger in current control.
//!
//! Start-up: the period check ([`super::timing`]), then per servo a ping (the Model Number
//! against the calibration's), Torque Enable 0, Bus Watchdog 0 (clears a trip of an earlier
//! session), Return Delay Time 0, Operating Mode 0 (current control), Goal Current 0 and a read
//! of its Current Limit (38), each write answered and checked; then the measured round trip of
//! a Sync Read. The first driven exchange enables torque and arms each servo's Bus Watchdog.
//!
//! Each period: a Sync Write of the Goal Currents (no answer), then a Sync Read of Present
//! Current, Velocity and Position (one status packet per servo, in finger order). A status
//! packet with the Alert bit makes the driver read that servo's Hardware Error Status and fail
//! with its named bits; any other error number fails with its name.

use std::f64::consts::TAU;
use std::sync::Arc;
use std::time::{Duration, Instant};

use super::bus::{read_packet, receive_status, signed_value, transact, write_packet, BusLine};
use super::control_table::{
    hardware_error, status_error, BUS_WATCHDOG, BUS_WATCHDOG_MAX, BUS_WATCHDOG_UNIT_MS,
    CURRENT_CONTROL_MODE, CURRENT_LIMIT, GOAL_CURRENT, HARDWARE_ERROR_STATUS, OPERATING_MODE,
    PRESENT_BLOCK, RETURN_DELAY_TIME, TORQUE_ENABLE,
};
use super::packet::{instruction, Packet, PacketDeframer, BROADCAST_ID};
use super::timing::check_period;
use crate::calibration::{Calibration, DynamixelCalibration};
use crate::driver::{
    commanded_fingers, DriverConfig, DriverError, FingerMeasurement, HandDriver, HandReading,
    HostEvent, SafeStopReason, SafeStopSender,
};
use crate::lock::HostLock;
use crate::protocol::{BoardStatus, MAX_FINGERS};
use crate::telemetry::Telemetry;
use crate::transport::{open_serial, Device, FrameReceiver};

/// Sync Reads timed at start-up for the round trip.
const ROUND_TRIP_SAMPLES: usize = 5;

/// Models of the X series by Model Number, for messages.
const KNOWN_MODELS: [(u16, &str); 8] = [
    (1000, "XH430-W210"),
    (1010, "XH430-W350"),
    (1020, "XM430-W350"),
    (1030, "XM430-W210"),
    (1060, "XL430-W250"),
    (1120, "XM540-W270"),
    (1130, "XM540-W150"),
    (1190, "XL330-M077"),
];

fn model_name(model_number: u16) -> String {
    match KNOWN_MODELS
        .iter()
        .find(|(number, _)| *number == model_number)
    {
        Some((_, name)) => format!("{model_number} ({name})"),
        None => model_number.to_string(),
    }
}

/// [`HandDriver`] over a Dynamixel bus.
pub struct DynamixelDriver {
    receiver: FrameReceiver<PacketDeframer>,
    line: Arc<BusLine>,
    stop: SafeStopSender,
    device: String,
    calibration: Calibration,
    units: DynamixelCalibration,
    config: DriverConfig,
    /// Each servo's Current Limit (38) (A).
    servo_limits: Vec<f64>,
    /// The Bus Watchdog setting armed with torque (units of 20 ms).
    bus_watchdog: u8,
    /// The median round trip of the start-up Sync Reads.
    startup_round_trip: Duration,
    torque_enabled: bool,
    sequence: u32,
    /// Driven exchanges so far: the servos send no time, so a reading is timed at its count of
    /// periods (one exchange per period, paced by the host in real time, one period each in
    /// lockstep), which the estimate's differences need.
    driven_periods: u32,
    /// Last, so dropped last: the bus stays this host's until the link is closed.
    _lock: HostLock,
}

impl DynamixelDriver {
    /// Opens the bus of `device` (a [`Device::Dynamixel`]), checks each servo against the
    /// calibration and configures it for current control, torque still off.
    pub fn connect(
        device: &Device,
        calibration: Calibration,
        config: DriverConfig,
        telemetry: Option<Telemetry>,
    ) -> Result<DynamixelDriver, DriverError> {
        let name = device.to_string();
        let startup = |problem: String| DriverError::Startup {
            device: name.clone(),
            problem,
        };
        let Device::Dynamixel { path, baud, ids } = device else {
            return Err(startup("not a dynamixel: device".into()));
        };
        if telemetry.is_some() {
            return Err(startup(
                "telemetry_file: the dynamixel backend records no telemetry yet; leave it empty"
                    .into(),
            ));
        }
        let units = calibration.dynamixel.clone().ok_or_else(|| {
            startup("the calibration has no [dynamixel] section (model_number, current_unit, velocity_unit)".into())
        })?;
        if ids.len() != calibration.finger_count {
            return Err(startup(format!(
                "{} servo ids for the calibration's {} fingers",
                ids.len(),
                calibration.finger_count
            )));
        }
        check_period(ids.len(), *baud, config.period)
            .map_err(|error| startup(error.to_string()))?;
        let lock = HostLock::acquire(device)?;
        let link = open_serial(path, *baud, config.write_timeout).map_err(|source| {
            DriverError::Transport {
                device: name.clone(),
                source,
            }
        })?;
        let line = BusLine::new(link.writer, ids.clone(), name.clone());
        let mut receiver = FrameReceiver::with_deframer(link.reader, PacketDeframer::default());
        let mut servo_limits = Vec::with_capacity(ids.len());
        for &id in ids {
            let limit = configure(&line, &mut receiver, id, &units, config.handshake_timeout)?;
            servo_limits.push(limit);
        }
        let bus_watchdog = bus_watchdog_units(config.board_watchdog);
        let stop = SafeStopSender::new(line.clone());
        let mut driver = DynamixelDriver {
            receiver,
            line,
            stop,
            device: name,
            calibration,
            units,
            config,
            servo_limits,
            bus_watchdog,
            startup_round_trip: Duration::ZERO,
            torque_enabled: false,
            sequence: 0,
            driven_periods: 0,
            _lock: lock,
        };
        driver.time_round_trip()?;
        Ok(driver)
    }

    /// Times a few Sync Reads; refuses a bus whose round trip is longer than the period.
    fn time_round_trip(&mut self) -> Result<(), DriverError> {
        let mut samples = [Duration::ZERO; ROUND_TRIP_SAMPLES];
        for sample in &mut samples {
            let sent = self.line.send(&self.sync_read_packet())?;
            self.receive_present(sent, &mut [FingerMeasurement::default(); MAX_FINGERS])?;
            *sample = sent.elapsed();
        }
        samples.sort();
        self.startup_round_trip = samples[ROUND_TRIP_SAMPLES / 2];
        if self.startup_round_trip > self.config.period {
            return Err(DriverError::Startup {
                device: self.device.clone(),
                problem: format!(
                    "a Sync Read of {} servos takes {:?} (median of {ROUND_TRIP_SAMPLES}), longer \
                     than the {:?} period: set the USB adapter's latency timer to 1 ms \
                     (/sys/bus/usb-serial/devices/ttyUSB*/latency_timer), raise the baud rate or \
                     lengthen the period",
                    self.line.ids().len(),
                    self.startup_round_trip,
                    self.config.period
                ),
            });
        }
        Ok(())
    }

    fn sync_read_packet(&self) -> Packet {
        let mut packet = Packet::new(BROADCAST_ID, instruction::SYNC_READ);
        let ids = self.line.ids();
        let mut parameters = [0u8; 4 + MAX_FINGERS];
        parameters[..2].copy_from_slice(&PRESENT_BLOCK.address.to_le_bytes());
        parameters[2..4].copy_from_slice(&PRESENT_BLOCK.size.to_le_bytes());
        parameters[4..4 + ids.len()].copy_from_slice(ids);
        // 4 + at most MAX_FINGERS bytes always fit.
        let _ = packet.push(&parameters[..4 + ids.len()]);
        packet
    }

    /// The first driven exchange: torque on and each Bus Watchdog armed, every write answered.
    fn enable(&mut self) -> Result<(), DriverError> {
        let timeout = self.config.reply_timeout;
        for index in 0..self.line.ids().len() {
            let id = self.line.ids()[index];
            for (entry, value, what) in [
                (TORQUE_ENABLE, 1, "Torque Enable (64) = 1"),
                (
                    BUS_WATCHDOG,
                    i32::from(self.bus_watchdog),
                    "the Bus Watchdog (98)",
                ),
            ] {
                let packet = write_packet(id, entry, value);
                transact(&self.line, &mut self.receiver, &packet, timeout, what)?;
            }
        }
        self.torque_enabled = true;
        Ok(())
    }

    /// The Sync Read's answers into `fingers`: one status packet per servo, in finger order.
    fn receive_present(
        &mut self,
        sent: Instant,
        fingers: &mut [FingerMeasurement; MAX_FINGERS],
    ) -> Result<(), DriverError> {
        let deadline = sent + self.config.reply_timeout;
        let sequence = self.sequence;
        for (finger, measurement) in fingers.iter_mut().enumerate().take(self.line.ids().len()) {
            let id = self.line.ids()[finger];
            let status = receive_status(&mut self.receiver, deadline, &self.device, id, sequence)?
                .ok_or(DriverError::Timeout {
                    sequence,
                    waited: self.config.reply_timeout,
                })?;
            if status.error & status_error::ALERT != 0 {
                return Err(self.hardware_fault(id));
            }
            if status.error != 0 {
                return Err(self.drive_fault(
                    id,
                    format!(
                        "answered the Sync Read with {}",
                        status_error::name(status.error)
                    ),
                ));
            }
            let data = status.data();
            if data.len() != usize::from(PRESENT_BLOCK.size) {
                return Err(DriverError::InvalidReply {
                    sequence,
                    problem: "status packet of another length than the Sync Read's",
                });
            }
            // The length was checked: each field decodes.
            let value = |range: std::ops::Range<usize>| signed_value(&data[range]).unwrap_or(0);
            self.convert(finger, value(0..2), value(2..6), value(6..10), measurement);
        }
        Ok(())
    }

    /// Present Current (current units), Velocity (velocity units) and Position (counts) of
    /// `finger` in SI units.
    fn convert(
        &self,
        finger: usize,
        current: i32,
        velocity: i32,
        position: i32,
        measurement: &mut FingerMeasurement,
    ) {
        let calibration = &self.calibration;
        let sign = calibration.axis_sign[finger];
        measurement.position = calibration.finger_position(finger, position);
        // rev/min at the joint, times D: fingertip velocity along +x (m/s).
        let joint_rate = f64::from(velocity) * self.units.velocity_unit * TAU / 60.0;
        measurement.velocity = Some(sign * joint_rate * calibration.transmission[finger]);
        let amperes = f64::from(current) * self.units.current_unit;
        measurement.motor_torque = Some(calibration.torque_for_current(finger, amperes));
    }

    fn drive_fault(&self, id: u8, problem: String) -> DriverError {
        DriverError::DriveFault {
            device: self.device.clone(),
            drive: format!("id {id}"),
            problem,
        }
    }

    /// A servo raised its Alert bit: its Hardware Error Status, named (the servo has shut its
    /// torque off by itself).
    fn hardware_fault(&mut self, id: u8) -> DriverError {
        let packet = read_packet(id, HARDWARE_ERROR_STATUS);
        let timeout = self.config.reply_timeout;
        let what = "the read of Hardware Error Status (70)";
        let problem = match transact(&self.line, &mut self.receiver, &packet, timeout, what) {
            Ok(status) => match status.data() {
                [bits] => format!(
                    "Hardware Error Status {bits:#04x}: {} (the servo shut its torque off)",
                    hardware_error::describe(*bits)
                ),
                _ => "the Alert bit is set; Hardware Error Status could not be read".into(),
            },
            Err(error) => format!("the Alert bit is set; {error}"),
        };
        self.drive_fault(id, problem)
    }

    /// One period: `torques` (N m) as Goal Currents with `drive`, then the Sync Read.
    fn exchange_with(&mut self, torques: &[f64], drive: bool) -> Result<HandReading, DriverError> {
        let count = self.calibration.finger_count;
        let limits = &self.servo_limits;
        let mut fingers = commanded_fingers(&self.calibration, torques, |finger| limits[finger])?;
        let mut goals = [0i32; MAX_FINGERS];
        for (goal, finger) in goals.iter_mut().zip(&mut fingers[..count]) {
            // Whole units; the current reported is the one actually sent.
            let units = (finger.current / self.units.current_unit).round();
            *goal = units as i32;
            finger.current = units * self.units.current_unit;
        }
        // A stop already sent is latched: this session drives nothing more.
        let drive = drive && !self.stop.sent();
        self.sequence += 1;
        if drive {
            // Torque on at Goal Current 0 (start-up wrote it), then this period's goals.
            if !self.torque_enabled {
                self.enable()?;
            }
            self.line.sync_write(GOAL_CURRENT, &goals[..count])?;
            self.driven_periods += 1;
        }
        let sent = self.line.send(&self.sync_read_packet())?;
        self.receive_present(sent, &mut fingers)?;
        let mut status = 0;
        if drive && self.torque_enabled {
            status |= BoardStatus::DRIVERS_ENABLED;
        }
        if self.stop.sent() {
            status |= BoardStatus::STOP_LATCHED;
        }
        Ok(HandReading::of_drives(
            self.sequence,
            self.driven_periods,
            self.config.period,
            status,
            sent,
            &fingers[..count],
        ))
    }
}

/// Bus Watchdog units (20 ms) for the host's board watchdog: rounded up, 1 to 127 (2.54 s).
fn bus_watchdog_units(timeout: Duration) -> u8 {
    let units = timeout
        .as_millis()
        .div_ceil(u128::from(BUS_WATCHDOG_UNIT_MS));
    units.clamp(1, u128::from(BUS_WATCHDOG_MAX)) as u8
}

/// Start-up of servo `id`: ping and Model Number, then torque off, Bus Watchdog cleared, no
/// Return Delay Time, current control, Goal Current 0; returns its Current Limit (A).
fn configure(
    line: &BusLine,
    receiver: &mut FrameReceiver<PacketDeframer>,
    id: u8,
    units: &DynamixelCalibration,
    timeout: Duration,
) -> Result<f64, DriverError> {
    let ping = transact(
        line,
        receiver,
        &Packet::new(id, instruction::PING),
        timeout,
        "a ping",
    )?;
    let model = match ping.data() {
        [low, high, ..] => u16::from_le_bytes([*low, *high]),
        _ => {
            return Err(DriverError::Startup {
                device: line.device().to_owned(),
                problem: format!("id {id} answered the ping without its Model Number"),
            })
        }
    };
    if model != units.model_number {
        return Err(DriverError::Startup {
            device: line.device().to_owned(),
            problem: format!(
                "id {id} is model {}, the calibration is for model {}",
                model_name(model),
                model_name(units.model_number)
            ),
        });
    }
    for (entry, value, what) in [
        (TORQUE_ENABLE, 0, "Torque Enable (64) = 0"),
        (BUS_WATCHDOG, 0, "Bus Watchdog (98) = 0"),
        (RETURN_DELAY_TIME, 0, "Return Delay Time (9) = 0"),
        (
            OPERATING_MODE,
            i32::from(CURRENT_CONTROL_MODE),
            "Operating Mode (11) = current control",
        ),
        (GOAL_CURRENT, 0, "Goal Current (102) = 0"),
    ] {
        transact(
            line,
            receiver,
            &write_packet(id, entry, value),
            timeout,
            what,
        )?;
    }
    let what = "the read of Current Limit (38)";
    let limit = transact(
        line,
        receiver,
        &read_packet(id, CURRENT_LIMIT),
        timeout,
        what,
    )?;
    let limit = signed_value(limit.data()).ok_or_else(|| DriverError::Startup {
        device: line.device().to_owned(),
        problem: format!("id {id} answered {what} with {} bytes", limit.data().len()),
    })?;
    Ok(f64::from(limit) * units.current_unit)
}

impl HandDriver for DynamixelDriver {
    fn describe(&self) -> String {
        format!(
            "{}: {} servos of model {}, Bus Watchdog {} ms, start-up Sync Read round trip {:?}",
            self.device,
            self.line.ids().len(),
            model_name(self.units.model_number),
            u64::from(self.bus_watchdog) * BUS_WATCHDOG_UNIT_MS,
            self.startup_round_trip
        )
    }

    fn finger_count(&self) -> usize {
        self.calibration.finger_count
    }

    fn exchange(&mut self, torques: &[f64]) -> Result<HandReading, DriverError> {
        self.exchange_with(torques, true)
    }

    fn read_disabled(&mut self) -> Result<HandReading, DriverError> {
        let zeros = [0.0; MAX_FINGERS];
        self.exchange_with(&zeros[..self.calibration.finger_count], false)
    }

    fn safe_stop(&mut self, reason: SafeStopReason) -> Result<(), DriverError> {
        self.stop.send(reason)
    }

    /// No telemetry on this backend (connect refuses a telemetry file): nothing to record.
    fn record_event(&mut self, _event: HostEvent, _text: &str) -> Result<(), DriverError> {
        Ok(())
    }

    fn safe_stop_sender(&self) -> SafeStopSender {
        self.stop.clone()
    }
}
