//! [`connect()`]: the backend a [`Device`] names, opened and started. It stands beside the
//! driver layer, not in it, because it knows every backend and every backend is built on the
//! driver layer.

use crate::calibration::Calibration;
use crate::canopen::{CanopenDriver, SocketcanDriver};
use crate::driver::{BoardDriver, DriverConfig, DriverError, HandDriver};
use crate::dynamixel::driver::DynamixelDriver;
use crate::telemetry::Telemetry;
use crate::transport::Device;

/// Opens the backend `device` names, starts it (handshake, or the drives' start-up) and checks
/// the hand against the calibration and `config`.
pub fn connect(
    device: &Device,
    calibration: Calibration,
    config: DriverConfig,
    telemetry: Option<Telemetry>,
) -> Result<Box<dyn HandDriver>, DriverError> {
    if let Some(motors) = device.motor_count() {
        if motors != calibration.finger_count {
            return Err(DriverError::Startup {
                device: device.to_string(),
                problem: format!(
                    "the device string names {motors} motors, the calibration has {} fingers",
                    calibration.finger_count
                ),
            });
        }
    }
    match device {
        Device::Serial { .. } | Device::Udp { .. } => Ok(Box::new(BoardDriver::connect(
            device,
            calibration,
            config,
            telemetry,
        )?)),
        Device::Dynamixel { .. } => Ok(Box::new(DynamixelDriver::connect(
            device,
            calibration,
            config,
            telemetry,
        )?)),
        Device::CanopenSlcan { .. } | Device::CanopenSocketcan { .. } if telemetry.is_some() => {
            Err(DriverError::Startup {
                device: device.to_string(),
                problem: "telemetry_file: the CANopen backends record no telemetry yet; leave it \
                          empty"
                    .into(),
            })
        }
        Device::CanopenSlcan { .. } => Ok(Box::new(CanopenDriver::connect(
            device,
            calibration,
            config,
        )?)),
        Device::CanopenSocketcan { .. } => Ok(Box::new(SocketcanDriver::connect(
            device,
            calibration,
            config,
        )?)),
    }
}
