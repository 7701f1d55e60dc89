use super::{run_on, run_widest, FingerPasses, InstructionSet, LaneKernel};
use crate::general::{GeneralError, HandDescription, HandModel};

/// The lane count a kernel runs at.
struct Width;

impl LaneKernel for Width {
    type Output = usize;

    #[inline(always)]
    fn run<const L: usize>(self) -> usize {
        L
    }
}

fn spatial_hand() -> HandModel {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/hands/spatial-three-finger.toml"
    );
    HandModel::new(&HandDescription::load(std::path::Path::new(path)).unwrap()).unwrap()
}

/// Runs and the joint states each goes through.
const RUNS: usize = 5;
const STEPS: usize = 3;

/// Every run's joint states (a three-joint finger near the grasp, 15 states: a multiple of no
/// width), run after run: positions, velocities.
fn states() -> (Vec<f64>, Vec<f64>) {
    let positions = (0..RUNS * STEPS)
        .flat_map(|state| {
            let shift = 0.03 * state as f64;
            [0.1 - shift, 0.5 + shift, -1.0 + 0.5 * shift]
        })
        .collect();
    let velocities = (0..RUNS * STEPS * 3)
        .map(|k| 0.2 * (k as f64 - 16.0) / 7.0)
        .collect();
    (positions, velocities)
}

/// The kernel's results (tip velocities, Coriolis forces) for `finger` at `states()` through
/// `run`, which runs the kernel at some width.
fn passes(
    hand: &HandModel,
    finger: usize,
    run: impl FnOnce(FingerPasses<'_>) -> Result<(), GeneralError>,
) -> (Vec<u64>, Vec<u64>) {
    let (positions, velocities) = states();
    let mut tip_velocities = vec![[0.0; 4]; RUNS * STEPS];
    let mut coriolis = vec![0.0; RUNS * STEPS * 3];
    run(FingerPasses {
        hand,
        finger,
        steps: STEPS,
        positions: &positions,
        velocities: &velocities,
        tip_velocities: &mut tip_velocities,
        coriolis: &mut coriolis,
    })
    .unwrap();
    (bits(tip_velocities.into_iter().flatten()), bits(coriolis))
}

fn bits(values: impl IntoIterator<Item = f64>) -> Vec<u64> {
    values.into_iter().map(f64::to_bits).collect()
}

#[test]
fn every_width_and_instruction_set_gives_the_scalar_bits() {
    let hand = spatial_hand();
    let (positions, velocities) = states();
    for finger in 0..hand.finger_count() {
        let scalar = passes(&hand, finger, |kernel| kernel.run::<1>());
        // A run's first state, from fresh angle bases, is the scalar terms' own.
        for run in 0..RUNS {
            let state = run * STEPS;
            let at = state * 3..state * 3 + 3;
            let terms = hand.finger_kinematics(
                finger,
                &positions[at.clone()],
                &velocities[at.clone()],
                &hand.initial_object_pose(),
            );
            assert_eq!(
                scalar.0[state * 4..state * 4 + 4],
                bits(terms.tip_velocity.iter().copied())
            );
            assert_eq!(scalar.1[at], bits(terms.coriolis.iter().take(3).copied()));
        }
        let widths = [
            passes(&hand, finger, |kernel| kernel.run::<2>()),
            passes(&hand, finger, |kernel| kernel.run::<4>()),
            passes(&hand, finger, |kernel| kernel.run::<8>()),
        ];
        for (laned, width) in widths.iter().zip([2, 4, 8]) {
            assert_eq!(laned, &scalar, "finger {finger}, {width} lanes");
        }
        // The widest, unless SOFTFINGER_LANES_ISA names an unusable set (then the error).
        match super::instruction_set() {
            Ok(_) => {
                let widest = passes(&hand, finger, |kernel| run_widest(kernel).unwrap());
                assert_eq!(widest, scalar, "finger {finger}, widest");
            }
            Err(_) => assert!(run_widest(Width).is_err()),
        }
        for set in InstructionSet::ALL
            .into_iter()
            .filter(|set| set.is_available())
        {
            let dispatched = passes(&hand, finger, |kernel| run_on(set, kernel).unwrap());
            assert_eq!(dispatched, scalar, "finger {finger}, {set:?}");
        }
    }
}

#[test]
fn each_set_runs_at_its_width_and_only_where_the_cpu_has_it() {
    for set in InstructionSet::ALL {
        match run_on(set, Width) {
            Ok(lanes) => {
                assert!(set.is_available(), "{set:?}");
                assert_eq!(lanes, set.lanes());
            }
            Err(error) => {
                assert!(!set.is_available(), "{set:?}: {error}");
                assert!(error.to_string().contains("this CPU has"), "{error}");
            }
        }
    }
    assert!(InstructionSet::Baseline.is_available());
    #[cfg(target_arch = "x86_64")]
    assert_eq!(
        InstructionSet::Avx2Fma.is_available(),
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    );
}

#[test]
fn the_variable_names_a_set_or_is_the_error() {
    let detected = InstructionSet::detected();
    assert_eq!(InstructionSet::requested(None), Ok(detected));
    assert_eq!(InstructionSet::requested(Some(" ")), Ok(detected));
    assert_eq!(
        InstructionSet::requested(Some("Baseline")),
        Ok(InstructionSet::Baseline)
    );
    for set in InstructionSet::ALL {
        let requested = InstructionSet::requested(Some(set.name()));
        assert_eq!(requested.is_ok(), set.is_available(), "{set:?}");
    }
    let error = InstructionSet::requested(Some("sse9")).unwrap_err();
    assert_eq!(
        error.to_string(),
        "lanes instruction set `sse9` cannot be used: use baseline, avx2 or avx512"
    );
    let from_environment = std::env::var(super::INSTRUCTION_SET_VARIABLE).ok();
    assert_eq!(
        super::instruction_set(),
        InstructionSet::requested(from_environment.as_deref())
    );
    let hand = spatial_hand();
    let mut no_output: [[f64; 4]; 0] = [];
    let wrong = FingerPasses {
        hand: &hand,
        finger: 0,
        steps: 1,
        positions: &[0.0; 3],
        velocities: &[0.0; 3],
        tip_velocities: &mut no_output,
        coriolis: &mut [],
    };
    assert!(
        matches!(run_on(InstructionSet::Baseline, wrong), Ok(Err(_))),
        "one state's positions for no state"
    );
}
