//! Every unit that keeps FMU states, the paper's and those of the shipped hand files, as
//! initialized instances driven through the exported C functions, for the tests of masters that
//! misuse them.
// Unsafe code allowed: drives the units through the library's exported C functions.
#![allow(unsafe_code)]
#![allow(dead_code)]

use std::ffi::CString;
use std::path::PathBuf;

use softfinger_fmu::abi::*;
use softfinger_fmu::declaration::{Causality, Declaration, Kind};
use softfinger_fmu::ffi::*;
use softfinger_fmu::registry::units;
use softfinger_fmu::units::general::{hand_units, HAND_FILE};

/// The shipped hand files (examples/hands/).
pub const HAND_FILES: [&str; 3] = [
    "kim-two-finger.toml",
    "planar-three-finger.toml",
    "spatial-three-finger.toml",
];

/// A unit and what instantiating it needs.
pub struct UnitUnderTest {
    pub declaration: &'static Declaration,
    /// The file URI of the resources (for the units of a hand file).
    pub resources: Option<CString>,
    /// Whether the unit was generated from a hand file.
    pub generated: bool,
}

impl UnitUnderTest {
    /// The control period, the unit's DefaultExperiment step (s).
    pub fn period(&self) -> f64 {
        self.declaration.default_experiment.2
    }

    pub fn name(&self) -> &'static str {
        self.declaration.model_identifier
    }
}

/// A directory holding `hand.toml` for the hand file `file`, and the file's text.
pub fn resources_of(file: &str) -> (PathBuf, String) {
    let source = format!("{}/../examples/hands/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&source).expect("a shipped hand file");
    let directory = std::env::temp_dir().join(format!(
        "softfinger-hostile-{}-{}",
        std::process::id(),
        file.trim_end_matches(".toml")
    ));
    std::fs::create_dir_all(&directory).expect("a temporary directory");
    std::fs::write(directory.join(HAND_FILE), &text).expect("the hand file is written");
    (directory, text)
}

/// Every unit with `canGetAndSetFMUstate`: the paper's, then the shipped hands'.
pub fn units_with_states() -> Vec<UnitUnderTest> {
    let mut list: Vec<UnitUnderTest> = units()
        .iter()
        .map(|unit| unit.declaration())
        .filter(|declaration| declaration.capabilities.fmu_state)
        .map(|declaration| UnitUnderTest {
            declaration,
            resources: None,
            generated: false,
        })
        .collect();
    for file in HAND_FILES {
        let (directory, text) = resources_of(file);
        let uri = CString::new(format!("file://{}", directory.display())).expect("no NUL");
        for unit in hand_units(&text, file).expect("a valid shipped hand") {
            list.push(UnitUnderTest {
                declaration: unit.declaration(),
                resources: Some(uri.clone()),
                generated: true,
            });
        }
    }
    list
}

/// Log lines of the instance are not needed here: the statuses say enough.
pub fn no_callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

/// An instance of `unit` through fmi2Instantiate, freed on drop.
pub struct Component {
    pub raw: fmi2Component,
    real_outputs: Vec<u32>,
}

impl Component {
    /// Instantiated and initialized (start time 0, no stop time).
    pub fn initialized(unit: &UnitUnderTest) -> Component {
        Component::initialized_at(unit, 0.0)
    }

    /// Instantiated and initialized with the start time `start` (s), no stop time.
    pub fn initialized_at(unit: &UnitUnderTest, start: f64) -> Component {
        let guid = CString::new(unit.declaration.guid.clone()).expect("no NUL");
        let resources = unit
            .resources
            .as_ref()
            .map_or(std::ptr::null(), |uri| uri.as_ptr());
        // SAFETY: valid C strings and callbacks that outlive the call.
        let raw = unsafe {
            fmi2Instantiate(
                c"hostile".as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                resources,
                &no_callbacks(),
                0,
                0,
            )
        };
        assert!(!raw.is_null(), "{} instantiates", unit.name());
        let component = Component {
            raw,
            real_outputs: (0..unit.declaration.variables.len() as u32)
                .filter(|&r| {
                    let variable = &unit.declaration.variables[r as usize];
                    variable.causality == Causality::Output && variable.kind == Kind::Real
                })
                .collect(),
        };
        // SAFETY: a live component.
        unsafe {
            assert_eq!(fmi2SetupExperiment(raw, 0, 0.0, start, 0, 0.0), FMI2_OK);
            assert_eq!(fmi2EnterInitializationMode(raw), FMI2_OK);
            assert_eq!(fmi2ExitInitializationMode(raw), FMI2_OK);
        }
        component
    }

    pub fn step(&self, time: f64, step: f64) -> fmi2Status {
        // SAFETY: a live component.
        unsafe { fmi2DoStep(self.raw, time, step, 1) }
    }

    /// The end of the last step (fmi2LastSuccessfulTime), when the state allows asking.
    pub fn time(&self) -> Option<f64> {
        let mut time = 0.0;
        // SAFETY: a live component and a valid out pointer.
        let status = unsafe { fmi2GetRealStatus(self.raw, FMI2_LAST_SUCCESSFUL_TIME, &mut time) };
        (status == FMI2_OK).then_some(time)
    }

    /// Reads every Real output; the status.
    pub fn read_outputs(&self) -> fmi2Status {
        let mut values = vec![0.0; self.real_outputs.len()];
        // SAFETY: a live component and arrays of the stated lengths.
        unsafe {
            fmi2GetReal(
                self.raw,
                self.real_outputs.as_ptr(),
                self.real_outputs.len(),
                values.as_mut_ptr(),
            )
        }
    }

    /// The current state, serialized.
    pub fn serialized_state(&self) -> Vec<u8> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let mut size = 0;
        // SAFETY: a live component, out pointers and a buffer of the reported size.
        unsafe {
            assert_eq!(fmi2GetFMUstate(self.raw, &mut state), FMI2_OK);
            assert_eq!(
                fmi2SerializedFMUstateSize(self.raw, state, &mut size),
                FMI2_OK
            );
            let mut bytes = vec![0u8; size];
            assert_eq!(
                fmi2SerializeFMUstate(self.raw, state, bytes.as_mut_ptr().cast(), size),
                FMI2_OK
            );
            assert_eq!(fmi2FreeFMUstate(self.raw, &mut state), FMI2_OK);
            bytes
        }
    }

    /// fmi2DeSerializeFMUstate into a new state: the status and the state (NULL when refused).
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: a live component and a buffer of the stated length.
        let status = unsafe {
            fmi2DeSerializeFMUstate(self.raw, bytes.as_ptr().cast(), bytes.len(), &mut state)
        };
        (status, state)
    }

    pub fn set_state(&self, state: fmi2FMUstate) -> fmi2Status {
        // SAFETY: a live component; the state is checked by the instance.
        unsafe { fmi2SetFMUstate(self.raw, state) }
    }

    pub fn free_state(&self, mut state: fmi2FMUstate) -> fmi2Status {
        // SAFETY: a live component; the state is checked by the instance.
        unsafe { fmi2FreeFMUstate(self.raw, &mut state) }
    }
}

impl Drop for Component {
    fn drop(&mut self) {
        // SAFETY: the component is live until here.
        unsafe { fmi2FreeInstance(self.raw) }
    }
}
