//! Case E's sampled closed loop (Gauss-Seidel at h = T_c, gamma none: the configuration the
//! backends' closed-loop tests compare against) with the simulated hand, the command rounded to
//! a drive's unit, and the drives' units themselves: shared by the floor test and the
//! observer's error test.

#![allow(dead_code)] // Each test file uses its own part of this module.

use std::path::Path;

use softfinger::controller::{ControllerModel, Measurement};
use softfinger::plant::{PlantData, PlantModel};
use softfinger::{ContactLaw, Parameters, Scenario};
use softfinger_hil::calibration::{CIA402_CALIBRATION, XM430_CALIBRATION};
use softfinger_hil::emulator::DEFAULT_SCENARIO;
use softfinger_hil::Calibration;

pub const FINGERS: usize = 2;
/// Periods in case E's 1.6 s.
pub const PERIODS: u32 = 800;

/// Case E's parameters.
pub fn parameters() -> Parameters {
    Scenario::parse(DEFAULT_SCENARIO, Path::new("case-e.toml"))
        .unwrap()
        .parameters
}

/// What a backend does to the command and to the readings.
pub struct Backend {
    pub name: &'static str,
    pub calibration: Calibration,
    /// The joint torque a torque command becomes (N m): the whole units the drive is sent.
    pub command: fn(&Calibration, usize, f64) -> f64,
    /// The fingertip speed (m/s) the drive reports for a true one.
    pub velocity: fn(&Calibration, usize, f64) -> f64,
}

impl Backend {
    /// The fingertip position (m) the drive reports for a true one: whole encoder counts.
    pub fn position(&self, finger: usize, position: f64) -> f64 {
        let calibration = &self.calibration;
        calibration.finger_position(finger, calibration.encoder_counts(finger, position))
    }
}

/// Goal Current in whole units of the X series' 2.69 mA.
fn dynamixel_command(calibration: &Calibration, finger: usize, torque: f64) -> f64 {
    let unit = calibration.dynamixel.as_ref().unwrap().current_unit;
    let current = calibration
        .current_for_torque(finger, torque, f64::INFINITY)
        .unwrap()
        .current;
    calibration.torque_for_current(finger, (current / unit).round() * unit)
}

/// Target torque 0x6071 in whole per mille of the rated torque 0x6076.
fn canopen_command(calibration: &Calibration, finger: usize, torque: f64) -> f64 {
    let per_mille = calibration.canopen.as_ref().unwrap().rated_torque[finger] * 1e-3;
    (torque / per_mille).round() * per_mille
}

/// The velocity reading in whole units of the drive.
fn reported_velocity(calibration: &Calibration, finger: usize, speed: f64) -> f64 {
    let unit = calibration.velocity_resolution(finger).unwrap();
    (speed / unit).round() * unit
}

fn calibration(text: &str, origin: &str, parameters: &Parameters) -> Calibration {
    let mut calibration = Calibration::parse(text, origin).unwrap();
    for i in 0..FINGERS {
        let key = format!("transmission[{}]", i + 1);
        calibration
            .override_value(&key, parameters.fingers[i].transmission)
            .unwrap();
        // Case E's motor (the 2342 micromotor, 26.1 mN m/A), as the backends' closed-loop
        // tests drive it: the XM430's own 1.78 N m/A leaves case E under one Goal Current unit.
        let key = format!("torque_constant[{}]", i + 1);
        calibration.override_value(&key, 0.0261).unwrap();
    }
    calibration
}

/// Two XM430-W350 servos with case E's torque constant: 70 uN m per Goal Current unit,
/// 0.229 rev/min, 4096 counts per revolution.
pub fn dynamixel(parameters: &Parameters) -> Backend {
    Backend {
        name: "Dynamixel: 4096 counts/rev, 0.229 rev/min, Goal Current 2.69 mA x 26.1 mN m/A",
        calibration: calibration(XM430_CALIBRATION, "xm430-w350-pair.toml", parameters),
        command: dynamixel_command,
        velocity: reported_velocity,
    }
}

/// Two CiA 402 drives: per mille of 16 mN m, 1 rev/min, 4096 counts per revolution.
pub fn canopen(parameters: &Parameters) -> Backend {
    Backend {
        name: "CiA 402: 4096 counts/rev, 1 rev/min, torque in per mille of 16 mN m",
        calibration: calibration(CIA402_CALIBRATION, "cia402-pair.toml", parameters),
        command: canopen_command,
        velocity: reported_velocity,
    }
}

/// The true state at one sample and the joint torque applied over the period after it.
#[derive(Clone, Copy, Debug, Default)]
pub struct Truth {
    pub finger_position: [f64; FINGERS],
    pub finger_velocity: [f64; FINGERS],
    pub object_position: f64,
    pub object_velocity: f64,
    pub contact_force: [f64; FINGERS],
    pub contact: [bool; FINGERS],
    /// tau_i applied from this sample on (N m).
    pub torque: [f64; FINGERS],
}

/// The closed loop over 1.6 s: the controller reads the object where `observe` places it
/// (position, velocity) and the exact contact forces; `command` turns its torque into the one the
/// plant gets. Every sample, t = 0 to 1.6 s.
pub fn run(
    parameters: &Parameters,
    command: &dyn Fn(usize, f64) -> f64,
    observe: &dyn Fn(&PlantModel, &PlantData) -> (f64, f64),
) -> Vec<Truth> {
    let period = parameters.controller.period;
    let plant = PlantModel::new(parameters, ContactLaw::Unilateral, period).unwrap();
    let controller = ControllerModel::new(parameters);
    let mut state = plant.initial_state(parameters);
    let mut memory = controller.initial_state();
    let (mut torque, mut tau_gamma) = ([0.0; FINGERS], [0.0; FINGERS]);
    let mut samples = Vec::new();
    for k in 0..=PERIODS {
        let mut truth = Truth {
            finger_position: std::array::from_fn(|i| plant.finger_motion(&state, i).0),
            finger_velocity: std::array::from_fn(|i| plant.finger_motion(&state, i).1),
            contact_force: std::array::from_fn(|i| plant.contact_force(&state, i)),
            contact: std::array::from_fn(|i| plant.in_contact(&state, i)),
            ..Truth::default()
        };
        (truth.object_position, truth.object_velocity) = plant.object_motion(&state);
        let (object_position, object_velocity) = observe(&plant, &state);
        let measurement = Measurement {
            object_position,
            object_velocity,
            finger_velocity: &truth.finger_velocity,
            contact_force: &truth.contact_force,
            in_contact: &truth.contact,
        };
        let reference = parameters.trajectory.evaluate(f64::from(k) * period);
        controller.compute(
            &mut memory,
            &measurement,
            &reference,
            &mut torque,
            &mut tau_gamma,
        );
        for (i, &tau) in torque.iter().enumerate() {
            truth.torque[i] = command(i, tau);
            plant.set_torque(&mut state, i, truth.torque[i]);
        }
        samples.push(truth);
        plant.advance(&mut state, period).unwrap();
    }
    samples
}

/// The object exactly as the plant has it.
pub fn exact(plant: &PlantModel, state: &PlantData) -> (f64, f64) {
    plant.object_motion(state)
}

/// The largest difference of the object positions of two runs (m).
pub fn largest_difference(a: &[Truth], b: &[Truth]) -> f64 {
    a.iter().zip(b).fold(0.0f64, |largest, (a, b)| {
        largest.max((a.object_position - b.object_position).abs())
    })
}
