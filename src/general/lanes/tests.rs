//! The laned plant against the scalar one, bit for bit.

use super::advance::gather_constants;
use super::{advance_in_lanes, FingerLanes, LaneMask, LaneRun, Lanes};
use crate::general::closed_loop::GeneralClosedLoop;
use crate::general::controller::{GeneralReference, HandControllerData};
use crate::general::plant::{HandData, Layout, Stages};
use crate::general::terms::HandTerms;
use crate::general::{GeneralError, HandDescription, HandModel};
use crate::hand_sweep::set_by_key;

/// A shipped hand's description.
fn description(file: &str) -> HandDescription {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/hands")
        .join(file);
    HandDescription::load(&path).unwrap()
}

/// The spatial three-finger hand with the sweep axes `changes` set.
fn spatial(changes: &[(&str, f64)]) -> HandModel {
    let mut description = description("spatial-three-finger.toml");
    for &(axis, value) in changes {
        set_by_key(&mut description, axis, value).unwrap();
    }
    HandModel::new(&description).unwrap()
}

/// Four spatial hands that share lanes: the file's, and friction, internal force, fingertip
/// stiffness and object mass varied.
fn four_hands() -> Vec<HandModel> {
    vec![
        spatial(&[]),
        spatial(&[("fingers.fingertip.friction", 0.5)]),
        spatial(&[
            ("fingers.fingertip.stiffness_scale", 1.3),
            ("controller.internal_force", 1.5),
        ]),
        spatial(&[
            ("object.mass", 0.25),
            ("fingers.fingertip.damping_scale", 0.8),
        ]),
    ]
}

/// Whether two plants' states are equal in every bit.
fn same_bits(first: &HandData, second: &HandData) -> bool {
    let bits = |plant: &HandData| -> Vec<u64> {
        plant.state_values().iter().map(|v| v.to_bits()).collect()
    };
    bits(first) == bits(second) && first.time().to_bits() == second.time().to_bits()
}

#[test]
fn hands_that_differ_in_parameters_share_lanes_and_other_hands_do_not() {
    let hands = four_hands();
    assert!(hands.iter().all(|hand| hands[0].can_share_lanes(hand)));
    let planar = HandModel::new(&description("planar-three-finger.toml")).unwrap();
    assert!(!hands[0].can_share_lanes(&planar));
    let mut fixed = description("spatial-three-finger.toml");
    (fixed.integrator_tolerance, fixed.integrator_substeps) = (None, Some(4));
    assert!(!hands[0].can_share_lanes(&HandModel::new(&fixed).unwrap()));
    let mut longer = description("spatial-three-finger.toml");
    longer.control_period *= 2.0;
    assert!(!hands[0].can_share_lanes(&HandModel::new(&longer).unwrap()));
}

#[test]
fn the_laned_rate_is_every_runs_scalar_rate() {
    let hands = four_hands();
    // Each hand's plant 30 periods into its grasp; lane 3 with its second contact opened.
    let mut plants: Vec<HandData> = hands
        .iter()
        .map(|hand| {
            let mut closed_loop = GeneralClosedLoop::new(hand).unwrap();
            for _ in 0..30 {
                closed_loop.step().unwrap();
            }
            closed_loop.plant().clone()
        })
        .collect();
    let closed: Vec<Vec<bool>> = (0..4)
        .map(|lane| (0..3).map(|i| !(lane == 3 && i == 1)).collect())
        .collect();
    let torques: Vec<Vec<f64>> = (0..4)
        .map(|lane| (0..9).map(|j| 0.01 * (j + lane) as f64 - 0.03).collect())
        .collect();
    let layout = Layout::of(&hands[0]);
    let mut terms = HandTerms::new(&hands[0]);
    gather_constants::<4>(&mut terms.constants, &|lane| &hands[lane]);
    let mut stages = Stages::<Lanes<4>>::new(&hands[0], terms);
    let mut bases: Vec<_> = (0..3)
        .map(|i| std::array::from_fn(|lane| plants[lane].angles[i]))
        .collect();
    for (c, value) in stages.stage.iter_mut().enumerate() {
        *value = Lanes::from_fn(|lane| plants[lane].state[c]);
    }
    let laned_torques: Vec<Lanes<4>> = (0..9)
        .map(|j| Lanes::from_fn(|lane| torques[lane][j]))
        .collect();
    let laned_closed: Vec<LaneMask<4>> = (0..3)
        .map(|i| LaneMask(std::array::from_fn(|lane| closed[lane][i])))
        .collect();
    stages.rate_at_stage(
        (&hands[0], &mut bases),
        layout,
        (&laned_torques, &laned_closed),
        1,
    );
    for (lane, plant) in plants.iter_mut().enumerate() {
        let values = plant.state_values().to_vec();
        let mut rate = vec![0.0; values.len()];
        plant
            .state_derivative(
                &hands[lane],
                &values,
                &torques[lane],
                &closed[lane],
                &mut rate,
            )
            .unwrap();
        for (c, value) in rate.iter().enumerate() {
            assert_eq!(
                stages.k[1][c].0[lane].to_bits(),
                value.to_bits(),
                "lane {lane}, {c}"
            );
        }
        let force = stages.terms.contacts[1].force[0].0[lane];
        assert_eq!(force == 0.0, lane == 3, "lane 3's second contact is open");
    }
}

/// One run of a closed loop whose plant the test advances: the controller's sample as
/// [`GeneralClosedLoop`] takes it.
struct Run {
    hand: HandModel,
    plant: HandData,
    controller: HandControllerData,
    samples: u64,
}

impl Run {
    fn new(hand: HandModel) -> Run {
        let mut run = Run {
            plant: HandData::new(&hand),
            controller: HandControllerData::new(&hand),
            hand,
            samples: 0,
        };
        run.sample().unwrap();
        run
    }

    fn sample(&mut self) -> Result<(), GeneralError> {
        let time = self.samples as f64 * self.hand.control_period();
        let count = self.hand.object_degrees_of_freedom().len();
        let references: Vec<_> = (0..count)
            .map(|r| self.hand.trajectory(r).evaluate(time))
            .collect();
        let position: Vec<f64> = references.iter().map(|r| r.position).collect();
        let velocity: Vec<f64> = references.iter().map(|r| r.velocity).collect();
        let acceleration: Vec<f64> = references.iter().map(|r| r.acceleration).collect();
        let reference = GeneralReference {
            position: &position,
            velocity: &velocity,
            acceleration: &acceleration,
        };
        let (pose, twist) = (self.plant.object_pose(), self.plant.object_twist());
        let terms = self.plant.forward_control(&self.hand);
        self.controller
            .compute_at(&self.hand, terms, (&pose, &twist), &reference)
    }
}

/// Runs `hands`' closed loops `periods` periods, the plants in `L` lanes, against the same
/// loops advanced in scalar: every period's result and state equal in every bit (a run that
/// fails stops). Returns the contact events and how many runs' plants failed.
fn laned_against_scalar<const L: usize>(hands: &[HandModel], periods: usize) -> (u64, usize) {
    let mut runs: Vec<Run> = hands.iter().cloned().map(Run::new).collect();
    let mut scalar: Vec<Run> = hands.iter().cloned().map(Run::new).collect();
    let mut alive = vec![true; hands.len()];
    let mut failed = 0;
    let duration = hands[0].control_period();
    for period in 0..periods {
        let members: Vec<usize> = (0..hands.len()).filter(|&r| alive[r]).collect();
        let torques: Vec<Vec<f64>> = runs
            .iter()
            .map(|run| run.controller.torques().to_vec())
            .collect();
        let mut lane_runs: Vec<LaneRun> = runs
            .iter_mut()
            .zip(&torques)
            .enumerate()
            .filter(|(index, _)| alive[*index])
            .map(|(_, (run, torques))| LaneRun {
                hand: &run.hand,
                plant: &mut run.plant,
                torques,
            })
            .collect();
        let results = advance_in_lanes::<L>(&mut lane_runs, duration);
        assert!(results[members.len()..].iter().all(Result::is_ok));
        for (lane, &index) in members.iter().enumerate() {
            let (run, reference) = (&mut runs[index], &mut scalar[index]);
            let expected = reference
                .plant
                .advance(&reference.hand, &torques[index], duration);
            assert_eq!(results[lane], expected, "period {period}, run {index}");
            failed += usize::from(expected.is_err());
            assert!(
                same_bits(&run.plant, &reference.plant),
                "period {period}, run {index}"
            );
            assert_eq!(run.plant.contact_events(), reference.plant.contact_events());
            (run.samples, reference.samples) = (run.samples + 1, reference.samples + 1);
            let sampled = expected.and_then(|()| reference.sample());
            let laned = results[lane].clone().and_then(|()| run.sample());
            assert_eq!(laned, sampled, "period {period}, run {index}");
            alive[index] = sampled.is_ok();
        }
    }
    let events = runs.iter().map(|run| run.plant.contact_events()).sum();
    (events, failed)
}

#[test]
fn four_closed_loops_in_lanes_are_their_scalar_runs_in_every_bit() {
    let hands = four_hands();
    let periods = (hands[0].task_duration() / hands[0].control_period()).round() as usize;
    assert_eq!(periods, 750);
    assert_eq!(laned_against_scalar::<4>(&hands, periods).1, 0);
}

#[test]
fn one_and_three_runs_fill_four_lanes() {
    let hands = four_hands();
    laned_against_scalar::<4>(&hands[..1], 50);
    laned_against_scalar::<4>(&hands[..3], 50);
    laned_against_scalar::<2>(&hands[..2], 50);
}

#[test]
fn a_contact_that_opens_in_one_lane_is_located_in_scalar() {
    // No internal force, or soft fingertips: the sphere slips out, the contacts open and
    // close, and the run diverges in the end.
    let mut hands = four_hands();
    hands[1] = spatial(&[("controller.internal_force", 0.0)]);
    hands[2] = spatial(&[("fingers.fingertip.stiffness_scale", 0.2)]);
    let (events, failed) = laned_against_scalar::<4>(&hands, 750);
    assert!(events > 0, "a contact changed");
    assert!(failed > 0, "a plant diverged");
}

#[test]
fn hands_that_cannot_share_lanes_are_advanced_one_by_one() {
    let planar = HandModel::new(&description("planar-three-finger.toml")).unwrap();
    let kim = HandModel::new(&description("kim-two-finger.toml")).unwrap();
    let hands = [spatial(&[]), planar, kim];
    assert!(hands.iter().all(|hand| hand.control_period() == 0.002));
    laned_against_scalar::<4>(&hands, 20);
}

#[test]
fn a_lane_with_bad_input_fails_as_its_scalar_run_and_leaves_the_others_alone() {
    let hands = four_hands();
    let mut plants: Vec<HandData> = hands.iter().map(HandData::new).collect();
    let mut scalar = plants.clone();
    let torques: Vec<Vec<f64>> = (0..4)
        .map(|lane| vec![if lane == 2 { f64::NAN } else { 0.01 }; 9])
        .collect();
    let mut lane_runs: Vec<LaneRun> = plants
        .iter_mut()
        .zip(&hands)
        .zip(&torques)
        .map(|((plant, hand), torques)| LaneRun {
            hand,
            plant,
            torques,
        })
        .collect();
    let results = advance_in_lanes::<4>(&mut lane_runs, 0.002);
    for lane in 0..4 {
        let expected = scalar[lane].advance(&hands[lane], &torques[lane], 0.002);
        // (NaN torques are refused; the errors hold a NaN, so compare their messages.)
        assert_eq!(
            format!("{:?}", results[lane]),
            format!("{expected:?}"),
            "lane {lane}"
        );
        assert_eq!(results[lane].is_err(), lane == 2);
        if lane != 2 {
            assert!(same_bits(&plants[lane], &scalar[lane]), "lane {lane}");
        }
    }
    // Bad input: a wrong torque count in one run, more runs than lanes.
    let short = [0.0; 2];
    let mut lane_runs: Vec<LaneRun> = plants
        .iter_mut()
        .zip(&hands)
        .map(|(plant, hand)| LaneRun {
            hand,
            plant,
            torques: &short,
        })
        .collect();
    let results = advance_in_lanes::<4>(&mut lane_runs, 0.002);
    assert!(results.iter().all(|result| result
        .as_ref()
        .unwrap_err()
        .to_string()
        .contains("joint torques")));
    let results = advance_in_lanes::<2>(&mut lane_runs, 0.002);
    assert!(results[0]
        .as_ref()
        .unwrap_err()
        .to_string()
        .contains("lane runs"));
}

#[test]
fn every_lane_of_a_finger_is_the_scalar_configuration() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/hands/spatial-three-finger.toml"
    );
    let hand = HandModel::new(&HandDescription::load(std::path::Path::new(path)).unwrap()).unwrap();
    let configurations = [
        [0.0, 0.52, -1.05],
        [0.1, 0.6, -1.1],
        [-0.2, 0.3, -0.9],
        [0.05, 0.55, -1.0],
    ];
    let rates = [0.3, -0.2, 0.5];
    for finger in 0..hand.finger_count() {
        let mut lanes = FingerLanes::<4>::new(&hand, finger).unwrap();
        let positions: Vec<Lanes<4>> = (0..3)
            .map(|j| Lanes::from_fn(|lane| configurations[lane][j]))
            .collect();
        lanes.configure(&hand, &positions).unwrap();
        assert!(lanes.mass_factored());
        let velocities: Vec<Lanes<4>> = (0..3)
            .map(|j| Lanes::from_fn(|lane| rates[j] * (1.0 + lane as f64)))
            .collect();
        let (mut tip, mut coriolis) = ([Lanes::splat(0.0); 4], [Lanes::splat(0.0); 3]);
        lanes
            .velocity_pass(&hand, &velocities, (&mut tip, &mut coriolis))
            .unwrap();
        for (lane, q) in configurations.iter().enumerate() {
            let qd = rates.map(|rate| rate * (1.0 + lane as f64));
            let scalar = hand.finger_kinematics(finger, q, &qd, &hand.initial_object_pose());
            for k in 0..4 {
                assert_eq!(tip[k].0[lane].to_bits(), scalar.tip_velocity[k].to_bits());
            }
            for k in 0..3 {
                assert_eq!(coriolis[k].0[lane].to_bits(), scalar.coriolis[k].to_bits());
            }
            let (jacobian, mass) = (lanes.jacobian(lane), lanes.mass_matrix(lane));
            for r in 0..4 {
                for c in 0..3 {
                    assert_eq!(
                        jacobian[(r, c)].to_bits(),
                        scalar.jacobian[(r, c)].to_bits()
                    );
                }
            }
            for r in 0..3 {
                for c in 0..3 {
                    assert_eq!(mass[(r, c)].to_bits(), scalar.mass_matrix[(r, c)].to_bits());
                }
            }
        }
    }
    assert!(FingerLanes::<4>::new(&hand, 3).is_err());
    let mut lanes = FingerLanes::<2>::new(&hand, 0).unwrap();
    assert!(
        lanes.configure(&hand, &[Lanes::splat(0.0); 2]).is_err(),
        "3 joints, 2 given"
    );
}

#[test]
fn every_lane_is_the_f64_operation() {
    let a = Lanes([1.5, -2.0, 3.25, f64::NAN]);
    let b = Lanes([0.1, 7.0, -0.3, 1.0]);
    let expected = |f: fn(f64, f64) -> f64| Lanes::<4>::from_fn(|lane| f(a.0[lane], b.0[lane]));
    for (got, want) in [
        (a + b, expected(|x, y| x + y)),
        (a - b, expected(|x, y| x - y)),
        (a * b, expected(|x, y| x * y)),
        (a / b, expected(|x, y| x / y)),
    ] {
        for lane in 0..4 {
            assert_eq!(got.0[lane].to_bits(), want.0[lane].to_bits(), "lane {lane}");
        }
    }
    assert_eq!((-a).0[1], 2.0);
    assert_eq!(b.sqrt().0[1], 7.0_f64.sqrt());
    assert!(!a.all_positive(), "negative and NaN lanes");
    assert!(Lanes([1.0, 2.0]).all_positive());
}
