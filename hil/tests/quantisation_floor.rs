//! The floor under any contact-force estimate of a hand driven through Dynamixel servos or CiA
//! 402 drives: case E's sampled closed loop with the simulated hand (`case_e`), (a) the
//! controller's torque command rounded to the backend's unit before it reaches the plant, (b)
//! also the object placed from the finger positions and velocities as the backend reports them
//! (eq. 3 with the exact deformation). No estimate brings the loop nearer the unquantised one
//! than (a). The numbers are printed (docs/hil-drives.md quotes them) and bounded, with the
//! command step 1 um would need.

mod case_e;

use case_e::{exact, largest_difference, run, Backend, FINGERS};
use softfinger::plant::{PlantData, PlantModel};
use softfinger::ContactLaw;

/// The object as eq. (3) places it from the finger readings of `backend` and the exact
/// deformations.
fn from_readings(backend: &Backend, plant: &PlantModel, state: &PlantData) -> (f64, f64) {
    let (mut position, mut velocity) = (0.0, 0.0);
    for i in 0..FINGERS {
        assert!(plant.in_contact(state, i), "case E keeps both contacts");
        let (x, v) = plant.finger_motion(state, i);
        let (d, d_rate) = plant.deformation_of(state, i);
        position += backend.position(i, x) - plant.offset(i) - d;
        velocity += (backend.velocity)(&backend.calibration, i, v) - d_rate;
    }
    (position / FINGERS as f64, velocity / FINGERS as f64)
}

#[test]
fn the_command_resolution_of_each_backend_bounds_how_near_case_e_can_come() {
    let parameters = case_e::parameters();
    let unquantised = run(&parameters, &|_, torque| torque, &exact);
    let simulated = softfinger::ClosedLoop::new(&parameters, ContactLaw::Unilateral)
        .unwrap()
        .run(1.6);
    // This loop is the core's closed loop, to the bit.
    assert!(unquantised
        .iter()
        .zip(&simulated)
        .all(|(truth, sample)| truth.object_position == sample.x_o));
    let mut floors = Vec::new();
    for backend in [case_e::dynamixel(&parameters), case_e::canopen(&parameters)] {
        let command = |i: usize, torque: f64| (backend.command)(&backend.calibration, i, torque);
        let commanded = largest_difference(&run(&parameters, &command, &exact), &unquantised);
        let read = largest_difference(
            &run(&parameters, &command, &|plant, state| {
                from_readings(&backend, plant, state)
            }),
            &unquantised,
        );
        println!(
            "{}: max |x_o - x_o simulated| (a) command quantised {:.2} um, (b) and the readings {:.2} um",
            backend.name,
            commanded * 1e6,
            read * 1e6
        );
        floors.push((commanded, read));
    }
    // Measured: Dynamixel 85.1 um and 86.5 um, CiA 402 3.29 um and 2.34 um. Deterministic; the
    // bounds say that neither reaches 1 um whatever the estimate.
    assert!(floors[0].0 > 50e-6 && floors[0].0 < 100e-6, "{floors:?}");
    assert!(floors[1].0 > 2e-6 && floors[1].0 < 5e-6, "{floors:?}");
    let transmission = parameters.fingers[0].transmission;
    let mut needed = Vec::new();
    for step in [16e-6, 8e-6, 4e-6, 2e-6, 1e-6, 0.5e-6] {
        let command = |_: usize, torque: f64| (torque / step).round() * step;
        let difference = largest_difference(&run(&parameters, &command, &exact), &unquantised);
        println!(
            "command step {:.1} uN m ({:.1} mN at the fingertip): {:.2} um",
            step * 1e6,
            step / transmission * 1e3,
            difference * 1e6
        );
        needed.push(difference);
    }
    // Measured: 3.29, 3.07, 0.90, 0.97, 0.22, 0.14 um: 1 um needs a step of about 1 uN m.
    assert!(needed[4] < 0.5e-6 && needed[0] > 2e-6, "{needed:?}");
}
