//! Directional derivatives (issue 12) through the exported FMI 2.0 and FMI 3.0 functions:
//! every output / known pair that the committed modelDescription.xml declares in
//! `<ModelStructure>` equals a central finite difference made through the FMU's own set and
//! get calls, within 1e-6 of the largest partial of that output, and every pair it does not
//! declare is 0 as its central difference is, at 10 random states or inputs
//! for each of the paper's cases A-E: the plant `SoftFingerHand` in Model Exchange and
//! Co-Simulation with both fingertips touching and with fingertip 1 off, the controller
//! `SoftFingerController` in Co-Simulation at sample instants (first and later samples, every
//! gamma mode) and between them. Misuse answers Error with a log line naming the problem.
//!
//! The step of the central differences: within a contact set (the plant) and at fixed contact
//! flags and memory (the controller) every output is affine in the states and Real inputs, so
//! a central difference has no truncation error at any step and only round-off, about
//! 1e-16 |y| / h. The step must also keep the contact set: compressions are at least 1.5 mm
//! (case E's grasp) and the random states stay within 0.1 mm and 0.1 mm/s of the grasp, so
//! h = 1e-7 (m, m/s, N m) moves nothing across a contact boundary while the round-off stays
//! below 1e-9 of every row checked (the largest output over its smallest row scale, phi over
//! d phi / d x_f, is 250 rad over 6300 rad/m). The controller's inputs use h = 1e-6 (m, m/s,
//! rad/s, N), where its largest outputs (about 1 N m against partials of at least 1e-4) leave
//! the round-off below 1e-6 as well.
// Unsafe code allowed: drives the units through the library's exported C functions.
#![allow(unsafe_code)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::Path;
use std::sync::Mutex;

use softfinger::scenario::PAPER_CASES as CASES;
use softfinger::{GammaMode, Parameters, Scenario};
use softfinger_fmu::abi::*;
use softfinger_fmu::declaration::{Declaration, Kind};
use softfinger_fmu::ffi::*;
use softfinger_fmu::fmi2_model_exchange::*;
use softfinger_fmu::fmi3::abi::*;
use softfinger_fmu::fmi3::model_exchange::*;
use softfinger_fmu::registry::unit_by_identifier;

const FMI3_OK: c_int = 0;
const FMI3_ERROR: c_int = 3;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Standard {
    Fmi2,
    Fmi3,
}

const STANDARDS: [Standard; 2] = [Standard::Fmi2, Standard::Fmi3];

/// A small deterministic generator (xorshift64*), uniform in [low, high).
struct Random(u64);

impl Random {
    fn uniform(&mut self, low: f64, high: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        low + (high - low) * (bits as f64 / (1u64 << 53) as f64)
    }
}

fn declaration(identifier: &str) -> &'static Declaration {
    unit_by_identifier(identifier)
        .expect("registered")
        .declaration()
}

fn reference(identifier: &str, name: &str) -> u32 {
    declaration(identifier)
        .variables
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("{identifier} has {name}")) as u32
}

fn attribute<'a>(element: &'a str, name: &str) -> &'a str {
    let start = element
        .find(&format!(" {name}=\""))
        .unwrap_or_else(|| panic!("{name} in {element}"))
        + name.len()
        + 3;
    let length = element[start..].find('"').expect("a closing quote");
    &element[start..start + length]
}

/// The declared pairs of the committed modelDescription.xml of `identifier` in `standard`:
/// every Real output with the Real knowns its `dependencies` list (value references).
fn declared_pairs(identifier: &str, standard: Standard) -> Vec<(u32, Vec<u32>)> {
    let directory = match standard {
        Standard::Fmi2 => "modelDescription",
        Standard::Fmi3 => "modelDescription/fmi3",
    };
    let path = format!(
        "{}/../{directory}/{identifier}.xml",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect("the committed modelDescription.xml");
    let variables = &declaration(identifier).variables;
    let real = |reference: u32| variables[reference as usize].kind == Kind::Real;
    let elements: Vec<&str> = match standard {
        Standard::Fmi2 => {
            let outputs = &text[text.find("<Outputs>").expect("<Outputs>")
                ..text.find("</Outputs>").expect("</Outputs>")];
            outputs.split("<Unknown").skip(1).collect()
        }
        Standard::Fmi3 => text.split("<Output ").skip(1).collect(),
    };
    // FMI 2.0 lists 1-based ModelVariables indices, FMI 3.0 value references.
    let offset = u32::from(standard == Standard::Fmi2);
    elements
        .iter()
        .map(|element| {
            let element = format!(
                " {}",
                &element[..element.find("/>").expect("an empty element")]
            );
            let element = element.as_str();
            let key = if standard == Standard::Fmi2 {
                "index"
            } else {
                "valueReference"
            };
            let output = attribute(element, key).parse::<u32>().expect("a number") - offset;
            let knowns = attribute(element, "dependencies")
                .split_whitespace()
                .map(|entry| entry.parse::<u32>().expect("a number") - offset)
                .filter(|&known| real(known))
                .collect();
            (output, knowns)
        })
        .filter(|&(output, _)| real(output))
        .collect()
}

/// Collects the FMI 3 log lines into the Mutex behind `environment`.
unsafe extern "C" fn collect_fmi3(
    environment: *mut c_void,
    _status: c_int,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the environment is the instance's log, which outlives it; the message is a C
    // string.
    let (lines, message) = unsafe {
        (
            &*environment.cast::<Mutex<Vec<String>>>(),
            CStr::from_ptr(message),
        )
    };
    lines
        .lock()
        .expect("not poisoned")
        .push(message.to_string_lossy().into_owned());
}

/// The FMI 2 logger. The C type is variadic; the library always calls it with the format "%s"
/// and one string, which the x86-64 System V convention passes in the sixth integer register,
/// exactly as for this non-variadic function.
unsafe extern "C" fn collect_fmi2(
    environment: *mut c_void,
    _instance: fmi2String,
    _status: fmi2Status,
    _category: fmi2String,
    _format: fmi2String,
    text: *const c_char,
) {
    // SAFETY: as `collect_fmi3`.
    unsafe { collect_fmi3(environment, 0, std::ptr::null(), text) }
}

/// One instance of a unit of this library, driven through either standard's C functions, with
/// its log; freed on drop.
struct Instance {
    raw: *mut c_void,
    standard: Standard,
    identifier: &'static str,
    log: Box<Mutex<Vec<String>>>,
}

impl Instance {
    fn new(identifier: &'static str, standard: Standard, model_exchange: bool) -> Instance {
        let log = Box::new(Mutex::new(Vec::new()));
        let environment = (&*log as *const Mutex<Vec<String>>).cast_mut().cast();
        let guid = CString::new(declaration(identifier).guid.clone()).expect("no NUL");
        // SAFETY: valid C strings; the callbacks and the log outlive the instance.
        let raw = unsafe {
            match standard {
                Standard::Fmi2 => {
                    type Fixed = unsafe extern "C" fn(
                        *mut c_void,
                        fmi2String,
                        fmi2Status,
                        fmi2String,
                        fmi2String,
                        *const c_char,
                    );
                    // See `collect_fmi2`; a C function pointer and an Option of one have the
                    // same representation.
                    let logger = std::mem::transmute::<Fixed, fmi2CallbackLogger>(collect_fmi2);
                    let callbacks = fmi2CallbackFunctions {
                        logger,
                        allocate_memory: None,
                        free_memory: None,
                        step_finished: None,
                        component_environment: environment,
                    };
                    let fmu_type = if model_exchange {
                        FMI2_MODEL_EXCHANGE
                    } else {
                        FMI2_CO_SIMULATION
                    };
                    fmi2Instantiate(
                        c"derivatives".as_ptr(),
                        fmu_type,
                        guid.as_ptr(),
                        std::ptr::null(),
                        &callbacks,
                        0,
                        0,
                    )
                }
                Standard::Fmi3 if model_exchange => fmi3InstantiateModelExchange(
                    c"derivatives".as_ptr(),
                    guid.as_ptr(),
                    std::ptr::null(),
                    0,
                    0,
                    environment,
                    Some(collect_fmi3),
                ),
                Standard::Fmi3 => fmi3InstantiateCoSimulation(
                    c"derivatives".as_ptr(),
                    guid.as_ptr(),
                    std::ptr::null(),
                    0,
                    0,
                    0,
                    0,
                    std::ptr::null(),
                    0,
                    environment,
                    Some(collect_fmi3),
                    std::ptr::null(),
                ),
            }
        };
        assert!(!raw.is_null(), "{identifier} instantiates ({standard:?})");
        Instance {
            raw,
            standard,
            identifier,
            log,
        }
    }

    /// Instantiated with the parameters of `parameters` and initialized (start time 0); a
    /// Model Exchange instance is then in Continuous-Time Mode after the event iteration.
    fn initialized(
        identifier: &'static str,
        standard: Standard,
        model_exchange: bool,
        parameters: &Parameters,
    ) -> Instance {
        let instance = Instance::new(identifier, standard, model_exchange);
        instance.set_parameters(parameters);
        assert!(instance.enter_initialization(), "{:?}", instance.lines());
        // SAFETY: a live instance.
        let status = unsafe {
            match standard {
                Standard::Fmi2 => fmi2ExitInitializationMode(instance.raw) as c_int,
                Standard::Fmi3 => fmi3ExitInitializationMode(instance.raw),
            }
        };
        assert_eq!(status, 0, "{:?}", instance.lines());
        if model_exchange {
            instance.take_contact_set(false);
        }
        instance
    }

    fn lines(&self) -> Vec<String> {
        self.log.lock().expect("not poisoned").clone()
    }

    /// Setup and Initialization Mode; whether both answered OK.
    fn enter_initialization(&self) -> bool {
        // SAFETY: a live instance.
        unsafe {
            match self.standard {
                Standard::Fmi2 => {
                    fmi2SetupExperiment(self.raw, 0, 0.0, 0.0, 0, 0.0) == FMI2_OK
                        && fmi2EnterInitializationMode(self.raw) == FMI2_OK
                }
                Standard::Fmi3 => {
                    fmi3EnterInitializationMode(self.raw, 0, 0.0, 0.0, 0, 0.0) == FMI3_OK
                }
            }
        }
    }

    /// Every parameter of the scenario that the unit declares.
    fn set_parameters(&self, parameters: &Parameters) {
        let mut reals = Vec::new();
        for i in 0..2 {
            let (finger, tip) = (&parameters.fingers[i], &parameters.fingertips[i]);
            let index = i + 1;
            reals.extend([
                (format!("K[{index}]"), tip.normal_stiffness()),
                (format!("B[{index}]"), tip.normal_damping()),
                (format!("m_f[{index}]"), finger.mass),
                (format!("I_m[{index}]"), finger.motor_inertia),
                (format!("D[{index}]"), finger.transmission),
                (
                    format!("l[{index}]"),
                    parameters.object.contacts[i].half_width,
                ),
                (format!("d0[{index}]"), tip.initial_deformation[0]),
            ]);
        }
        let controller = &parameters.controller;
        reals.extend([
            ("m_o".to_owned(), parameters.object.mass),
            ("r_tip".to_owned(), parameters.fingertips[0].radius),
            ("Kp".to_owned(), controller.position_gain),
            ("Kv".to_owned(), controller.velocity_gain),
            ("T_c".to_owned(), controller.period),
        ]);
        let variables = &declaration(self.identifier).variables;
        for (name, value) in reals {
            if let Some(index) = variables.iter().position(|v| v.name == name) {
                assert_eq!(self.set_reals(&[index as u32], &[value]), 0, "{name}");
            }
        }
        if let Some(index) = variables.iter().position(|v| v.name == "gamma_mode") {
            let code = controller.gamma_mode.code();
            let reference = index as u32;
            // SAFETY: a live instance and one-element arrays.
            let status = unsafe {
                match self.standard {
                    Standard::Fmi2 => fmi2SetInteger(self.raw, &reference, 1, &code) as c_int,
                    Standard::Fmi3 => fmi3SetInt32(self.raw, &reference, 1, &code, 1),
                }
            };
            assert_eq!(status, 0);
        }
    }

    fn set_reals(&self, references: &[u32], values: &[f64]) -> c_int {
        let count = references.len();
        // SAFETY: a live instance and arrays of the stated lengths.
        unsafe {
            match self.standard {
                Standard::Fmi2 => {
                    fmi2SetReal(self.raw, references.as_ptr(), count, values.as_ptr()) as c_int
                }
                Standard::Fmi3 => {
                    fmi3SetFloat64(self.raw, references.as_ptr(), count, values.as_ptr(), count)
                }
            }
        }
    }

    fn set_booleans(&self, references: &[u32], values: &[bool]) {
        let count = references.len();
        // SAFETY: a live instance and arrays of the stated lengths.
        let status = unsafe {
            match self.standard {
                Standard::Fmi2 => {
                    let values: Vec<fmi2Boolean> = values.iter().map(|&v| v.into()).collect();
                    fmi2SetBoolean(self.raw, references.as_ptr(), count, values.as_ptr()) as c_int
                }
                Standard::Fmi3 => {
                    let values: Vec<u8> = values.iter().map(|&v| v.into()).collect();
                    fmi3SetBoolean(self.raw, references.as_ptr(), count, values.as_ptr(), count)
                }
            }
        };
        assert_eq!(status, 0);
    }

    fn reals(&self, references: &[u32]) -> Vec<f64> {
        let count = references.len();
        let mut values = vec![f64::NAN; count];
        // SAFETY: a live instance and arrays of the stated lengths.
        let status = unsafe {
            match self.standard {
                Standard::Fmi2 => {
                    fmi2GetReal(self.raw, references.as_ptr(), count, values.as_mut_ptr()) as c_int
                }
                Standard::Fmi3 => fmi3GetFloat64(
                    self.raw,
                    references.as_ptr(),
                    count,
                    values.as_mut_ptr(),
                    count,
                ),
            }
        };
        assert_eq!(status, 0, "{:?}", self.lines());
        values
    }

    fn booleans(&self, references: &[u32]) -> Vec<bool> {
        let count = references.len();
        // SAFETY: a live instance and arrays of the stated lengths.
        unsafe {
            match self.standard {
                Standard::Fmi2 => {
                    let mut values = vec![7; count];
                    let status =
                        fmi2GetBoolean(self.raw, references.as_ptr(), count, values.as_mut_ptr());
                    assert_eq!(status, FMI2_OK);
                    values.iter().map(|&v| v != 0).collect()
                }
                Standard::Fmi3 => {
                    let mut values = vec![7u8; count];
                    let status = fmi3GetBoolean(
                        self.raw,
                        references.as_ptr(),
                        count,
                        values.as_mut_ptr(),
                        count,
                    );
                    assert_eq!(status, FMI3_OK);
                    values.iter().map(|&v| v != 0).collect()
                }
            }
        }
    }

    /// Get*DirectionalDerivative: the status and the sensitivity.
    fn directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> (c_int, Vec<f64>) {
        let mut sensitivity = vec![f64::NAN; unknowns.len()];
        // SAFETY: a live instance and arrays of the stated lengths.
        let status = unsafe {
            raw_directional_derivative(
                self.standard,
                self.raw,
                (unknowns.as_ptr(), unknowns.len()),
                (knowns.as_ptr(), knowns.len()),
                seed.as_ptr(),
                sensitivity.as_mut_ptr(),
            )
        };
        (status, sensitivity)
    }

    fn step(&self, time: f64, step: f64) {
        // SAFETY: a live instance and valid out pointers.
        let status = unsafe {
            match self.standard {
                Standard::Fmi2 => fmi2DoStep(self.raw, time, step, 1) as c_int,
                Standard::Fmi3 => {
                    let (mut event, mut terminate, mut early, mut last) = (0, 0, 0, 0.0);
                    fmi3DoStep(
                        self.raw,
                        time,
                        step,
                        1,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    )
                }
            }
        };
        assert_eq!(status, 0, "{:?}", self.lines());
    }

    /// Model Exchange: overwrites the continuous states (in Continuous-Time Mode).
    fn set_states(&self, states: &[f64]) {
        // SAFETY: a live instance and an array of the stated length.
        let status = unsafe {
            match self.standard {
                Standard::Fmi2 => {
                    fmi2SetContinuousStates(self.raw, states.as_ptr(), states.len()) as c_int
                }
                Standard::Fmi3 => fmi3SetContinuousStates(self.raw, states.as_ptr(), states.len()),
            }
        };
        assert_eq!(status, 0, "{:?}", self.lines());
    }

    /// Model Exchange: the event iteration that takes the contact set the states imply (from
    /// Continuous-Time Mode when `from_continuous_time`, else from Event Mode), back in
    /// Continuous-Time Mode.
    fn take_contact_set(&self, from_continuous_time: bool) {
        // SAFETY: a live instance and valid out pointers.
        unsafe {
            match self.standard {
                Standard::Fmi2 => {
                    if from_continuous_time {
                        assert_eq!(fmi2EnterEventMode(self.raw), FMI2_OK);
                    }
                    let mut info = fmi2EventInfo {
                        new_discrete_states_needed: 0,
                        terminate_simulation: 0,
                        nominals_of_continuous_states_changed: 0,
                        values_of_continuous_states_changed: 0,
                        next_event_time_defined: 0,
                        next_event_time: 0.0,
                    };
                    assert_eq!(fmi2NewDiscreteStates(self.raw, &mut info), FMI2_OK);
                    assert_eq!(fmi2EnterContinuousTimeMode(self.raw), FMI2_OK);
                }
                Standard::Fmi3 => {
                    if from_continuous_time {
                        assert_eq!(fmi3EnterEventMode(self.raw), FMI3_OK);
                    }
                    let (mut update, mut terminate, mut nominals, mut values, mut defined) =
                        (0, 0, 0, 0, 0);
                    let mut next = 0.0;
                    assert_eq!(
                        fmi3UpdateDiscreteStates(
                            self.raw,
                            &mut update,
                            &mut terminate,
                            &mut nominals,
                            &mut values,
                            &mut defined,
                            &mut next,
                        ),
                        FMI3_OK
                    );
                    assert_eq!(fmi3EnterContinuousTimeMode(self.raw), FMI3_OK);
                }
            }
        }
    }
}

/// Get*DirectionalDerivative of `standard` with the pointers as given: unknowns and knowns with
/// their counts, the seed as long as the knowns, the sensitivity as the unknowns.
///
/// # Safety
/// `raw` is NULL or a live instance; each pointer is NULL or holds its count.
unsafe fn raw_directional_derivative(
    standard: Standard,
    raw: *mut c_void,
    (unknowns, unknown_count): (*const u32, usize),
    (knowns, known_count): (*const u32, usize),
    seed: *const f64,
    sensitivity: *mut f64,
) -> c_int {
    // SAFETY: the caller's contract.
    unsafe {
        match standard {
            Standard::Fmi2 => fmi2GetDirectionalDerivative(
                raw,
                unknowns,
                unknown_count,
                knowns,
                known_count,
                seed,
                sensitivity,
            ) as c_int,
            Standard::Fmi3 => fmi3GetDirectionalDerivative(
                raw,
                unknowns,
                unknown_count,
                knowns,
                known_count,
                seed,
                known_count,
                sensitivity,
                unknown_count,
            ),
        }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe {
            match self.standard {
                Standard::Fmi2 => fmi2FreeInstance(self.raw),
                Standard::Fmi3 => fmi3FreeInstance(self.raw),
            }
        }
    }
}

fn scenario(name: &str) -> Parameters {
    let path = format!(
        "{}/../examples/scenarios/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    Scenario::load(Path::new(&path))
        .expect("a shipped scenario")
        .parameters
}

/// Checks the columns of `knowns` at the current state of `instance`, each from one call with
/// every Real output as unknown: a declared pair's directional derivative d unknown / d known
/// against the central difference of the unknown read after `perturb(known, +h)` and
/// `perturb(known, -h)` (`perturb(known, 0)` restores), within 1e-6 of the unknown's largest
/// partial; a pair the ModelStructure does not declare is exactly 0, and so is its central
/// difference (the declared sparsity is true). Then one call with every column and a random
/// seed against the Jacobian times the seed. Returns how many declared pairs were checked.
fn check_columns(
    instance: &Instance,
    pairs: &[(u32, Vec<u32>)],
    knowns: &[u32],
    step: f64,
    random: &mut Random,
    mut perturb: impl FnMut(u32, f64),
    context: &str,
) -> usize {
    let names = &declaration(instance.identifier).variables;
    let unknowns: Vec<u32> = pairs.iter().map(|&(unknown, _)| unknown).collect();
    // Per unknown: (known, exact, central) of its declared pairs.
    let mut rows: Vec<Vec<(u32, f64, f64)>> = vec![Vec::new(); pairs.len()];
    let mut columns = Vec::new();
    for &known in knowns {
        perturb(known, step);
        let up = instance.reals(&unknowns);
        perturb(known, -step);
        let down = instance.reals(&unknowns);
        perturb(known, 0.0);
        let (status, exact) = instance.directional_derivative(&unknowns, &[known], &[1.0]);
        assert_eq!(status, 0, "{context}: {:?}", instance.lines());
        for (row, (unknown, declared)) in pairs.iter().enumerate() {
            let central = (up[row] - down[row]) / (2.0 * step);
            if declared.contains(&known) {
                rows[row].push((known, exact[row], central));
            } else {
                assert!(
                    exact[row] == 0.0 && central == 0.0,
                    "{context}: d {} / d {} is not declared, yet exact {} and central {central}",
                    names[*unknown as usize].name,
                    names[known as usize].name,
                    exact[row]
                );
            }
        }
        columns.push(exact);
    }
    let mut checked = 0;
    for ((unknown, _), row) in pairs.iter().zip(&rows) {
        let scale = row.iter().fold(0.0_f64, |m, &(_, e, _)| m.max(e.abs()));
        for &(known, exact, central) in row {
            assert!(
                (exact - central).abs() <= 1e-6 * scale,
                "{context}: d {} / d {}: exact {exact}, central {central} (row scale {scale})",
                names[*unknown as usize].name,
                names[known as usize].name
            );
            checked += 1;
        }
    }
    let seed: Vec<f64> = knowns.iter().map(|_| random.uniform(-1.0, 1.0)).collect();
    let (status, sensitivity) = instance.directional_derivative(&unknowns, knowns, &seed);
    assert_eq!(status, 0, "{context}: {:?}", instance.lines());
    for (row, value) in sensitivity.iter().enumerate() {
        let terms = columns.iter().zip(&seed).map(|(column, s)| column[row] * s);
        let expected: f64 = terms.clone().sum();
        let size = terms.fold(0.0_f64, |m, t| m.max(t.abs()));
        assert!(
            (value - expected).abs() <= 1e-15 * size * knowns.len() as f64,
            "{context}: J seed {value} vs {expected}"
        );
    }
    checked
}

/// Every known of the declared pairs.
fn knowns_of(pairs: &[(u32, Vec<u32>)]) -> Vec<u32> {
    let mut knowns: Vec<u32> = pairs.iter().flat_map(|(_, k)| k.clone()).collect();
    knowns.sort_unstable();
    knowns.dedup();
    knowns
}

const HAND: &str = "SoftFingerHand";

/// The hand's continuous states in state order (the ModelExchange order [x_f, v_f, x_o, v_o]).
fn hand_states() -> Vec<u32> {
    ["x_f[1]", "x_f[2]", "v_f[1]", "v_f[2]", "x_o", "v_o"]
        .iter()
        .map(|name| reference(HAND, name))
        .collect()
}

fn hand_torques() -> [u32; 2] {
    [reference(HAND, "tau[1]"), reference(HAND, "tau[2]")]
}

fn hand_contacts() -> [u32; 2] {
    [reference(HAND, "contact[1]"), reference(HAND, "contact[2]")]
}

/// Checks every declared pair of a Model Exchange hand at `states` and `torques` by central
/// differences of its own outputs over fmi2SetContinuousStates / fmi2SetReal (the contact set
/// frozen, as between events).
fn check_model_exchange_hand(
    hand: &Instance,
    pairs: &[(u32, Vec<u32>)],
    states: &[f64],
    torques: &[f64; 2],
    random: &mut Random,
    context: &str,
) -> usize {
    let state_references = hand_states();
    hand.set_states(states);
    assert_eq!(hand.set_reals(&hand_torques(), torques), 0);
    let step = 1e-7;
    check_columns(
        hand,
        pairs,
        &knowns_of(pairs),
        step,
        random,
        |known, offset| {
            if let Some(index) = state_references.iter().position(|&s| s == known) {
                let mut moved = states.to_vec();
                moved[index] += offset;
                hand.set_states(&moved);
            } else {
                let finger = hand_torques()
                    .iter()
                    .position(|&t| t == known)
                    .expect("a state or a torque");
                let mut moved = *torques;
                moved[finger] += offset;
                assert_eq!(hand.set_reals(&hand_torques(), &moved), 0);
            }
        },
        context,
    )
}

#[test]
fn the_model_exchange_hand_matches_central_differences_in_both_contact_sets() {
    let mut random = Random(0x5eed_0001);
    for standard in STANDARDS {
        let pairs = declared_pairs(HAND, standard);
        assert_eq!(pairs.len(), 21, "every Real output of the hand is declared");
        let mut checked = 0;
        for case in CASES {
            let parameters = scenario(case);
            for finger_off in [false, true] {
                let hand = Instance::initialized(HAND, standard, true, &parameters);
                let mut grasp = hand.reals(&hand_states());
                if finger_off {
                    // Fingertip 1 pulled back 10 mm, far beyond its compression.
                    grasp[0] -= 0.01;
                    hand.set_states(&grasp);
                    hand.take_contact_set(true);
                }
                assert_eq!(
                    hand.booleans(&hand_contacts()),
                    [!finger_off, true],
                    "{case}"
                );
                for sample in 0..10 {
                    let states: Vec<f64> = grasp
                        .iter()
                        .map(|x| x + random.uniform(-1e-4, 1e-4))
                        .collect();
                    let torques = [random.uniform(-0.5, 0.5), random.uniform(-0.5, 0.5)];
                    let context =
                        format!("{standard:?} ME {case} finger 1 off {finger_off} #{sample}");
                    checked += check_model_exchange_hand(
                        &hand,
                        &pairs,
                        &states,
                        &torques,
                        &mut random,
                        &context,
                    );
                }
            }
        }
        // 21 outputs on 6 states, and a_f[i] on tau[i] too.
        assert_eq!(checked, CASES.len() * 2 * 10 * (21 * 6 + 2));
    }
}

#[test]
fn the_co_simulation_hand_matches_central_differences_in_both_contact_sets() {
    let mut random = Random(0x5eed_0002);
    let (states, torques) = (hand_states(), hand_torques());
    for standard in STANDARDS {
        let pairs = declared_pairs(HAND, standard);
        for case in CASES {
            let parameters = scenario(case);
            for finger_off in [false, true] {
                for sample in 0..10 {
                    let context =
                        format!("{standard:?} CS {case} finger 1 off {finger_off} #{sample}");
                    // A random state reached by stepping over a random time. Both touching:
                    // the grasp's torques D_i K_i d0_i, which hold every body at rest, with
                    // noise. Fingertip 1 off: finger 1 pulled back hard enough to open within
                    // 50 ms, finger 2 pushing so that it and the object accelerate together with
                    // the grasp force kept, so that contact 2 stays closed.
                    let hand = Instance::initialized(HAND, standard, false, &parameters);
                    let grasp: Vec<f64> = (0..2)
                        .map(|i| {
                            let (finger, tip) = (&parameters.fingers[i], &parameters.fingertips[i]);
                            finger.transmission
                                * tip.normal_stiffness()
                                * tip.initial_deformation[0]
                        })
                        .collect();
                    let noise = [random.uniform(-1e-4, 1e-4), random.uniform(-1e-4, 1e-4)];
                    let held = if finger_off {
                        let finger = &parameters.fingers[1];
                        let carried = (parameters.object.mass + finger.effective_mass())
                            / parameters.object.mass;
                        [-0.02, grasp[1] * carried + noise[1]]
                    } else {
                        [grasp[0] + noise[0], grasp[1] + noise[1]]
                    };
                    assert_eq!(hand.set_reals(&torques, &held), 0);
                    let duration = if finger_off { 0.1 } else { 0.0 } + random.uniform(0.001, 0.02);
                    hand.step(0.0, duration);
                    assert_eq!(
                        hand.booleans(&hand_contacts()),
                        [!finger_off, true],
                        "{context}"
                    );
                    // The torques: central differences through the CS unit's own set and get.
                    let applied = [random.uniform(-0.5, 0.5), random.uniform(-0.5, 0.5)];
                    assert_eq!(hand.set_reals(&torques, &applied), 0);
                    let through = check_columns(
                        &hand,
                        &pairs,
                        &torques,
                        1e-7,
                        &mut random,
                        |known, offset| {
                            let finger =
                                torques.iter().position(|&t| t == known).expect("a torque");
                            let mut moved = applied;
                            moved[finger] += offset;
                            assert_eq!(hand.set_reals(&torques, &moved), 0);
                        },
                        &context,
                    );
                    assert_eq!(through, 2, "only a_f[i] feeds tau[i] through");
                    // The states cannot be set in Co-Simulation: a Model Exchange instance at
                    // the same state and torques makes the central differences, and the CS
                    // unit's partials must equal the ME unit's there.
                    let point = hand.reals(&states);
                    let twin = Instance::initialized(HAND, standard, true, &parameters);
                    twin.set_states(&point);
                    twin.take_contact_set(true);
                    assert_eq!(
                        twin.booleans(&hand_contacts()),
                        hand.booleans(&hand_contacts()),
                        "{context}: the same contact set"
                    );
                    check_model_exchange_hand(
                        &twin,
                        &pairs,
                        &point,
                        &applied,
                        &mut random,
                        &context,
                    );
                    for (unknown, knowns) in &pairs {
                        let seed = vec![1.0; 1];
                        for &known in knowns {
                            let (status, co_simulation) =
                                hand.directional_derivative(&[*unknown], &[known], &seed);
                            let (twin_status, model_exchange) =
                                twin.directional_derivative(&[*unknown], &[known], &seed);
                            assert_eq!((status, twin_status), (0, 0), "{context}");
                            assert_eq!(co_simulation, model_exchange, "{context}");
                        }
                    }
                }
            }
        }
    }
}

const CONTROLLER: &str = "SoftFingerController";

/// The controller's Real inputs and contact flags.
fn controller_inputs() -> (Vec<u32>, [u32; 2]) {
    let reals = [
        "x_o",
        "v_o",
        "phi_dot[1]",
        "phi_dot[2]",
        "f_c[1]",
        "f_c[2]",
        "x_d",
        "v_d",
        "a_d",
    ]
    .iter()
    .map(|name| reference(CONTROLLER, name))
    .collect();
    (
        reals,
        [
            reference(CONTROLLER, "contact[1]"),
            reference(CONTROLLER, "contact[2]"),
        ],
    )
}

/// Random measurements about the grasp and a reference along the move.
fn random_inputs(random: &mut Random) -> Vec<f64> {
    vec![
        random.uniform(-1e-3, 1e-3),
        random.uniform(-0.03, 0.03),
        random.uniform(-200.0, 200.0),
        random.uniform(-200.0, 200.0),
        random.uniform(0.5, 5.0),
        random.uniform(-5.0, -0.5),
        random.uniform(-1e-3, 1e-3),
        random.uniform(0.0, 0.03),
        random.uniform(-0.1, 0.1),
    ]
}

#[test]
fn the_controller_matches_central_differences_at_and_between_samples() {
    let mut random = Random(0x5eed_0003);
    let (reals, flags) = controller_inputs();
    for standard in STANDARDS {
        let pairs = declared_pairs(CONTROLLER, standard);
        assert_eq!(pairs.len(), 5, "tau[i], tau_gamma[i], e_o");
        let mut nonzero = 0;
        for case in CASES {
            for mode in GammaMode::ALL {
                let mut parameters = scenario(case);
                parameters.controller.gamma_mode = mode;
                let period = parameters.controller.period;
                for sample in 0..10 {
                    let context = format!("{standard:?} {case} {mode:?} #{sample}");
                    let controller =
                        Instance::initialized(CONTROLLER, standard, false, &parameters);
                    // Sample 0 is the first (fresh memory); later ones after committed samples.
                    let committed = sample % 4;
                    for k in 0..committed {
                        assert_eq!(controller.set_reals(&reals, &random_inputs(&mut random)), 0);
                        controller.set_booleans(&flags, &[true, true]);
                        controller.step(k as f64 * period, period);
                    }
                    let set =
                        [[true, true], [false, true], [true, false], [false, false]][sample % 4];
                    controller.set_booleans(&flags, &set);
                    let inputs = random_inputs(&mut random);
                    assert_eq!(controller.set_reals(&reals, &inputs), 0);
                    let check = |random: &mut Random, context: &str| {
                        check_columns(
                            &controller,
                            &pairs,
                            &reals,
                            1e-6,
                            random,
                            |known, offset| {
                                let index =
                                    reals.iter().position(|&r| r == known).expect("an input");
                                let mut moved = inputs.clone();
                                moved[index] += offset;
                                assert_eq!(controller.set_reals(&reals, &moved), 0);
                            },
                            context,
                        )
                    };
                    assert_eq!(check(&mut random, &context), 2 * 9 * 2 + 2);
                    let (_, partial) = controller.directional_derivative(
                        &[reference(CONTROLLER, "tau[1]")],
                        &[reference(CONTROLLER, "a_d")],
                        &[1.0],
                    );
                    nonzero += usize::from(partial[0] != 0.0);
                    // Half a period later the torques are held: every partial is 0, and so is
                    // every central difference.
                    controller.step(committed as f64 * period, period / 2.0);
                    check(&mut random, &format!("{context}, between samples"));
                    for (unknown, knowns) in &pairs {
                        let (status, zeros) = controller.directional_derivative(
                            &vec![*unknown; knowns.len()],
                            &[knowns[0]],
                            &[1.0],
                        );
                        assert_eq!(status, 0);
                        assert!(zeros.iter().all(|&z| z == 0.0), "{context}: {zeros:?}");
                    }
                }
            }
        }
        // At a sample d tau / d a_d = alpha (plus the planned mode's feed-forward): never 0.
        assert_eq!(nonzero, CASES.len() * GammaMode::ALL.len() * 10);
    }
}

/// A fresh instance of `identifier` for `standard`, initialized with case A in
/// Co-Simulation, for one misuse.
fn case_a(identifier: &'static str, standard: Standard) -> Instance {
    Instance::initialized(identifier, standard, false, &Parameters::paper_case_a())
}

/// The status of a refused call must be Error and its log line must contain `reason`.
fn assert_refused(instance: &Instance, status: c_int, reason: &str) {
    let error = match instance.standard {
        Standard::Fmi2 => FMI2_ERROR as c_int,
        Standard::Fmi3 => FMI3_ERROR,
    };
    let lines = instance.lines();
    assert_eq!(status, error, "{lines:?}");
    let name = match instance.standard {
        Standard::Fmi2 => "fmi2GetDirectionalDerivative: ",
        Standard::Fmi3 => "fmi3GetDirectionalDerivative: ",
    };
    assert!(
        lines
            .iter()
            .any(|line| line.starts_with(name) && line.contains(reason)),
        "{reason:?} in {lines:?}"
    );
}

#[test]
fn misuse_answers_error_with_a_log_line() {
    let hand = |name: &str| reference(HAND, name);
    let controller = |name: &str| reference(CONTROLLER, name);
    for standard in STANDARDS {
        let trajectory = reference("TrapezoidalTrajectory", "x_d");
        let not_a_known = "is not a known: the knowns are the Real variables the ModelStructure";
        // (unit, unknown, known, seed, what the log line says), one fresh instance each.
        let misuse: [(&'static str, u32, u32, f64, &str); 10] = [
            // Unknown value references, as unknown and as known.
            (
                HAND,
                9999,
                hand("tau[1]"),
                1.0,
                "unknown value reference 9999",
            ),
            (
                HAND,
                hand("a_f[1]"),
                9999,
                1.0,
                "unknown value reference 9999",
            ),
            // Knowns that are none: a parameter, an output that is no state, a Boolean input.
            (HAND, hand("x_o"), hand("K[1]"), 1.0, not_a_known),
            (HAND, hand("x_o"), hand("d[1]"), 1.0, not_a_known),
            (
                CONTROLLER,
                controller("tau[1]"),
                controller("contact[1]"),
                1.0,
                not_a_known,
            ),
            // Unknowns that are not Real outputs: an input, a Boolean output.
            (
                HAND,
                hand("tau[1]"),
                hand("tau[1]"),
                1.0,
                "tau[1] is not a Real output",
            ),
            (
                HAND,
                hand("contact[1]"),
                hand("x_o"),
                1.0,
                "contact[1] is not a Real output",
            ),
            // A seed that is not finite.
            (
                HAND,
                hand("a_f[1]"),
                hand("tau[1]"),
                f64::NAN,
                "the seed NaN of tau[1] must be finite",
            ),
            (
                HAND,
                hand("a_f[1]"),
                hand("tau[1]"),
                f64::INFINITY,
                "the seed inf of tau[1] must be finite",
            ),
            // A unit that provides none.
            (
                "TrapezoidalTrajectory",
                trajectory,
                trajectory,
                1.0,
                "TrapezoidalTrajectory provides no directional derivatives in Co-Simulation",
            ),
        ];
        for (identifier, unknown, known, seed, reason) in misuse {
            let instance = case_a(identifier, standard);
            let (status, _) = instance.directional_derivative(&[unknown], &[known], &[seed]);
            assert_refused(&instance, status, reason);
        }

        // Wrong states: before initialization, and in Initialization Mode.
        let instance = Instance::new(HAND, standard, false);
        let (status, _) =
            instance.directional_derivative(&[hand("a_f[1]")], &[hand("tau[1]")], &[1.0]);
        assert_refused(&instance, status, "illegal call in state");
        let instance = Instance::new(CONTROLLER, standard, false);
        assert!(instance.enter_initialization());
        let (status, _) =
            instance.directional_derivative(&[controller("tau[1]")], &[controller("x_o")], &[1.0]);
        assert_refused(&instance, status, "not supported in Initialization Mode");

        // NULL arrays with a count, and a NULL instance.
        let instance = case_a(HAND, standard);
        let mut sensitivity = [0.0];
        let known = hand("tau[1]");
        // SAFETY: a live instance; the NULL array is the misuse under test.
        let status = unsafe {
            raw_directional_derivative(
                standard,
                instance.raw,
                (std::ptr::null(), 1),
                (&known, 1),
                [1.0].as_ptr(),
                sensitivity.as_mut_ptr(),
            )
        };
        assert_refused(&instance, status, "NULL");
        // SAFETY: a NULL instance is the misuse under test.
        let status = unsafe {
            raw_directional_derivative(
                standard,
                std::ptr::null_mut(),
                (&known, 1),
                (&known, 1),
                [1.0].as_ptr(),
                sensitivity.as_mut_ptr(),
            )
        };
        assert_eq!(status, 3, "a NULL instance answers Error");
    }
    // FMI 3: a seed or sensitivity whose length is not the count of scalars.
    let instance = case_a(HAND, Standard::Fmi3);
    let (unknown, known) = (hand("a_f[1]"), hand("tau[1]"));
    let mut sensitivity = [0.0; 2];
    // SAFETY: a live instance and arrays at least as long as the counts given.
    let status = unsafe {
        fmi3GetDirectionalDerivative(
            instance.raw,
            &unknown,
            1,
            &known,
            1,
            [1.0, 1.0].as_ptr(),
            2,
            sensitivity.as_mut_ptr(),
            1,
        )
    };
    assert_refused(&instance, status, "nSeed must equal nKnowns");
}
