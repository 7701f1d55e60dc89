//! The host's start-up of the drives: the channel opened at the bitrate, every node reset by
//! NMT and its boot-up awaited (a missing node is named), each drive checked (device type,
//! cyclic synchronous torque supported, rated torque as calibrated) and configured (mode 10,
//! max torque from the current limit, heartbeat consumer of the host and producer), then
//! started (NMT operational) and switched on (SWITCHED ON, torque off until the first enabled
//! exchange).

use std::marker::PhantomData;
use std::time::Duration;

use super::dictionary::{object, DRIVE_PROFILE, SUPPORTS_CYCLIC_SYNCHRONOUS_TORQUE};
use super::frame::{CanFrame, Service, NMT_COB_ID};
use super::port::CanWire;
use super::port::Port;
use super::state::{
    PowerState, CONTROL_FAULT_RESET, CONTROL_SHUTDOWN, CONTROL_SWITCH_ON, NMT_RESET_COMMUNICATION,
    NMT_START,
};
use crate::calibration::{Calibration, CanopenCalibration};
use crate::driver::DriverError;

/// The host's node id: the producer of the heartbeat the drives consume (0x700 + 0x7F).
pub const HOST_NODE_ID: u8 = 0x7F;

/// What start-up needs to know.
pub struct Startup<'a, W: CanWire> {
    /// The CAN bitrate (bit/s): SLCAN's to set, SocketCAN's as assumed for the messages.
    pub bitrate: u32,
    /// The node ids, in finger order.
    pub nodes: &'a [u8],
    /// The hand's calibration.
    pub calibration: &'a Calibration,
    /// Its CANopen section.
    pub canopen: &'a CanopenCalibration,
    /// Bound on each answer.
    pub timeout: Duration,
    /// Bound on the boot-up frames after the NMT reset (a drive takes longer to reset its
    /// communication than to answer an SDO).
    pub boot_timeout: Duration,
    /// The drives' heartbeat consumer time: a drive stops when the host is silent this long.
    pub consumer: Duration,
    /// The drives' heartbeat producer time.
    pub producer: Duration,
    /// The link's wire.
    pub wire: PhantomData<fn() -> W>,
}

fn failed<W: CanWire>(port: &Port<W>, problem: String) -> DriverError {
    DriverError::Startup {
        device: port.device.clone(),
        problem,
    }
}

fn nmt(command: u8, node: u8) -> CanFrame {
    CanFrame::new(NMT_COB_ID, &[command, node]).unwrap_or_else(|| unreachable!())
}

impl<W: CanWire> Startup<'_, W> {
    /// Runs the whole start-up.
    pub fn run(&self, port: &mut Port<W>) -> Result<(), DriverError> {
        W::open_channel(port, self.bitrate, self.timeout)?;
        self.boot(port)?;
        for (finger, &node) in self.nodes.iter().enumerate() {
            self.check(port, finger, node)?;
            self.configure(port, finger, node)?;
        }
        self.switch_on(port)
    }

    /// NMT reset communication to each node, then every boot-up frame.
    fn boot(&self, port: &mut Port<W>) -> Result<(), DriverError> {
        let mut frames = Vec::with_capacity(self.nodes.len());
        frames.extend(
            self.nodes
                .iter()
                .map(|&node| nmt(NMT_RESET_COMMUNICATION, node)),
        );
        let mut heard = vec![false; self.nodes.len()];
        let done = port.request(&frames, self.boot_timeout, |frame| {
            let Service::Heartbeat(node) = frame.service() else {
                return None;
            };
            if frame.data() == [0x00] {
                if let Some(at) = self.nodes.iter().position(|&known| known == node) {
                    heard[at] = true;
                }
            }
            heard.iter().all(|&heard| heard).then_some(Ok(()))
        })?;
        if done.is_none() {
            let missing: Vec<String> = self
                .nodes
                .iter()
                .zip(&heard)
                .filter(|(_, heard)| !**heard)
                .map(|(node, _)| node.to_string())
                .collect();
            return Err(failed(
                port,
                format!(
                    "node {} sent no boot-up within {:?} of its NMT reset: is the drive powered, \
                     on this bus at {} bit/s, with that node id?",
                    missing.join(", node "),
                    self.boot_timeout,
                    self.bitrate
                ),
            ));
        }
        Ok(())
    }

    /// The device type, the supported modes and the rated torque against the calibration.
    fn check(&self, port: &mut Port<W>, finger: usize, node: u8) -> Result<(), DriverError> {
        let device_type = port.read(node, object::DEVICE_TYPE, self.timeout)?;
        let expected = self.canopen.device_type & 0xFFFF;
        if device_type & 0xFFFF != expected {
            return Err(failed(
                port,
                format!(
                    "node {node} has device type 0x{device_type:08X} (profile 0x{:04X}), the \
                     calibration expects profile 0x{expected:04X}{}",
                    device_type & 0xFFFF,
                    if expected == DRIVE_PROFILE {
                        " (a CiA 402 drive)"
                    } else {
                        ""
                    }
                ),
            ));
        }
        let modes = port.read(node, object::SUPPORTED_MODES, self.timeout)?;
        if modes & SUPPORTS_CYCLIC_SYNCHRONOUS_TORQUE == 0 {
            return Err(failed(
                port,
                format!(
                    "node {node} does not support cyclic synchronous torque (0x6502 = \
                     0x{modes:08X}, bit 9 clear)"
                ),
            ));
        }
        let rated = f64::from(port.read(node, object::RATED_TORQUE, self.timeout)?) * 1e-3;
        let calibrated = self.canopen.rated_torque[finger];
        if (rated - calibrated).abs() > 1e-9 + 1e-6 * calibrated.abs() {
            return Err(failed(
                port,
                format!(
                    "node {node} has rated torque 0x6076 = {rated} N m, the calibration says \
                     rated_torque[{}] = {calibrated} N m",
                    finger + 1
                ),
            ));
        }
        Ok(())
    }

    /// Mode 10, max torque, heartbeat consumer and producer.
    fn configure(&self, port: &mut Port<W>, finger: usize, node: u8) -> Result<(), DriverError> {
        let timeout = self.timeout;
        port.write(node, object::MODES_OF_OPERATION, 10, 1, timeout)?;
        let mode = port.read(node, object::MODES_DISPLAY, timeout)?;
        if mode != 10 {
            return Err(failed(
                port,
                format!(
                    "node {node} shows mode {mode} after 0x6060 = 10 (cyclic synchronous torque)"
                ),
            ));
        }
        let limit = max_torque_per_mille(self.calibration, self.canopen, finger);
        port.write(node, object::MAX_TORQUE, u32::from(limit), 2, timeout)?;
        let consumer_ms = self.consumer.as_millis().clamp(1, 0xFFFF) as u32;
        let consumer = u32::from(HOST_NODE_ID) << 16 | consumer_ms;
        port.write(node, object::HEARTBEAT_CONSUMER, consumer, 4, timeout)?;
        let producer_ms = self.producer.as_millis().clamp(1, 0xFFFF) as u32;
        port.write(node, object::HEARTBEAT_PRODUCER, producer_ms, 2, timeout)
    }

    /// NMT start, then shutdown and switch on by SDO (a fault reset first if a drive is in
    /// FAULT); every drive must then show SWITCHED ON.
    fn switch_on(&self, port: &mut Port<W>) -> Result<(), DriverError> {
        let frames: Vec<CanFrame> = self
            .nodes
            .iter()
            .map(|&node| nmt(NMT_START, node))
            .collect();
        port.send(&frames)?;
        for &node in self.nodes {
            let state = self.power_state(port, node)?;
            if state == PowerState::Fault {
                port.write(node, object::CONTROLWORD, 0, 2, self.timeout)?;
                port.write(
                    node,
                    object::CONTROLWORD,
                    u32::from(CONTROL_FAULT_RESET),
                    2,
                    self.timeout,
                )?;
            }
            for command in [CONTROL_SHUTDOWN, CONTROL_SWITCH_ON] {
                port.write(
                    node,
                    object::CONTROLWORD,
                    u32::from(command),
                    2,
                    self.timeout,
                )?;
            }
            let state = self.power_state(port, node)?;
            if state != PowerState::SwitchedOn {
                let code = port.read(node, object::ERROR_CODE, self.timeout)?;
                return Err(failed(
                    port,
                    format!(
                        "node {node} is in {} after shutdown and switch on, not SWITCHED ON \
                         (error code 0x603F = 0x{code:04X})",
                        state.name()
                    ),
                ));
            }
        }
        Ok(())
    }

    fn power_state(&self, port: &mut Port<W>, node: u8) -> Result<PowerState, DriverError> {
        let statusword = port.read(node, object::STATUSWORD, self.timeout)? as u16;
        Ok(PowerState::of_statusword(statusword))
    }
}

/// The drive's max torque 0x6072 (per mille of the rated torque) from the calibration's
/// current limit times the torque constant, so that the drive enforces the host's limit.
pub fn max_torque_per_mille(
    calibration: &Calibration,
    canopen: &CanopenCalibration,
    finger: usize,
) -> u16 {
    let limit = calibration.current_limit[finger] * calibration.torque_constant[finger];
    (limit / canopen.rated_torque[finger] * 1000.0)
        .floor()
        .clamp(0.0, f64::from(i16::MAX)) as u16
}
