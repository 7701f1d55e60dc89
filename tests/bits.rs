//! The bits of the closed loops, hashed: every shipped hand (and the generated n_f = 2 and 16
//! hands) in every gamma mode, through the general closed loop, the controller sampled on its
//! own from a measurement, the plant's outputs and their derivatives and its Model Exchange
//! path; and every planar scenario in every gamma mode. A restructuring that keeps the
//! arithmetic keeps these hashes; run with `cargo test --release --test bits -- --ignored
//! --nocapture` and compare with [`RECORDED`].

use softfinger::general::{
    GeneralClosedLoop, GeneralMeasurement, GeneralReference, HandControllerData, HandDescription,
    HandModel, PlantOutputs,
};
use softfinger::{ClosedLoop, ContactLaw, GammaMode, Scenario};

/// FNV-1a over the bits of every value.
#[derive(Clone, Copy)]
struct Bits(u64);

impl Bits {
    fn new() -> Bits {
        Bits(0xcbf2_9ce4_8422_2325)
    }

    fn add(&mut self, values: impl IntoIterator<Item = f64>) {
        for value in values {
            for byte in value.to_bits().to_le_bytes() {
                self.0 = (self.0 ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
}

fn manifest(path: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn hands() -> Vec<(String, HandDescription)> {
    let mut hands: Vec<(String, HandDescription)> = [
        "kim-two-finger",
        "planar-three-finger",
        "spatial-three-finger",
    ]
    .iter()
    .map(|name| {
        let path = manifest(&format!("examples/hands/{name}.toml"));
        (name.to_string(), HandDescription::load(&path).unwrap())
    })
    .collect();
    for fingers in [2, 16] {
        hands.push((
            format!("fingers_{fingers}"),
            HandDescription::fingers_around_sphere(fingers),
        ));
    }
    hands
}

const MODES: [GammaMode; 4] = [
    GammaMode::None,
    GammaMode::Model,
    GammaMode::Planned,
    GammaMode::Delayed,
];

/// Periods of each general run (the generated hands are expensive).
fn periods(name: &str, hand: &HandModel) -> usize {
    let whole = (hand.task_duration() / hand.control_period()).round() as usize;
    if name.starts_with("fingers_") {
        whole.min(100)
    } else {
        whole.min(400)
    }
}

/// The hash of one general run: the loop's state, torques and margins at every sample; every
/// 25th sample a controller sampled on its own (measured forces and kinematic ones), the
/// plant's outputs, a directional derivative and ten explicit Euler steps of its continuous
/// view with the contact set updated.
fn general_run(name: &str, description: &HandDescription, mode: GammaMode) -> u64 {
    let mut description = description.clone();
    description.controller.gamma_mode = mode;
    let hand = HandModel::new(&description).unwrap();
    let mut parts = [Bits::new(); 8];
    let mut closed_loop = GeneralClosedLoop::new(&hand).unwrap();
    let mut standalone = HandControllerData::new(&hand);
    let mut kinematic = HandControllerData::new(&hand);
    let mut outputs = PlantOutputs::new(&hand);
    let mut forces = vec![0.0; 4 * hand.finger_count()];
    for period in 0..periods(name, &hand) {
        if closed_loop.step().is_err() {
            parts[0].add([f64::NAN, period as f64]);
            break;
        }
        let plant = closed_loop.plant();
        parts[0].add(plant.state_values().iter().copied());
        parts[0].add(closed_loop.torques().iter().copied());
        parts[0].add(closed_loop.friction_margins().iter().copied());
        parts[0].add(closed_loop.controller().gamma_torques().iter().copied());
        if period % 25 != 0 {
            continue;
        }
        plant.contact_force_vector(&mut forces);
        let velocity = vec![0.0; closed_loop.desired().len()];
        let reference = GeneralReference {
            position: closed_loop.desired(),
            velocity: &velocity,
            acceleration: &velocity,
        };
        let measured = GeneralMeasurement::of_plant(plant, &forces);
        if standalone.compute(&hand, &measured, &reference).is_ok() {
            parts[1].add(standalone.torques().iter().copied());
        }
        let kinematic_measurement = GeneralMeasurement {
            contact_forces: None,
            ..measured
        };
        if kinematic
            .compute(&hand, &kinematic_measurement, &reference)
            .is_ok()
        {
            parts[2].add(kinematic.torques().iter().copied());
        }
        let mut continuous = plant.clone();
        let torques = closed_loop.torques().to_vec();
        continuous.outputs(&hand, &torques, &mut outputs).unwrap();
        parts[3].add(outputs.rate.iter().copied());
        parts[3].add(outputs.indicators.as_flattened().iter().copied());
        let direction: Vec<f64> = (0..outputs.state.len())
            .map(|k| 1.0 + k as f64 * 0.01)
            .collect();
        let torque_direction = vec![0.5; torques.len()];
        continuous
            .output_derivatives(&hand, &torques, &direction, &torque_direction, &mut outputs)
            .unwrap();
        parts[3].add(outputs.rate.iter().copied());
        let mut rate = vec![0.0; continuous.continuous_state_count()];
        for _ in 0..10 {
            continuous
                .continuous_rate(&hand, &torques, &mut rate)
                .unwrap();
            let next: Vec<f64> = continuous
                .state_values()
                .iter()
                .zip(&rate)
                .map(|(x, r)| x + 1e-4 * r)
                .collect();
            continuous.set_continuous_state(&hand, &next).unwrap();
            parts[4].add([f64::from(u8::from(continuous.update_contact_set(&hand)))]);
        }
        parts[4].add(continuous.state_values().iter().copied());
        let closed: Vec<bool> = (0..hand.finger_count())
            .map(|i| continuous.in_contact(i))
            .collect();
        continuous
            .state_derivative(&hand, plant.state_values(), &torques, &closed, &mut rate)
            .unwrap();
        parts[5].add(rate.iter().copied());
        continuous.advance(&hand, &torques, 1e-3).unwrap();
        parts[7].add(continuous.state_values().iter().copied());
        let terms = softfinger::general::model_terms(&hand, plant);
        parts[6].add(terms.alpha.iter().copied());
        parts[6].add(terms.beta.iter().copied());
        parts[6].add(terms.gamma3.iter().copied());
    }
    if std::env::var_os("BITS_PARTS").is_some() {
        println!("{name} {mode:?} parts: {:x?}", parts.map(|part| part.0));
    }
    let mut bits = Bits::new();
    bits.add(parts.map(|part| f64::from_bits(part.0)));
    bits.0
}

fn planar_run(path: &std::path::Path, mode: GammaMode) -> u64 {
    let mut scenario = Scenario::load(path).unwrap();
    scenario.parameters.controller.gamma_mode = mode;
    let mut bits = Bits::new();
    let Ok(closed_loop) = ClosedLoop::new(&scenario.parameters, ContactLaw::Unilateral) else {
        return 0;
    };
    for sample in closed_loop.run(scenario.t_stop) {
        bits.add(sample.values());
    }
    bits.0
}

/// The hashes of the starting commit (bafe7f6), in the order the test prints them.
const RECORDED: &[(&str, u64)] = &[
    ("kim-two-finger None", 0xe69bf3df3686ff78),
    ("kim-two-finger Model", 0x965ab9019e8a035d),
    ("kim-two-finger Planned", 0x0e9941627eb46a1d),
    ("kim-two-finger Delayed", 0x06cf95e416ad75f0),
    ("planar-three-finger None", 0x360fb548d5080cb1),
    ("planar-three-finger Model", 0x7054c9242745b645),
    ("planar-three-finger Planned", 0xa60cc951fa994ad6),
    ("planar-three-finger Delayed", 0xf48791926e2cfad0),
    ("spatial-three-finger None", 0x189e4953f23ff88b),
    ("spatial-three-finger Model", 0xf729fa3374d8a29d),
    ("spatial-three-finger Planned", 0x13a8124c1b56c5b7),
    ("spatial-three-finger Delayed", 0xa2cc6af29f4d49da),
    ("fingers_2 None", 0x59c52d5b769e63e8),
    ("fingers_2 Model", 0x90f8cf5675043c92),
    ("fingers_2 Planned", 0xc2d5775e2923e11a),
    ("fingers_2 Delayed", 0x7c11048b539e30da),
    ("fingers_16 None", 0x556d04dfe6d5c3c5),
    ("fingers_16 Model", 0x44c412d1487fd73c),
    ("fingers_16 Planned", 0x705ba73834cba90c),
    ("fingers_16 Delayed", 0xf0ce4cf9208b66a7),
    ("case-a None", 0xd79fdeff5879eb5a),
    ("case-a Model", 0x5d4026e9c82720a7),
    ("case-a Planned", 0x36fb65194b4f05c5),
    ("case-a Delayed", 0x490201b3f7e98142),
    ("case-b None", 0xd79fdeff5879eb5a),
    ("case-b Model", 0x5d4026e9c82720a7),
    ("case-b Planned", 0x36fb65194b4f05c5),
    ("case-b Delayed", 0x490201b3f7e98142),
    ("case-c-gamma None", 0x460b327931a6ec46),
    ("case-c-gamma Model", 0x66ecfedc138f0f9f),
    ("case-c-gamma Planned", 0xad05855ddeabe88e),
    ("case-c-gamma Delayed", 0x70601f8c1f56a9ec),
    ("case-c None", 0x460b327931a6ec46),
    ("case-c Model", 0x66ecfedc138f0f9f),
    ("case-c Planned", 0xad05855ddeabe88e),
    ("case-c Delayed", 0x70601f8c1f56a9ec),
    ("case-d None", 0x1f023da4f18c051b),
    ("case-d Model", 0x095c85af0e59ceb3),
    ("case-d Planned", 0x2cc85438c45959fa),
    ("case-d Delayed", 0x5cb50504289f4d29),
    ("case-e None", 0xb27acccadb1afb1c),
    ("case-e Model", 0xe054a52be6ba4b65),
    ("case-e Planned", 0xf8d8f310a791739f),
    ("case-e Delayed", 0x3f9dbc5870883fe2),
];

#[test]
#[ignore = "minutes in release; run after a restructuring"]
fn the_closed_loops_keep_their_bits() {
    let mut hashes = Vec::new();
    for (name, description) in hands() {
        for mode in MODES {
            hashes.push((
                format!("{name} {mode:?}"),
                general_run(&name, &description, mode),
            ));
        }
    }
    let mut scenarios: Vec<_> = std::fs::read_dir(manifest("examples/scenarios"))
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .collect();
    scenarios.sort();
    for path in scenarios {
        for mode in MODES {
            let name = path.file_stem().unwrap().to_string_lossy().to_string();
            hashes.push((format!("{name} {mode:?}"), planar_run(&path, mode)));
        }
    }
    for (name, hash) in &hashes {
        println!("    (\"{name}\", {hash:#018x}),");
    }
    if RECORDED.is_empty() {
        return;
    }
    let differences: Vec<_> = hashes
        .iter()
        .zip(RECORDED)
        .filter(|((_, got), (_, recorded))| got != recorded)
        .map(|((name, _), _)| name.clone())
        .collect();
    assert_eq!(hashes.len(), RECORDED.len());
    assert!(differences.is_empty(), "changed bits: {differences:?}");
}
