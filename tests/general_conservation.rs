//! With B = 0, no gravity, tau = 0 and the contacts kept, the plant conserves energy (to the
//! RK4 truncation error, which falls as h^4 with the substep h) and, for the paper's hand
//! whose fingers slide along x, linear momentum along x (a linear invariant, which RK4 keeps
//! to round-off). The other hands' finger bases are fixed to the world and react, so they
//! have no conserved momentum.

use softfinger::general::*;

fn conservative(name: &str, substeps: usize) -> HandModel {
    let path = format!("{}/examples/hands/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let mut description = HandDescription::load(std::path::Path::new(&path)).unwrap();
    description.gravity = false;
    description.integrator_tolerance = None;
    description.integrator_substeps = Some(substeps);
    for finger in &mut description.fingers {
        finger.fingertip.damping = [[0.0; 4]; 4];
    }
    HandModel::new(&description).unwrap()
}

/// Max relative energy error over `periods` with tau = 0 from a moving start, and the max
/// change of the x momentum (kg m/s).
fn drift(name: &str, substeps: usize, periods: usize) -> (f64, f64) {
    let hand = conservative(name, substeps);
    let mut plant = HandData::new(&hand);
    // A moving start: the object given a velocity in its active DOFs.
    let mut values = plant.state_values().to_vec();
    let twist = 2 * hand.joint_count() + 7;
    for dof in hand.object_degrees_of_freedom() {
        values[twist + dof.twist_index()] = if dof.is_rotation() { 0.05 } else { 0.005 };
    }
    plant.set_state_values(&hand, &values).unwrap();
    let zero = vec![0.0; hand.joint_count()];
    let energy = plant.energy(&hand);
    let momentum = plant.linear_momentum(&hand)[0];
    let (mut worst, mut momentum_change): (f64, f64) = (0.0, 0.0);
    for _ in 0..periods {
        plant.advance(&hand, &zero, hand.control_period()).unwrap();
        assert!(
            (0..hand.finger_count()).all(|i| plant.in_contact(i)),
            "{name}: a contact opened"
        );
        worst = worst.max((plant.energy(&hand) - energy).abs() / energy);
        momentum_change = momentum_change.max((plant.linear_momentum(&hand)[0] - momentum).abs());
    }
    (worst, momentum_change)
}

#[test]
fn energy_is_conserved_to_the_integrators_fourth_order_error() {
    let substeps = [1, 2, 4, 8, 16, 64];
    // With tau = 0 the fingers are pushed off by the grasp: the spatial hand's light fingers
    // keep contact for about 50 ms, the others for more than 0.2 s.
    for (name, periods) in [
        ("kim-two-finger", 100),
        ("planar-three-finger", 100),
        ("spatial-three-finger", 15),
    ] {
        let errors: Vec<f64> = substeps
            .iter()
            .map(|&n| drift(name, n, periods).0)
            .collect();
        println!("{name}: max relative energy error over {periods} periods with {substeps:?} substeps: {:?}", errors.iter().map(|e| format!("{e:.2e}")).collect::<Vec<_>>());
        // RK4: halving h divides the energy error by 2^4 = 16, or by 2^5 = 32 for a linear
        // oscillator (the paper's hand), whose RK4 amplification factor leaves the unit circle
        // only at sixth order per step; checked while the error is above the round-off floor
        // (~1e-13 relative over 100 periods).
        let pairs: Vec<f64> = errors
            .windows(2)
            .take(4)
            .filter(|pair| pair[1] > 1e-12)
            .map(|pair| pair[0] / pair[1])
            .collect();
        println!("{name}: ratios above the round-off floor {pairs:.1?}");
        assert!(
            !pairs.is_empty(),
            "{name}: no substep count above round-off"
        );
        assert!(
            pairs.iter().all(|&ratio| ratio > 12.0 && ratio < 40.0),
            "{name}: {pairs:?}"
        );
        assert!(errors[5] < 1e-11, "{name}: {errors:?}");
    }
}

#[test]
fn the_paper_hand_conserves_momentum_along_x() {
    let (energy, momentum) = drift("kim-two-finger", 16, 100);
    println!("kim-two-finger: energy {energy:.2e}, x momentum change {momentum:.2e} kg m/s");
    assert!(momentum < 1e-15, "{momentum:e}");
}
