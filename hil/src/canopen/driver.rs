//! [`CanDriver`], the drive layer's backend for CiA 402 drives on a CAN link of any
//! [`CanWire`] ([`CanopenDriver`] behind an SLCAN adapter, [`SocketcanDriver`] on a SocketCAN
//! interface): start-up ([`Startup`]), then one exchange per period — an RPDO1 per node
//! (controlword and target torque in per mille of the rated torque), SYNC and the host's
//! heartbeat in one write;
//! a TPDO1 (statusword, position, torque actual) and a TPDO2 (velocity) back from every node —
//! and the safe stop of [`CanopenStopLine`] (quick stop, then disable voltage, by SDO).

use std::marker::PhantomData;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use super::budget;
use super::frame::{rpdo_cob_id, CanFrame, Service, HEARTBEAT_BASE, SYNC_COB_ID};
use super::port::{write_frames, CanopenStopLine, Port};
use super::port::{CanWire, Incoming};
use super::slcan::SlcanDeframer;
use super::socketcan::RecordDeframer;
use super::startup::{max_torque_per_mille, Startup, HOST_NODE_ID};
use super::state::{
    NmtState, PowerState, CONTROL_ENABLE_OPERATION, CONTROL_SWITCH_ON, STATUS_FAULT,
};
use crate::calibration::{Calibration, CanopenCalibration};
use crate::driver::receive::{receive_until, Verdict};
use crate::driver::{
    commanded_fingers, DriverConfig, DriverError, FingerMeasurement, HandDriver, HandReading,
    HostEvent, SafeStopReason, SafeStopSender,
};
use crate::lock::HostLock;
use crate::protocol::{BoardStatus, MAX_FINGERS};
use crate::transport::{Device, FrameReceiver, DEFAULT_CAN_BITRATE};

/// The shortest wait for an adapter's or a drive's answer at start-up (the HIL unit's
/// handshake timeout is its watchdog's, 20 ms by default).
const MINIMUM_ANSWER_TIME: Duration = Duration::from_millis(100);
/// The shortest wait for the boot-up frames after an NMT reset communication.
const MINIMUM_BOOT_TIME: Duration = Duration::from_millis(500);

/// What one period brought back from one node.
#[derive(Clone, Copy, Debug, Default)]
struct NodeReading {
    statusword: u16,
    position: i32,
    torque: i16,
    velocity: i32,
    has_tpdo1: bool,
    has_tpdo2: bool,
}

/// The drive layer's CANopen backend, on the wire `W`.
pub struct CanDriver<W: CanWire> {
    port: Port<W>,
    stop: SafeStopSender,
    nodes: Vec<u8>,
    calibration: Calibration,
    canopen: CanopenCalibration,
    config: DriverConfig,
    /// The max torque per finger (per mille of the rated torque).
    max_torque: [i16; MAX_FINGERS],
    sequence: u32,
    /// Exchanges since each node's last heartbeat, and how many make it lost.
    silent: [u32; MAX_FINGERS],
    heartbeat_limit: u32,
    /// A failed exchange may leave frames in flight: the next one drops them first.
    resynchronise: bool,
    /// The controlword of the last period: a drive samples its statusword at the SYNC, before
    /// it acts on the RPDO that came with it, so a period may still show that command's state.
    previous_controlword: u16,
    /// Last, so dropped last: the adapter stays this host's until the link is closed.
    _lock: HostLock,
}

/// The CANopen backend behind an SLCAN adapter (`canopen-slcan:`).
pub type CanopenDriver = CanDriver<SlcanDeframer>;
/// The CANopen backend on a SocketCAN interface (`canopen-socketcan:`).
pub type SocketcanDriver = CanDriver<RecordDeframer>;

/// The bitrate (bit/s) and the node ids of a CANopen device; None for other devices.
fn can_bus(device: &Device) -> Option<(u32, &[u8])> {
    match device {
        Device::CanopenSlcan { bitrate, nodes, .. } => Some((*bitrate, nodes)),
        // The interface's bitrate is not the host's to know portably: the bus budget assumes
        // classic CAN's highest (docs/hil-drives.md).
        Device::CanopenSocketcan { nodes, .. } => Some((DEFAULT_CAN_BITRATE, nodes)),
        _ => None,
    }
}

fn startup_error(device: &Device, problem: String) -> DriverError {
    DriverError::Startup {
        device: device.to_string(),
        problem,
    }
}

impl<W: CanWire> CanDriver<W> {
    /// Opens the link of `device` (a [`Device::CanopenSlcan`] or [`Device::CanopenSocketcan`],
    /// as `W` speaks), starts and configures every node, and leaves the drives SWITCHED ON
    /// (torque off) with their watchdogs armed.
    pub fn connect(
        device: &Device,
        calibration: Calibration,
        config: DriverConfig,
    ) -> Result<CanDriver<W>, DriverError> {
        let Some((bitrate, nodes)) = can_bus(device).filter(|_| W::speaks(device)) else {
            return Err(startup_error(
                device,
                format!("not a device of {}", W::KIND),
            ));
        };
        let canopen = calibration.canopen.clone().ok_or_else(|| {
            startup_error(device, "the calibration has no [canopen] section".into())
        })?;
        let fingers = calibration.finger_count;
        if nodes.len() != fingers || canopen.rated_torque.len() != fingers {
            return Err(startup_error(
                device,
                format!(
                    "{} node ids and {} rated torques for the calibration's {fingers} fingers",
                    nodes.len(),
                    canopen.rated_torque.len()
                ),
            ));
        }
        let consumer = config.board_watchdog.max(Duration::from_millis(1));
        let producer = (consumer / 2).max(Duration::from_millis(1));
        budget::check(nodes.len(), config.period, producer, bitrate)
            .map_err(|problem| startup_error(device, problem))?;
        let lock = HostLock::acquire(device)?;
        let link = device
            .open(config.write_timeout)
            .map_err(|source| DriverError::Transport {
                device: device.to_string(),
                source,
            })?;
        let writer = Arc::new(Mutex::new(link.writer));
        let mut port = Port {
            receiver: FrameReceiver::with_deframer(link.reader, W::default()),
            writer: Arc::clone(&writer),
            device: device.to_string(),
        };
        let stop = SafeStopSender::new(Arc::new(CanopenStopLine::<W> {
            writer,
            nodes: nodes.to_vec(),
            device: device.to_string(),
            wire: PhantomData,
        }));
        let startup = Startup {
            bitrate,
            nodes,
            calibration: &calibration,
            canopen: &canopen,
            timeout: config.handshake_timeout.max(MINIMUM_ANSWER_TIME),
            boot_timeout: config.handshake_timeout.max(MINIMUM_BOOT_TIME),
            consumer,
            producer,
            wire: PhantomData,
        };
        if let Err(error) = startup.run(&mut port) {
            // A drive configured before the failure must not be left switched on.
            let _ = stop.send(SafeStopReason::Fault);
            return Err(error);
        }
        let mut max_torque = [0; MAX_FINGERS];
        for (finger, limit) in max_torque.iter_mut().enumerate().take(fingers) {
            *limit = max_torque_per_mille(&calibration, &canopen, finger) as i16;
        }
        let periods = producer.as_secs_f64() / config.period.as_secs_f64();
        Ok(CanDriver {
            port,
            stop,
            nodes: nodes.to_vec(),
            calibration,
            canopen,
            config,
            max_torque,
            sequence: 0,
            silent: [0; MAX_FINGERS],
            heartbeat_limit: (3.0 * periods).ceil().max(3.0) as u32,
            resynchronise: false,
            previous_controlword: CONTROL_SWITCH_ON,
            _lock: lock,
        })
    }

    fn drive(&self, finger: usize) -> String {
        format!("node {}", self.nodes[finger])
    }

    /// One period: RPDOs with `controlword` and the torques, SYNC, the host's heartbeat; then
    /// every node's TPDOs.
    fn period(&mut self, torques: &[f64], controlword: u16) -> Result<HandReading, DriverError> {
        let count = self.nodes.len();
        let calibration = &self.calibration;
        let mut fingers = commanded_fingers(calibration, torques, |finger| {
            calibration.current_limit[finger]
        })?;
        let mut frames = [CanFrame::new(0, &[]).unwrap_or_else(|| unreachable!()); MAX_FINGERS + 2];
        for (finger, measurement) in fingers.iter_mut().enumerate().take(count) {
            // The current in per mille of the rated torque, within the drive's max torque; the
            // measurement keeps the current the drive applies.
            let per_mille_per_ampere =
                calibration.torque_constant[finger] / self.canopen.rated_torque[finger] * 1e3;
            let limit = f64::from(self.max_torque[finger]);
            let per_mille = (measurement.current * per_mille_per_ampere)
                .round()
                .clamp(-limit, limit) as i16;
            measurement.current = f64::from(per_mille) / per_mille_per_ampere;
            let mut data = [0u8; 4];
            data[..2].copy_from_slice(&controlword.to_le_bytes());
            data[2..].copy_from_slice(&per_mille.to_le_bytes());
            frames[finger] = frame(rpdo_cob_id(1, self.nodes[finger]), &data);
        }
        frames[count] = frame(SYNC_COB_ID, &[]);
        frames[count + 1] = frame(
            HEARTBEAT_BASE + u16::from(HOST_NODE_ID),
            &[NmtState::Operational.heartbeat_byte()],
        );
        if std::mem::take(&mut self.resynchronise) {
            // What is left of a failed period: dropped unread.
            let device = self.port.device.clone();
            receive_until(&mut self.port.receiver, Instant::now(), &device, |_, _| {
                Verdict::<()>::Skip
            })?;
        }
        self.sequence = self.sequence.wrapping_add(1);
        let sent = write_frames::<W>(&self.port.writer, &self.port.device, &frames[..count + 2])?;
        let readings = self
            .collect(sent)
            .inspect_err(|_| self.resynchronise = true)?;
        let reading = self.measure(sent, controlword, &readings, fingers);
        self.previous_controlword = controlword;
        reading
    }

    /// Receives every node's TPDO1 and TPDO2 of this period, watching EMCY and heartbeats.
    fn collect(&mut self, sent: Instant) -> Result<[NodeReading; MAX_FINGERS], DriverError> {
        let mut readings = [NodeReading::default(); MAX_FINGERS];
        let nodes = &self.nodes;
        let silent = &mut self.silent;
        let sequence = self.sequence;
        let device = self.port.device.clone();
        let complete = receive_until(
            &mut self.port.receiver,
            sent + self.config.reply_timeout,
            &device,
            |_, received| {
                let frame = match W::classify(received) {
                    Incoming::Frame(frame) => frame,
                    Incoming::Refused => {
                        return Verdict::Fail(DriverError::InvalidReply {
                            sequence,
                            problem: "the adapter refused a frame (its transmit buffer is full \
                                      or its channel closed)",
                        })
                    }
                    Incoming::Skip => return Verdict::Skip,
                    Incoming::Malformed(problem) => {
                        return Verdict::Fail(DriverError::InvalidReply { sequence, problem })
                    }
                };
                match judge_frame(&frame, nodes, &mut readings, silent, &device, sequence) {
                    Err(error) => Verdict::Fail(error),
                    Ok(())
                        if readings[..nodes.len()]
                            .iter()
                            .all(|reading| reading.has_tpdo1 && reading.has_tpdo2) =>
                    {
                        Verdict::Accept(())
                    }
                    Ok(()) => Verdict::Skip,
                }
            },
        )?;
        if complete.is_none() {
            return Err(DriverError::Timeout {
                sequence,
                waited: self.config.reply_timeout,
            });
        }
        Ok(readings)
    }

    /// The readings in SI units, after the drives' states and heartbeats are checked.
    fn measure(
        &mut self,
        sent: Instant,
        controlword: u16,
        readings: &[NodeReading; MAX_FINGERS],
        mut fingers: [FingerMeasurement; MAX_FINGERS],
    ) -> Result<HandReading, DriverError> {
        let count = self.nodes.len();
        let mut enabled = true;
        for finger in 0..count {
            self.silent[finger] += 1;
            let reading = &readings[finger];
            let state = PowerState::of_statusword(reading.statusword);
            let expected = commanded_state(controlword);
            let allowed = state == expected || state == commanded_state(self.previous_controlword);
            if reading.statusword & STATUS_FAULT != 0 || !allowed {
                self.resynchronise = true;
                return Err(DriverError::DriveFault {
                    device: self.port.device.clone(),
                    drive: self.drive(finger),
                    problem: format!(
                        "statusword 0x{:04X}: {} where {} was commanded",
                        reading.statusword,
                        state.name(),
                        expected.name()
                    ),
                });
            }
            if self.silent[finger] > self.heartbeat_limit {
                self.resynchronise = true;
                return Err(DriverError::DriveFault {
                    device: self.port.device.clone(),
                    drive: self.drive(finger),
                    problem: format!(
                        "no heartbeat for {} periods (producer time {:?})",
                        self.silent[finger],
                        self.config.board_watchdog / 2
                    ),
                });
            }
            enabled &= state == PowerState::OperationEnabled;
            let calibration = &self.calibration;
            let sign = calibration.axis_sign[finger];
            let measurement = &mut fingers[finger];
            measurement.position = calibration.finger_position(finger, reading.position);
            measurement.velocity = Some(
                sign * f64::from(reading.velocity)
                    * self.canopen.velocity_unit
                    * calibration.transmission[finger],
            );
            measurement.motor_torque =
                Some(sign * f64::from(reading.torque) * 1e-3 * self.canopen.rated_torque[finger]);
        }
        let status = if enabled {
            BoardStatus::DRIVERS_ENABLED
        } else {
            0
        };
        Ok(HandReading::of_drives(
            self.sequence,
            self.sequence,
            self.config.period,
            status,
            sent,
            &fingers[..count],
        ))
    }
}

/// The state a period's controlword commands: OPERATION ENABLED, or SWITCHED ON.
fn commanded_state(controlword: u16) -> PowerState {
    if controlword == CONTROL_ENABLE_OPERATION {
        PowerState::OperationEnabled
    } else {
        PowerState::SwitchedOn
    }
}

fn frame(id: u16, data: &[u8]) -> CanFrame {
    CanFrame::new(id, data).unwrap_or_else(|| unreachable!("id {id:#x}, {} bytes", data.len()))
}

/// One frame of a period: a TPDO stored, an EMCY or a heartbeat out of OPERATIONAL as the
/// drive's fault; anything else is not this period's business.
fn judge_frame(
    frame: &CanFrame,
    nodes: &[u8],
    readings: &mut [NodeReading; MAX_FINGERS],
    silent: &mut [u32; MAX_FINGERS],
    device: &str,
    sequence: u32,
) -> Result<(), DriverError> {
    let finger_of = |node: u8| nodes.iter().position(|&known| known == node);
    let data = frame.data();
    let fault = |finger: usize, problem: String| DriverError::DriveFault {
        device: device.to_owned(),
        drive: format!("node {}", nodes[finger]),
        problem,
    };
    let wrong_length = DriverError::InvalidReply {
        sequence,
        problem: "a TPDO with another length than its mapping",
    };
    match frame.service() {
        Service::Tpdo { number, node } => {
            let Some(finger) = finger_of(node) else {
                return Ok(());
            };
            let reading = &mut readings[finger];
            match (number, data.len()) {
                (1, 8) => {
                    reading.statusword = u16::from_le_bytes([data[0], data[1]]);
                    reading.position = i32::from_le_bytes([data[2], data[3], data[4], data[5]]);
                    reading.torque = i16::from_le_bytes([data[6], data[7]]);
                    reading.has_tpdo1 = true;
                }
                (2, 4) => {
                    reading.velocity = i32::from_le_bytes([data[0], data[1], data[2], data[3]]);
                    reading.has_tpdo2 = true;
                }
                (1 | 2, _) => return Err(wrong_length),
                _ => {}
            }
            Ok(())
        }
        Service::Emergency(node) => match finger_of(node) {
            Some(finger) if data.len() >= 3 && (data[0], data[1]) != (0, 0) => {
                let code = u16::from_le_bytes([data[0], data[1]]);
                Err(fault(
                    finger,
                    format!(
                        "EMCY 0x{code:04X} ({}), error register 0x{:02X}",
                        emergency_meaning(code),
                        data[2]
                    ),
                ))
            }
            _ => Ok(()),
        },
        Service::Heartbeat(node) => {
            let Some(finger) = finger_of(node) else {
                return Ok(());
            };
            silent[finger] = 0;
            match data.first().copied().and_then(NmtState::of_heartbeat) {
                Some(NmtState::Operational) => Ok(()),
                Some(NmtState::BootUp) => {
                    Err(fault(finger, "the drive restarted (boot-up frame)".into()))
                }
                state => Err(fault(
                    finger,
                    format!("the drive left OPERATIONAL (heartbeat: {state:?})"),
                )),
            }
        }
        _ => Ok(()),
    }
}

/// What an EMCY error code's class means (CiA 301's table; the codes the emulator raises by
/// name).
pub fn emergency_meaning(code: u16) -> &'static str {
    match code {
        0x2310 => "continuous over-current",
        0x7305 => "incremental sensor 1 fault",
        0x8130 => "life guard or heartbeat error: the drive lost the host's heartbeat",
        0x8210 => "PDO not processed due to length error",
        0x5441 => "enable input (safe torque off)",
        _ => match code >> 12 {
            0x1 => "generic error",
            0x2 => "current",
            0x3 => "voltage",
            0x4 => "temperature",
            0x5 => "device hardware",
            0x6 => "device software",
            0x7 => "additional modules",
            0x8 => "monitoring (communication)",
            0x9 => "external error",
            _ => "manufacturer-specific or reserved",
        },
    }
}

impl<W: CanWire> HandDriver for CanDriver<W> {
    fn describe(&self) -> String {
        format!("CiA 402 drives behind {} {}", W::KIND, self.port.device)
    }

    fn finger_count(&self) -> usize {
        self.nodes.len()
    }

    fn exchange(&mut self, torques: &[f64]) -> Result<HandReading, DriverError> {
        self.period(torques, CONTROL_ENABLE_OPERATION)
    }

    fn read_disabled(&mut self) -> Result<HandReading, DriverError> {
        let zeros = [0.0; MAX_FINGERS];
        self.period(&zeros[..self.nodes.len()], CONTROL_SWITCH_ON)
    }

    fn safe_stop(&mut self, reason: SafeStopReason) -> Result<(), DriverError> {
        self.stop.send(reason)
    }

    fn record_event(&mut self, _event: HostEvent, _text: &str) -> Result<(), DriverError> {
        // No telemetry file (connect refuses one): faults reach the log.
        Ok(())
    }

    fn safe_stop_sender(&self) -> SafeStopSender {
        self.stop.clone()
    }
}

impl<W: CanWire> Drop for CanDriver<W> {
    fn drop(&mut self) {
        // The session has stopped the drives already (the sender sends once per session).
        let _ = self.stop.send(SafeStopReason::SessionEnd);
        W::close_channel(&mut self.port);
    }
}
