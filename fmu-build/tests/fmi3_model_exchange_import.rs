//! SoftFingerHand through the `fmi` crate's Model Exchange importers (its FMI 3.0 import,
//! `Fmi3Import::instantiate_me`, and its FMI 2.0 one): the same calls in both standards (set the
//! torques, set continuous states, get the derivatives and the event indicators) answer the same
//! bits, in both contact sets; the derivatives of the positions are the velocity states, and the
//! indicators' signs are the contact set. The crate wraps no FMI 3 directional derivatives
//! (0.8 has `get_directional_derivative` for FMI 2 only), so those are not checked here.

use std::collections::HashMap;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common as Fmi2Common, InstanceME as Fmi2InstanceME, ModelExchange as _};
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceME as Fmi3InstanceME;
use fmi::fmi3::{Common as Fmi3Common, Fmi3Model as _, GetSet as _, ModelExchange as _};
use fmi::traits::FmiImport;
use fmi::EventFlags;

mod support;
use support::{bits, fmu_directory};

const HAND: &str = "SoftFingerHand";
/// The object's and the two fingertips' positions and velocities.
const STATES: usize = 6;
/// compression[i] and compressive_force[i] of each fingertip.
const INDICATORS: usize = 4;

/// The hand in one standard, initialized and in Continuous-Time Mode, with the calls the test
/// makes under one name (the instances boxed: their sizes differ by kilobytes).
enum Hand {
    Fmi2(Box<Fmi2InstanceME>),
    Fmi3(Box<Fmi3InstanceME>),
}

impl Hand {
    fn fmi2(import: &Fmi2Import) -> Hand {
        let mut instance = import
            .instantiate_me("hand-fmi2-me", false, false)
            .expect("FMI 2 ME instance");
        instance.setup_experiment(None, 0.0, None).expect("setup");
        instance.enter_initialization_mode().expect("enter init");
        instance.exit_initialization_mode().expect("exit init");
        let mut hand = Hand::Fmi2(Box::new(instance));
        hand.iterate_events();
        hand
    }

    fn fmi3(import: &Fmi3Import) -> Hand {
        let mut instance = import
            .instantiate_me("hand-fmi3-me", false, false)
            .expect("FMI 3 ME instance");
        assert_eq!(Fmi3Common::get_version(&instance), "3.0");
        assert_eq!(instance.get_number_of_continuous_states(), Ok(STATES));
        assert_eq!(instance.get_number_of_event_indicators(), Ok(INDICATORS));
        instance
            .enter_initialization_mode(None, 0.0, None)
            .expect("enter init");
        Fmi3Common::exit_initialization_mode(&mut instance).expect("exit init");
        let mut hand = Hand::Fmi3(Box::new(instance));
        hand.iterate_events();
        hand
    }

    /// Event iteration to its end, then Continuous-Time Mode.
    fn iterate_events(&mut self) {
        let mut flags = EventFlags::default();
        for _ in 0..10 {
            flags.reset();
            match self {
                Hand::Fmi2(instance) => done(instance.new_discrete_states(&mut flags)),
                Hand::Fmi3(instance) => done(instance.update_discrete_states(&mut flags)),
            }
            .expect("event iteration");
            assert!(!flags.terminate_simulation);
            if !flags.discrete_states_need_update {
                match self {
                    Hand::Fmi2(instance) => done(instance.enter_continuous_time_mode()),
                    Hand::Fmi3(instance) => done(instance.enter_continuous_time_mode()),
                }
                .expect("continuous-time mode");
                return;
            }
        }
        panic!("the event iteration did not converge in 10 rounds");
    }

    fn enter_event_mode(&mut self) {
        match self {
            Hand::Fmi2(instance) => done(instance.enter_event_mode()),
            Hand::Fmi3(instance) => done(Fmi3Common::enter_event_mode(instance.as_mut())),
        }
        .expect("event mode");
    }

    fn set_torques(&mut self, references: &[u32], torques: &[f64]) {
        match self {
            Hand::Fmi2(instance) => done(instance.set_real(references, torques)),
            Hand::Fmi3(instance) => done(instance.set_float64(references, torques)),
        }
        .expect("set the torques");
    }

    fn set_time(&mut self, time: f64) {
        match self {
            Hand::Fmi2(instance) => done(instance.set_time(time)),
            Hand::Fmi3(instance) => done(instance.set_time(time)),
        }
        .expect("set the time");
    }

    fn states(&mut self) -> [f64; STATES] {
        let mut states = [0.0; STATES];
        match self {
            Hand::Fmi2(instance) => done(instance.get_continuous_states(&mut states)),
            Hand::Fmi3(instance) => done(instance.get_continuous_states(&mut states)),
        }
        .expect("get the states");
        states
    }

    fn set_states(&mut self, states: &[f64; STATES]) {
        match self {
            Hand::Fmi2(instance) => done(instance.set_continuous_states(states)),
            Hand::Fmi3(instance) => done(instance.set_continuous_states(states)),
        }
        .expect("set the states");
    }

    fn derivatives(&mut self) -> [f64; STATES] {
        let mut derivatives = [0.0; STATES];
        match self {
            Hand::Fmi2(instance) => done(instance.get_derivatives(&mut derivatives)),
            Hand::Fmi3(instance) => {
                done(instance.get_continuous_state_derivatives(&mut derivatives))
            }
        }
        .expect("get the derivatives");
        derivatives
    }

    fn event_indicators(&mut self) -> [f64; INDICATORS] {
        let mut indicators = [0.0; INDICATORS];
        let computed = match self {
            Hand::Fmi2(instance) => instance.get_event_indicators(&mut indicators).ok(),
            Hand::Fmi3(instance) => instance.get_event_indicators(&mut indicators).ok(),
        };
        assert_eq!(computed, Some(true), "the indicators are computed");
        indicators
    }

    fn nominals(&mut self) -> [f64; STATES] {
        let mut nominals = [0.0; STATES];
        match self {
            Hand::Fmi2(instance) => done(instance.get_nominals_of_continuous_states(&mut nominals)),
            Hand::Fmi3(instance) => done(instance.get_nominals_of_continuous_states(&mut nominals)),
        }
        .expect("get the nominals");
        nominals
    }

    fn finish(self) {
        match self {
            Hand::Fmi2(mut instance) => done(Fmi2Common::terminate(instance.as_mut())),
            Hand::Fmi3(mut instance) => done(Fmi3Common::terminate(instance.as_mut())),
        }
        .expect("terminate");
    }
}

/// A call's outcome without its value: the two standards' error types differ.
fn done<T, E: std::fmt::Debug>(result: Result<T, E>) -> Result<(), String> {
    result.map(|_| ()).map_err(|error| format!("{error:?}"))
}

/// Everything the hand answers at one evaluation: derivatives, then indicators.
fn evaluate(hand: &mut Hand, states: &[f64; STATES]) -> ([f64; STATES], [f64; INDICATORS]) {
    hand.set_states(states);
    (hand.derivatives(), hand.event_indicators())
}

/// The names of the continuous states and of their derivatives, in the order of the FMI 2
/// modelDescription's `<Derivatives>` (the order of the state vector).
fn state_layout(import: &Fmi2Import) -> Vec<(String, String)> {
    let description = import.model_description();
    let variables = &description.model_variables.variables;
    // ScalarVariable indices are 1-based.
    let variable = |index: u32| &variables[index as usize - 1];
    description
        .model_structure
        .derivatives
        .unknowns
        .iter()
        .map(|unknown| {
            let derivative = variable(unknown.index);
            let state = match &derivative.elem {
                ScalarVariableElement::Real(real) => {
                    variable(real.derivative.expect("a derivative names its state"))
                }
                other => panic!("{}: {other:?} is not Real", derivative.name),
            };
            (state.name.clone(), derivative.name.clone())
        })
        .collect()
}

/// A small deterministic generator of offsets in [-scale, scale] (no dependency for ten
/// numbers).
struct Offsets(u64);

impl Offsets {
    fn next(&mut self, scale: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        let unit = (self.0 >> 11) as f64 / (1u64 << 53) as f64;
        scale * (2.0 * unit - 1.0)
    }
}

#[test]
fn the_fmi3_model_exchange_hand_answers_as_its_fmi2_twin() {
    let directory = fmu_directory();
    let fmi2_import: Fmi2Import =
        fmi::import::from_path(directory.join(format!("{HAND}.fmu"))).expect("FMI 2 import");
    let fmi3_import: Fmi3Import =
        fmi::import::from_path(fmu_build::fmi3::directory(&directory).join(format!("{HAND}.fmu")))
            .expect("FMI 3 import");
    assert_eq!(fmi3_import.model_description().fmi_version, "3.0");
    // The same value references in both standards (fmi_import.rs checks it for every unit).
    let references: HashMap<String, u32> = fmi2_import
        .model_description()
        .model_variables
        .variables
        .iter()
        .map(|variable| (variable.name.clone(), variable.value_reference))
        .collect();
    let torques = [references["tau[1]"], references["tau[2]"]];
    let layout = state_layout(&fmi2_import);
    assert_eq!(layout.len(), STATES);
    let index = |name: &str| {
        layout
            .iter()
            .position(|(state, _)| state == name)
            .unwrap_or_else(|| panic!("{name} is not a state: {layout:?}"))
    };
    // Each position's derivative is the velocity that is a state too.
    let kinematics: Vec<(usize, usize)> = ["o", "f[1]", "f[2]"]
        .into_iter()
        .map(|body| (index(&format!("x_{body}")), index(&format!("v_{body}"))))
        .collect();
    for &(position, velocity) in &kinematics {
        assert_eq!(layout[position].1, layout[velocity].0, "{layout:?}");
    }
    let finger_velocity = index("v_f[1]");

    let mut hands = [Hand::fmi2(&fmi2_import), Hand::fmi3(&fmi3_import)];
    let initial = hands[0].states();
    assert_eq!(bits(&hands[1].states()), bits(&initial));
    assert_eq!(bits(&hands[1].nominals()), bits(&hands[0].nominals()));

    let mut offsets = Offsets(12);
    for finger_off in [false, true] {
        if finger_off {
            // Fingertip 1 drawn back 1 cm: the new contact set is taken at an event.
            let mut off = initial;
            off[kinematics[1].0] -= 0.01;
            for hand in &mut hands {
                hand.set_states(&off);
                hand.enter_event_mode();
                hand.iterate_events();
            }
        }
        let base = hands[0].states();
        for sample in 0..10 {
            let mut states = base;
            for state in &mut states {
                *state += offsets.next(1e-4);
            }
            let torque = [offsets.next(0.5), offsets.next(0.5)];
            let time = 1e-3 * sample as f64;
            let mut answers = Vec::new();
            for hand in &mut hands {
                hand.set_time(time);
                hand.set_torques(&torques, &torque);
                answers.push(evaluate(hand, &states));
            }
            let (derivatives, indicators) = answers[0];
            assert_eq!(bits(&answers[1].0), bits(&derivatives), "derivatives");
            assert_eq!(bits(&answers[1].1), bits(&indicators), "event indicators");
            // der(x_o) = v_o, der(x_f[i]) = v_f[i].
            for &(position, velocity) in &kinematics {
                assert_eq!(derivatives[position], states[velocity]);
            }
            assert!(derivatives.iter().all(|value| value.is_finite()));
            // The torques reach the finger accelerations.
            let mut pushed = torque;
            pushed[0] += 0.1;
            for hand in &mut hands {
                hand.set_torques(&torques, &pushed);
            }
            let moved: Vec<[f64; STATES]> = hands.iter_mut().map(Hand::derivatives).collect();
            assert_eq!(bits(&moved[1]), bits(&moved[0]));
            assert!(
                moved[0][finger_velocity] > derivatives[finger_velocity],
                "a_f[1] grows with tau[1]"
            );
            // Fingertip i's compression is positive while it touches (1 off, 2 on here).
            assert_eq!(indicators[0] > 0.0, !finger_off, "{indicators:?}");
            assert!(indicators[2] > 0.0, "{indicators:?}");
        }
    }
    for hand in hands {
        hand.finish();
    }
}
