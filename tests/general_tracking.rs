//! The shipped three-finger hands in closed loop: the planar hand tracks its translation and
//! rotation with model gamma and visibly worse without; the spatial hand holds its object
//! against gravity with the generalised eq. (34) grasp forces and reports friction margins,
//! flagging slip risk when the friction coefficient is lowered. The closed loop's controller,
//! which reads the plant's kinematics, gives what a controller configuring its own does.

use softfinger::general::*;
use softfinger::GammaMode;

fn description(name: &str) -> HandDescription {
    let path = format!("{}/examples/hands/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    HandDescription::load(std::path::Path::new(&path)).unwrap()
}

/// Max tracking error over the task, translations (m) and rotations (rad) apart.
fn run(description: &HandDescription) -> Result<(f64, f64, GeneralClosedLoop), GeneralError> {
    let hand = HandModel::new(description).unwrap();
    let mut closed_loop = GeneralClosedLoop::new(&hand)?;
    let (mut translation, mut rotation): (f64, f64) = (0.0, 0.0);
    let periods = (hand.task_duration() / hand.control_period()).round() as usize;
    for _ in 0..periods {
        closed_loop.step()?;
        let actual = closed_loop.plant().object_coordinates(&hand);
        for ((value, desired), dof) in actual
            .zip(closed_loop.desired())
            .zip(hand.object_degrees_of_freedom())
        {
            let error = (value - desired).abs();
            if dof.is_rotation() {
                rotation = rotation.max(error);
            } else {
                translation = translation.max(error);
            }
        }
    }
    Ok((translation, rotation, closed_loop))
}

#[test]
fn the_planar_three_finger_hand_tracks_translation_and_rotation_with_model_gamma() {
    let mut with = description("planar-three-finger");
    with.controller.gamma_mode = GammaMode::Model;
    let (translation, rotation, closed_loop) = run(&with).unwrap();
    let mut without = with.clone();
    without.controller.gamma_mode = GammaMode::None;
    let (translation_none, rotation_none, _) = run(&without).unwrap();
    println!(
        "planar three-finger, 10 mm x, 5 mm y, 0.1 rad rz in 1 s: max error model gamma {translation:.2e} m, {rotation:.2e} rad; none {translation_none:.2e} m, {rotation_none:.2e} rad"
    );
    // Measured 2.6e-7 m / 2.1e-6 rad with model gamma, 2.0e-5 m / 3.5e-4 rad without.
    assert!(
        translation < 1e-6 && rotation < 1e-5,
        "{translation:e} {rotation:e}"
    );
    assert!(
        translation_none > 20.0 * translation,
        "{translation_none:e}"
    );
    assert!(rotation_none > 20.0 * rotation, "{rotation_none:e}");
    // The move was made: the object is at its goal.
    let hand = closed_loop.hand();
    let end: Vec<f64> = closed_loop.plant().object_coordinates(hand).collect();
    for (value, goal) in end.iter().zip([0.01, 0.005, 0.1]) {
        assert!((value - goal).abs() < 1e-5, "{end:?}");
    }
    assert!(closed_loop.slip_risk().iter().all(|&s| !s));
}

#[test]
fn the_spatial_hand_holds_its_object_against_gravity_and_reports_friction_margins() {
    let held = description("spatial-three-finger");
    assert!(held.gravity);
    let (translation, rotation, closed_loop) = run(&held).unwrap();
    let hand = closed_loop.hand();
    let margins = closed_loop.friction_margins().to_vec();
    let normals: Vec<f64> = (0..3)
        .map(|i| closed_loop.plant().contact_forces(i)[0])
        .collect();
    println!(
        "spatial three-finger, lift 5 mm and hold: max error {translation:.2e} m, {rotation:.2e} rad; normal forces {normals:?} N; friction margins {margins:?}"
    );
    assert!(
        translation < 1e-6 && rotation < 1e-6,
        "{translation:e} {rotation:e}"
    );
    // Internal forces of 3 N along every normal (the null space of the grasp map), and the
    // weight 0.2 kg x 9.81 m/s^2 / 3 on each tangent: margin 1 - 0.654 / (0.8 x 3) = 0.73.
    for normal in &normals {
        assert!((normal - 3.0).abs() < 0.03, "{normals:?}");
    }
    for margin in &margins {
        assert!(
            (margin - (1.0 - 0.2 * 9.81 / 3.0 / (0.8 * 3.0))).abs() < 0.01,
            "{margins:?}"
        );
    }
    assert!(closed_loop.slip_risk().iter().all(|&s| !s));
    let z: Vec<f64> = closed_loop.plant().object_coordinates(hand).collect();
    assert!((z[2] - 0.005).abs() < 1e-6, "{z:?}");

    // Without gamma compensation the undamped contact mode grows and the grasp is lost.
    let mut none = held.clone();
    none.controller.gamma_mode = GammaMode::None;
    match run(&none) {
        Ok((translation_none, _, _)) => assert!(translation_none > 1e3 * translation),
        Err(error) => println!("without gamma: {error}"),
    }

    // Slip risk: mu = 0.25 leaves a margin of 0.13 (above the 0.1 threshold), mu = 0.2 needs
    // more friction than there is (margin < 0): flagged at every fingertip.
    for (friction, flagged) in [(0.25, false), (0.2, true)] {
        let mut slippery = held.clone();
        for finger in &mut slippery.fingers {
            finger.fingertip.friction = friction;
        }
        let hand = HandModel::new(&slippery).unwrap();
        let closed_loop = GeneralClosedLoop::new(&hand).unwrap();
        println!(
            "mu = {friction}: margins {:?}, slip risk {:?}",
            closed_loop.friction_margins(),
            closed_loop.slip_risk()
        );
        assert!(closed_loop.slip_risk().iter().all(|&s| s == flagged));
        if flagged {
            assert!(closed_loop.friction_margins().iter().all(|&m| m < 0.0));
        }
    }
}

/// The closed loop's controller reads the plant's kinematics, contact set and forces at the
/// sampled state; a twin with the same memory that configures its own from the measurement
/// gives the same torques and gamma torques along every shipped hand's run in every gamma mode.
/// Bit for bit on the paper's hand; elsewhere within 1e-6 of the largest torque: the two
/// kinematics passes take their joint sines and cosines from different angle bases (within 2
/// ulp, `scalar.rs`), and the model mode's stiffness rate K (G phi_dot - A nu), a
/// difference of nearly equal rates, amplifies that round-off (to 7e-9 on the planar and 3e-8
/// on the spatial hand; in the other modes it stays below 1e-13).
#[test]
fn the_loops_controller_equals_one_configuring_its_own_kinematics() {
    for name in [
        "kim-two-finger",
        "planar-three-finger",
        "spatial-three-finger",
    ] {
        for mode in GammaMode::ALL {
            let mut description = description(name);
            description.controller.gamma_mode = mode;
            let hand = HandModel::new(&description).unwrap();
            let mut closed_loop = GeneralClosedLoop::new(&hand).unwrap();
            let mut forces = vec![0.0; 4 * hand.finger_count()];
            for period in 0..300 {
                let mut twin = closed_loop.controller().clone();
                // The delayed mode diverges on purpose.
                if closed_loop.step().is_err() {
                    break;
                }
                let plant = closed_loop.plant();
                plant.contact_force_vector(&mut forces);
                let references: Vec<_> = (0..hand.object_degrees_of_freedom().len())
                    .map(|r| hand.trajectory(r).evaluate(closed_loop.time()))
                    .collect();
                let velocity: Vec<f64> = references.iter().map(|r| r.velocity).collect();
                let acceleration: Vec<f64> = references.iter().map(|r| r.acceleration).collect();
                let measurement = GeneralMeasurement::of_plant(plant, &forces);
                let reference = GeneralReference {
                    position: closed_loop.desired(),
                    velocity: &velocity,
                    acceleration: &acceleration,
                };
                twin.compute(&hand, &measurement, &reference).unwrap();
                let loops = closed_loop.controller();
                // Prismatic joints only: no sines, the same bits.
                let tolerance = if name == "kim-two-finger" {
                    0.0
                } else {
                    1e-6 * loops.torques().iter().fold(0.0f64, |a, b| a.max(b.abs()))
                };
                for (what, ours, theirs) in [
                    ("torque", loops.torques(), twin.torques()),
                    ("gamma torque", loops.gamma_torques(), twin.gamma_torques()),
                ] {
                    for (j, (a, b)) in ours.iter().zip(theirs).enumerate() {
                        assert!(
                            (a - b).abs() <= tolerance,
                            "{name} {mode:?} period {period} {what}[{j}]: {a:e} against {b:e}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn the_controller_runs_on_its_own_from_measurements() {
    // The controller as a unit: inputs are the measurements and the reference; without
    // measured contact forces it computes them from the kinematic deformation (that it gives
    // the loop's torques on the loop's own data is the test above).
    let hand = HandModel::new(&description("planar-three-finger")).unwrap();
    let mut closed_loop = GeneralClosedLoop::new(&hand).unwrap();
    for _ in 0..100 {
        closed_loop.step().unwrap();
    }
    let plant = closed_loop.plant();
    let mut forces = vec![0.0; 12];
    plant.contact_force_vector(&mut forces);
    let zeros = [0.0; 3];
    for contact_forces in [Some(forces.as_slice()), None] {
        let mut controller = HandControllerData::new(&hand);
        let measurement = GeneralMeasurement {
            contact_forces,
            ..GeneralMeasurement::of_plant(plant, &forces)
        };
        let reference = GeneralReference {
            position: closed_loop.desired(),
            velocity: &zeros,
            acceleration: &zeros,
        };
        controller.compute(&hand, &measurement, &reference).unwrap();
        assert!(controller.torques().iter().all(|t| t.is_finite()));
        assert_eq!(controller.torques().len(), hand.joint_count());
    }
    let mut controller = HandControllerData::new(&hand);
    let bad = [f64::NAN; 6];
    let measurement = GeneralMeasurement {
        joint_positions: &bad,
        joint_velocities: plant.joint_velocities(),
        object_pose: plant.object_pose(),
        object_twist: plant.object_twist(),
        contact_forces: None,
    };
    let reference = GeneralReference {
        position: &zeros,
        velocity: &zeros,
        acceleration: &zeros,
    };
    let error = controller
        .compute(&hand, &measurement, &reference)
        .unwrap_err();
    assert_eq!(error.to_string(), "joint positions[1] is not finite (NaN)");
}
