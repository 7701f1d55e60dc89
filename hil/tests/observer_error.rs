//! The contact-force and object estimate of a hand without pads (`softfinger_hil::observer`)
//! against the true state of the experiment's closed loop (case E, 1.6 s, `case_e`): readings
//! made from the simulated system's samples as each drive would report them, the plant driven by
//! the commands in the drive's units (which the drive reports back as its current or torque).
//! Beside it the torque-difference estimate the observer replaced,
//! `f_i = (tau_i - I*_i phi_i'') / D_i` with backward differences, as the baseline. The errors
//! are printed (docs/hil-drives.md quotes them) and bounded.

mod case_e;

use std::time::Duration;

use case_e::{exact, run, Backend, Truth, FINGERS};
use softfinger::Parameters;
use softfinger_hil::driver::FingerMeasurement;
use softfinger_hil::estimate::{Estimate, Estimator};
use softfinger_hil::protocol::{BoardStatus, FaultFlags};
use softfinger_hil::HandReading;

/// Largest and root-mean-square errors (N for forces, m for the object).
#[derive(Clone, Copy, Debug, Default)]
struct Errors {
    force: (f64, f64),
    object: (f64, f64),
}

#[derive(Default)]
struct Accumulator {
    largest: f64,
    squares: f64,
    count: usize,
}

impl Accumulator {
    fn add(&mut self, error: f64) {
        self.largest = self.largest.max(error.abs());
        self.squares += error * error;
        self.count += 1;
    }
    fn result(&self) -> (f64, f64) {
        (self.largest, (self.squares / self.count as f64).sqrt())
    }
}

/// The readings at every sample, as `backend` reports them (exact with none), velocities when
/// `with_velocity`, the torque applied over the period that ends at the reading.
fn readings(samples: &[Truth], backend: Option<&Backend>, with_velocity: bool) -> Vec<HandReading> {
    let period = case_e::parameters().controller.period;
    (0..samples.len())
        .map(|k| {
            let now = &samples[k];
            let fingers: Vec<FingerMeasurement> = (0..FINGERS)
                .map(|i| {
                    let (position, velocity) = (now.finger_position[i], now.finger_velocity[i]);
                    FingerMeasurement {
                        position: backend.map_or(position, |b| b.position(i, position)),
                        velocity: with_velocity.then(|| {
                            backend.map_or(velocity, |b| (b.velocity)(&b.calibration, i, velocity))
                        }),
                        motor_torque: Some(if k == 0 {
                            0.0
                        } else {
                            samples[k - 1].torque[i]
                        }),
                        ..FingerMeasurement::default()
                    }
                })
                .collect();
            HandReading::new(
                k as u32,
                k as f64 * period,
                FaultFlags(0),
                BoardStatus(0),
                Duration::ZERO,
                &fingers,
            )
        })
        .collect()
}

/// The observer's errors over the samples after the first two.
fn observer_errors(samples: &[Truth], readings: &[HandReading], estimator: &Estimator) -> Errors {
    let mut estimate = estimator.first(&readings[0]).unwrap();
    let (mut force, mut object) = (Accumulator::default(), Accumulator::default());
    for (k, (truth, reading)) in samples.iter().zip(readings).enumerate().skip(1) {
        estimator.update(&mut estimate, reading).unwrap();
        if k >= 2 {
            accumulate(&estimate, truth, &mut force, &mut object);
        }
    }
    Errors {
        force: force.result(),
        object: object.result(),
    }
}

fn accumulate(
    estimate: &Estimate,
    truth: &Truth,
    force: &mut Accumulator,
    object: &mut Accumulator,
) {
    for i in 0..FINGERS {
        if truth.contact[i] {
            force.add(estimate.contact_force[i] - truth.contact_force[i]);
        }
    }
    object.add(estimate.object_position - truth.object_position);
}

/// The torque-difference estimate the observer replaced: the finger's acceleration as the
/// backward difference of its velocities (the reading's, else of the positions), the force from
/// its dynamics, contact above 0.05 N of push, the object by eq. (3) from the fingers in contact.
fn torque_difference_errors(
    samples: &[Truth],
    readings: &[HandReading],
    parameters: &Parameters,
) -> Errors {
    let period = parameters.controller.period;
    let (mut force, mut object) = (Accumulator::default(), Accumulator::default());
    let mut previous = [(0.0, 0.0); FINGERS];
    let mut object_position = 0.0;
    for (k, (truth, reading)) in samples.iter().zip(readings).enumerate() {
        let mut estimate = Estimate::default();
        let (mut sum, mut touching) = (0.0, 0);
        for (i, finger) in reading.fingers().iter().enumerate() {
            let (last_position, last_velocity) = previous[i];
            let velocity = finger
                .velocity
                .unwrap_or((finger.position - last_position) / period);
            let velocity = if k == 0 { 0.0 } else { velocity };
            let acceleration = if k == 0 {
                0.0
            } else {
                (velocity - last_velocity) / period
            };
            previous[i] = (finger.position, velocity);
            let hand = &parameters.fingers[i];
            let inertia = hand.motor_inertia + hand.mass * hand.transmission.powi(2);
            let pushed = (finger.motor_torque.unwrap()
                - inertia * acceleration / hand.transmission)
                / hand.transmission;
            let side = if i == 0 { -1.0 } else { 1.0 };
            let tip = &parameters.fingertips[i];
            if -side * pushed > 0.05 {
                estimate.contact_force[i] = pushed;
                let offset = side * (parameters.object.contacts[i].half_width + tip.radius);
                sum += finger.position - offset - pushed / tip.normal_stiffness();
                touching += 1;
            }
        }
        if touching > 0 {
            object_position = sum / f64::from(touching);
        }
        estimate.object_position = object_position;
        if k >= 2 {
            accumulate(&estimate, truth, &mut force, &mut object);
        }
    }
    Errors {
        force: force.result(),
        object: object.result(),
    }
}

fn mismatched(parameters: &Parameters) -> Parameters {
    let mut wrong = parameters.clone();
    for tip in &mut wrong.fingertips {
        let stiffness = tip.normal_stiffness();
        tip.set_normal_stiffness(1.1 * stiffness);
    }
    wrong.object.mass *= 1.1;
    wrong
}

#[test]
fn the_observer_follows_the_true_contact_forces_and_object_over_case_e() {
    let parameters = case_e::parameters();
    let period = parameters.controller.period;
    let (dynamixel, canopen) = (case_e::dynamixel(&parameters), case_e::canopen(&parameters));
    let unquantised = run(&parameters, &|_, torque| torque, &exact);
    let driven = |backend: &Backend| {
        run(
            &parameters,
            &|i, torque| (backend.command)(&backend.calibration, i, torque),
            &exact,
        )
    };
    let (through_dynamixel, through_canopen) = (driven(&dynamixel), driven(&canopen));
    let observer = |parameters: &Parameters, backend: &Backend| {
        Estimator::new(parameters, &backend.calibration, period).unwrap()
    };
    let wrong = mismatched(&parameters);
    let cases: [(&str, &[Truth], Vec<HandReading>, Estimator); 5] = [
        (
            "exact position, velocity and torque",
            &unquantised,
            readings(&unquantised, None, true),
            observer(&parameters, &canopen),
        ),
        (
            "exact position and torque, no velocity reading",
            &unquantised,
            readings(&unquantised, None, false),
            observer(&parameters, &canopen),
        ),
        (
            canopen.name,
            &through_canopen,
            readings(&through_canopen, Some(&canopen), true),
            observer(&parameters, &canopen),
        ),
        (
            dynamixel.name,
            &through_dynamixel,
            readings(&through_dynamixel, Some(&dynamixel), true),
            observer(&parameters, &dynamixel),
        ),
        (
            "CiA 402, the observer's K_i and m_o 10 % high",
            &through_canopen,
            readings(&through_canopen, Some(&canopen), true),
            observer(&wrong, &canopen),
        ),
    ];
    println!("| sensors | observer: force largest, rms (N) | object largest, rms (um) | torque difference: force largest, rms (N) | object largest, rms (um) |");
    let mut results = Vec::new();
    for (name, samples, readings, estimator) in &cases {
        let new = observer_errors(samples, readings, estimator);
        let old = torque_difference_errors(samples, readings, &parameters);
        println!(
            "| {name} | {:.2e}, {:.2e} | {:.3}, {:.3} | {:.4}, {:.4} | {:.1}, {:.1} |",
            new.force.0,
            new.force.1,
            new.object.0 * 1e6,
            new.object.1 * 1e6,
            old.force.0,
            old.force.1,
            old.object.0 * 1e6,
            old.object.1 * 1e6
        );
        results.push((new, old));
    }
    // Measured (deterministic): exact readings 7e-14 N and 1e-16 m, the model being the plant;
    // CiA 402 0.0040 N and 1.6 um at most; Dynamixel (its velocity unit is finer) 0.0015 N and
    // 0.58 um; 10 % off in K and m_o 0.43 N (the force read through a stiffness 10 % high) and
    // 35 um. The torque difference: 21.6 to 446 um of object error. The bounds leave room for
    // round-off, not for a worse estimate.
    let bounds = [
        (1e-6, 1e-9),
        (1e-6, 1e-9),
        (0.012, 4e-6),
        (0.004, 1.5e-6),
        (0.6, 60e-6),
    ];
    for ((new, old), (force, object)) in results.iter().zip(bounds) {
        assert!(new.force.0 < force && new.object.0 < object, "{results:?}");
        assert!(new.object.0 < old.object.0, "{results:?}");
    }
}

/// The gains the docs quote and the poles of the estimation error they give,
/// e+ = (I - L C) A e, which must all lie inside the unit circle.
#[test]
fn the_estimation_error_decays_in_every_contact_set() {
    use softfinger_hil::observer::Observer;
    let parameters = case_e::parameters();
    let period = parameters.controller.period;
    for backend in [case_e::canopen(&parameters), case_e::dynamixel(&parameters)] {
        let observer = Observer::new(&parameters, &backend.calibration, period).unwrap();
        for set in 0..4u32 {
            let error = observer.error_transition(set);
            let gain = observer.gain(set);
            let mut radii: Vec<f64> = error
                .complex_eigenvalues()
                .iter()
                .map(|pole| pole.norm())
                .collect();
            radii.sort_by(f64::total_cmp);
            if set == 3 {
                println!(
                    "{}: L (rows x1 x2 v1 v2 xo vo; columns x1 x2 v1 v2) = {gain:.4e}",
                    backend.name
                );
            }
            println!(
                "{} set {set:#04b}: |poles| of the error {radii:.4?}",
                backend.name
            );
            let largest = radii.last().copied().unwrap();
            // No contact: the object is not observable and keeps its poles on the unit circle.
            if set == 0 {
                assert!(largest <= 1.0 + 1e-9, "{radii:?}");
            } else {
                assert!(largest < 1.0, "{radii:?}");
            }
        }
    }
}
