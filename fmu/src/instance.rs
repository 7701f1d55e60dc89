//! The generic Co-Simulation instance: state machine, argument and value checks, logging, time
//! keeping and FMU state snapshots, for any unit and both standards. The exported C functions
//! in `abi` (FMI 2.0) and `fmi3` (FMI 3.0) only convert pointers and delegate here; the log
//! lines use the names of the standard the instance was created through ([`Standard`]).
//!
//! Every call is checked against the states it is allowed in (FMI 2.0 §4.2.4). Whenever a call
//! fails with fmi2Error the instance enters the error state, where only what FMI 2.0 §2.1.3
//! allows then is accepted: getting values and FMU states, restoring a saved FMU state,
//! fmi2Reset and fmi2FreeInstance. After fmi2Fatal only fmi2FreeInstance is accepted.
//! StepFailed is entered when a unit ends a step with [`StepOutcome::Terminate`] (fmi2Discard,
//! fmi2Terminated true); StepInProgress and StepCanceled are never entered: steps are
//! synchronous.
//!
//! Before any call returns fmi2Error or fmi2Fatal, and on fmi2Terminate, fmi2Reset and
//! fmi2FreeInstance, the unit's safe-state hook runs first ([`Unit::safe_state`]), so that a
//! unit that drives hardware is safe even under masters that call nothing after an error.
//!
//! [`Unit::safe_state`]: crate::unit::Unit::safe_state

use std::ffi::CString;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::Mutex;

use serde::{Deserialize, Serialize};

use crate::declaration::{Causality, Declaration, Kind, Variable};
use crate::ffi::{
    fmi2Status, fmi2Type, FMI2_CO_SIMULATION, FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL, FMI2_OK,
    FMI2_WARNING,
};
pub use crate::lifecycle::Lifecycle;
use crate::lifetime::{self, Alive};
pub use crate::log_categories::LOG_CATEGORIES;
pub use crate::logger::{Logger, Standard};
use crate::registry::{find_unit, RegisteredUnit, UnitState};
use crate::snapshot;
use crate::unit::{
    Environment, SafeStateReason, StepLimits, StepOutcome, CONTINUITY_TOLERANCE,
    LATEST_TIME_IN_PERIODS, SHORTEST_STEP,
};

pub(crate) const INSTANTIATED: u8 = Lifecycle::Instantiated.bit();
pub(crate) const INITIALIZATION: u8 = Lifecycle::InitializationMode.bit();
pub(crate) const STEP_COMPLETE: u8 = Lifecycle::StepComplete.bit();
pub(crate) const TERMINATED: u8 = Lifecycle::Terminated.bit();
pub(crate) const ERROR: u8 = Lifecycle::Error.bit();
pub(crate) const FATAL: u8 = Lifecycle::Fatal.bit();
pub(crate) const STEP_FAILED: u8 = Lifecycle::StepFailed.bit();
/// Every state but Fatal.
pub(crate) const ALIVE: u8 =
    INSTANTIATED | INITIALIZATION | STEP_COMPLETE | TERMINATED | ERROR | STEP_FAILED;
pub(crate) const READABLE: u8 = INITIALIZATION | STEP_COMPLETE | TERMINATED | ERROR | STEP_FAILED;
/// Where the status getters may be called (FMI 2.0 §4.2.4: also after a discarded step).
pub(crate) const STATUS: u8 = STEP_COMPLETE | TERMINATED | STEP_FAILED;
pub(crate) const WRITABLE: u8 = INSTANTIATED | INITIALIZATION | STEP_COMPLETE;

/// An FMI function and the states it may be called in (FMI 2.0 §4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Function {
    /// The C name, e.g. `fmi2DoStep`.
    pub name: &'static str,
    allowed: u8,
}

impl Function {
    pub(crate) const fn new(name: &'static str, allowed: u8) -> Self {
        Function { name, allowed }
    }

    /// Whether the function may be called in `state`.
    pub fn allowed_in(self, state: Lifecycle) -> bool {
        self.allowed & state.bit() != 0
    }
}

/// The per-function table of allowed states.
pub mod functions {
    use super::*;

    /// `fmi2SetDebugLogging` and the states it is allowed in.
    pub const SET_DEBUG_LOGGING: Function = Function::new("fmi2SetDebugLogging", ALIVE);
    /// `fmi2FreeInstance` and the states it is allowed in.
    pub const FREE_INSTANCE: Function = Function::new("fmi2FreeInstance", ALIVE | FATAL);
    /// `fmi2SetupExperiment` and the states it is allowed in.
    pub const SETUP_EXPERIMENT: Function = Function::new("fmi2SetupExperiment", INSTANTIATED);
    /// `fmi2EnterInitializationMode` and the states it is allowed in.
    pub const ENTER_INITIALIZATION_MODE: Function =
        Function::new("fmi2EnterInitializationMode", INSTANTIATED);
    /// `fmi2ExitInitializationMode` and the states it is allowed in.
    pub const EXIT_INITIALIZATION_MODE: Function =
        Function::new("fmi2ExitInitializationMode", INITIALIZATION);
    /// `fmi2Terminate` and the states it is allowed in.
    pub const TERMINATE: Function = Function::new("fmi2Terminate", STEP_COMPLETE | STEP_FAILED);
    /// `fmi2Reset` and the states it is allowed in.
    pub const RESET: Function = Function::new("fmi2Reset", ALIVE);
    /// `fmi2GetReal` and the states it is allowed in.
    pub const GET_REAL: Function = Function::new("fmi2GetReal", READABLE);
    /// `fmi2GetInteger` and the states it is allowed in.
    pub const GET_INTEGER: Function = Function::new("fmi2GetInteger", READABLE);
    /// `fmi2GetBoolean` and the states it is allowed in.
    pub const GET_BOOLEAN: Function = Function::new("fmi2GetBoolean", READABLE);
    /// `fmi2GetString` and the states it is allowed in.
    pub const GET_STRING: Function = Function::new("fmi2GetString", READABLE);
    /// `fmi2SetReal` and the states it is allowed in.
    pub const SET_REAL: Function = Function::new("fmi2SetReal", WRITABLE);
    /// `fmi2SetInteger` and the states it is allowed in.
    pub const SET_INTEGER: Function = Function::new("fmi2SetInteger", WRITABLE);
    /// `fmi2SetBoolean` and the states it is allowed in.
    pub const SET_BOOLEAN: Function = Function::new("fmi2SetBoolean", WRITABLE);
    /// `fmi2SetString` and the states it is allowed in.
    pub const SET_STRING: Function = Function::new("fmi2SetString", WRITABLE);
    /// `fmi2GetFMUstate` and the states it is allowed in.
    pub const GET_FMU_STATE: Function = Function::new("fmi2GetFMUstate", ALIVE);
    /// `fmi2SetFMUstate` and the states it is allowed in.
    pub const SET_FMU_STATE: Function = Function::new("fmi2SetFMUstate", ALIVE);
    /// `fmi2FreeFMUstate` and the states it is allowed in.
    pub const FREE_FMU_STATE: Function = Function::new("fmi2FreeFMUstate", ALIVE);
    /// `fmi2SerializedFMUstateSize` and the states it is allowed in.
    pub const SERIALIZED_FMU_STATE_SIZE: Function =
        Function::new("fmi2SerializedFMUstateSize", ALIVE);
    /// `fmi2SerializeFMUstate` and the states it is allowed in.
    pub const SERIALIZE_FMU_STATE: Function = Function::new("fmi2SerializeFMUstate", ALIVE);
    /// `fmi2DeSerializeFMUstate` and the states it is allowed in.
    pub const DESERIALIZE_FMU_STATE: Function = Function::new("fmi2DeSerializeFMUstate", ALIVE);
    /// `fmi2GetDirectionalDerivative` and the states it is allowed in.
    pub const GET_DIRECTIONAL_DERIVATIVE: Function =
        Function::new("fmi2GetDirectionalDerivative", READABLE);
    /// `fmi2SetRealInputDerivatives` and the states it is allowed in.
    pub const SET_REAL_INPUT_DERIVATIVES: Function =
        Function::new("fmi2SetRealInputDerivatives", WRITABLE);
    /// `fmi2GetRealOutputDerivatives` and the states it is allowed in.
    pub const GET_REAL_OUTPUT_DERIVATIVES: Function = Function::new(
        "fmi2GetRealOutputDerivatives",
        STEP_COMPLETE | TERMINATED | ERROR,
    );
    /// `fmi2DoStep` and the states it is allowed in.
    pub const DO_STEP: Function = Function::new("fmi2DoStep", STEP_COMPLETE);
    /// Only allowed in StepInProgress, which is never entered.
    pub const CANCEL_STEP: Function = Function::new("fmi2CancelStep", 0);
    /// `fmi2GetStatus` and the states it is allowed in.
    pub const GET_STATUS: Function = Function::new("fmi2GetStatus", STATUS);
    /// `fmi2GetRealStatus` and the states it is allowed in.
    pub const GET_REAL_STATUS: Function = Function::new("fmi2GetRealStatus", STATUS);
    /// `fmi2GetIntegerStatus` and the states it is allowed in.
    pub const GET_INTEGER_STATUS: Function = Function::new("fmi2GetIntegerStatus", STATUS);
    /// `fmi2GetBooleanStatus` and the states it is allowed in.
    pub const GET_BOOLEAN_STATUS: Function = Function::new("fmi2GetBooleanStatus", STATUS);
    /// `fmi2GetStringStatus` and the states it is allowed in.
    pub const GET_STRING_STATUS: Function = Function::new("fmi2GetStringStatus", STATUS);
}

const CATEGORY_WARNING: &str = LOG_CATEGORIES[0].0;
const CATEGORY_ERROR: &str = LOG_CATEGORIES[1].0;
const CATEGORY_FATAL: &str = LOG_CATEGORIES[2].0;
const CATEGORY_CALLS: &str = LOG_CATEGORIES[3].0;

/// Why a call failed; the message is logged with the function's name in front.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure(pub String);

impl<T: Into<String>> From<T> for Failure {
    fn from(message: T) -> Self {
        Failure(message.into())
    }
}

/// Result of a checked call.
pub type CallResult<T = ()> = Result<T, Failure>;

/// Runs `body` with the [`Environment`] a unit builds its model in: the resources, and
/// warnings and notes (with `log_calls`) through the master's logger.
fn with_environment<T>(
    logger: &Logger,
    name: &CString,
    log_calls: bool,
    resource_directory: Option<&std::path::Path>,
    body: impl FnOnce(&Environment) -> T,
) -> T {
    let warn = |text: &str| logger.log(name, FMI2_WARNING, CATEGORY_WARNING, text);
    let note = |text: &str| {
        if log_calls {
            logger.log(name, FMI2_OK, CATEGORY_CALLS, text);
        }
    };
    body(&Environment {
        resource_directory,
        warn: &warn,
        note: &note,
    })
}

/// The serialized FMU state (one snapshot); see [`Instance::get_state`].
#[derive(Clone, Debug, PartialEq)]
pub struct SavedState(pub Vec<u8>);

/// What a serialized state holds (the payload of [`crate::snapshot`]'s framing).
#[derive(Serialize, Deserialize)]
struct Snapshot {
    lifecycle: Lifecycle,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    values: Vec<f64>,
    texts: Vec<String>,
    unit_state: Option<Vec<u8>>,
}

/// The distance from `time` to the next larger floating-point number (s).
fn unit_in_last_place(time: f64) -> f64 {
    let magnitude = time.abs();
    f64::from_bits(magnitude.to_bits() + 1) - magnitude
}

/// One instance of one unit.
pub struct Instance {
    name: CString,
    unit: &'static dyn RegisteredUnit,
    logger: Logger,
    log_calls: bool,
    /// The resource directory named by fmuResourceLocation, when it is a local file URI.
    resource_directory: Option<PathBuf>,
    lifecycle: Lifecycle,
    start_time: f64,
    stop_time: Option<f64>,
    /// Current communication point (s).
    time: f64,
    /// Every variable's value, indexed by value reference.
    values: Vec<f64>,
    /// Every String variable's value, indexed by value reference (empty for the others).
    texts: Vec<String>,
    /// `texts` NUL-terminated, for fmi2GetString (valid until the texts change).
    c_texts: Vec<CString>,
    /// Set by a step that ended with [`StepOutcome::Terminate`]: why, until [`Instance::call`]
    /// turns it into fmi2Discard.
    discarded: Option<String>,
    /// Whether the unit asked to end the simulation (fmi2GetBooleanStatus(fmi2Terminated)).
    terminated: bool,
    /// Whether the outputs in `values` belong to the current state and inputs.
    outputs_current: bool,
    state: Box<dyn UnitState>,
    /// The FMU states this instance handed out (fmi2GetFMUstate, fmi2DeSerializeFMUstate),
    /// freed by fmi2FreeFMUstate or with the instance. Boxed, so that each keeps its address
    /// (the master holds it) when the list grows.
    #[allow(clippy::vec_box)]
    saved_states: Vec<Box<SavedState>>,
    /// Keeps what the library holds for its units while the instance lives.
    _alive: Alive,
}

/// Arguments of fmi2Instantiate, already converted from C.
pub struct InstantiateArguments<'a> {
    /// instanceName.
    pub instance_name: Option<&'a str>,
    /// fmuType of fmi2Instantiate (1 is Co-Simulation); none for FMI 3.0, whose
    /// instantiation function names the interface.
    pub fmu_type: Option<fmi2Type>,
    /// fmuGUID (FMI 3.0: instantiationToken).
    pub guid: Option<&'a str>,
    /// The local directory named by fmuResourceLocation (FMI 3.0: resourcePath), or why the
    /// location names none; absent when the master gave none.
    pub resource_directory: Option<Result<PathBuf, String>>,
    /// The master's logger, which also tells the standard.
    pub logger: Logger,
    /// loggingOn.
    pub logging_on: bool,
}

/// Decodes `%XX` escapes of a URI path.
fn percent_decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut index = 0;
    while index < bytes.len() {
        if bytes[index] == b'%' {
            let escape = text
                .get(index + 1..index + 3)
                .and_then(|hex| u8::from_str_radix(hex, 16).ok())
                .ok_or_else(|| format!("bad percent escape at byte {index} of {text:?}"))?;
            decoded.push(escape);
            index += 3;
        } else {
            decoded.push(bytes[index]);
            index += 1;
        }
    }
    String::from_utf8(decoded).map_err(|_| format!("{text:?} is not UTF-8 once decoded"))
}

/// The local directory of a `file:` resource URI: `file:///dir`, `file://localhost/dir` or
/// `file:/dir`, with percent-encoding; a trailing slash is accepted.
pub fn resource_directory(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("resource location {uri:?} is not a file: URI"))?;
    let path = if let Some(authority_and_path) = rest.strip_prefix("//") {
        let slash = authority_and_path
            .find('/')
            .unwrap_or(authority_and_path.len());
        let (host, path) = authority_and_path.split_at(slash);
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location {uri:?} names a remote host {host:?}"
            ));
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location {uri:?} has no absolute path"));
    }
    Ok(PathBuf::from(percent_decode(path)?))
}

/// Model identifiers of the live instances of units that can be instantiated only once per
/// process (`canBeInstantiatedOnlyOncePerProcess`).
static SINGLE_INSTANCES: Mutex<Vec<&'static str>> = Mutex::new(Vec::new());

fn single_instances() -> std::sync::MutexGuard<'static, Vec<&'static str>> {
    lifetime::lock(&SINGLE_INSTANCES)
}

/// Frees the list's storage when the library is unloaded.
pub(crate) fn release_single_instances() {
    drop(std::mem::take(&mut *single_instances()));
}

impl Instance {
    /// fmi2Instantiate: checks the fmuType and the GUID (logging why and returning none on a
    /// mismatch) and copies the name and resource location.
    pub fn instantiate(arguments: InstantiateArguments) -> Option<Box<Instance>> {
        let logger = arguments.logger;
        let standard = logger.standard();
        let name = CString::new(arguments.instance_name.unwrap_or("")).unwrap_or_default();
        let refuse = |text: String| {
            logger.log(
                &name,
                FMI2_ERROR,
                CATEGORY_ERROR,
                &format!(
                    "{}: {}",
                    standard.instantiate_name(),
                    text.replace("fmuGUID", standard.guid_name())
                ),
            );
            None
        };
        if arguments.instance_name.is_none_or(str::is_empty) {
            return refuse("instanceName must be a non-empty string".into());
        }
        if let Some(fmu_type) = arguments.fmu_type.filter(|&t| t != FMI2_CO_SIMULATION) {
            return refuse(format!(
                "fmuType {fmu_type} is not supported: this library implements Co-Simulation (1) \
                 only"
            ));
        }
        let Some(guid) = arguments.guid else {
            return refuse("fmuGUID is NULL".into());
        };
        // Only a unit that reads resources fails without them, naming them; here a location
        // that is not a local directory is only noted.
        let resource_directory = match arguments.resource_directory {
            Some(Ok(directory)) => Some(directory),
            Some(Err(problem)) => {
                logger.log(
                    &name,
                    FMI2_WARNING,
                    CATEGORY_WARNING,
                    &format!(
                        "{}: {problem}; a unit that reads its resources will not find them",
                        standard.instantiate_name()
                    ),
                );
                None
            }
            None => None,
        };
        let unit = match find_unit(guid, resource_directory.as_deref()) {
            Ok(unit) => unit,
            Err(problem) => return refuse(problem),
        };
        let declaration = unit.declaration();
        if declaration.capabilities.once_per_process {
            let mut live = single_instances();
            if live.contains(&declaration.model_identifier) {
                return refuse(format!(
                    "{} is already instantiated in this process and can be instantiated only \
                     once per process (canBeInstantiatedOnlyOncePerProcess); free the other \
                     instance first",
                    declaration.model_identifier
                ));
            }
            live.push(declaration.model_identifier);
        }
        let mut instance = Box::new(Instance {
            name,
            unit,
            logger,
            log_calls: arguments.logging_on,
            resource_directory,
            lifecycle: Lifecycle::Instantiated,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            values: declaration.start_values(),
            texts: declaration.start_texts(),
            c_texts: Vec::new(),
            discarded: None,
            terminated: false,
            outputs_current: false,
            state: unit.new_state(),
            saved_states: Vec::new(),
            _alive: Alive::new(),
        });
        instance.texts_changed();
        instance.trace(&format!(
            "{}: {} ({}), resources at {:?}",
            standard.instantiate_name(),
            declaration.model_identifier,
            declaration.guid,
            instance.resource_directory
        ));
        Some(instance)
    }

    /// The unit's declaration.
    pub fn declaration(&self) -> &'static Declaration {
        self.unit.declaration()
    }

    /// The standard the instance was created through.
    pub fn standard(&self) -> Standard {
        self.logger.standard()
    }

    /// The state the instance is in.
    pub fn lifecycle(&self) -> Lifecycle {
        self.lifecycle
    }

    /// The local resource directory from fmuResourceLocation, if it named one.
    pub fn resource_directory(&self) -> Option<&std::path::Path> {
        self.resource_directory.as_deref()
    }

    fn trace(&self, text: &str) {
        if self.log_calls {
            self.logger.log(&self.name, FMI2_OK, CATEGORY_CALLS, text);
        }
    }

    /// Runs the unit's safe-state hook; a panic in it is caught (and only noted, since this
    /// runs on the way to an error or out of the instance).
    fn safe_state(&self, reason: SafeStateReason) {
        if catch_unwind(AssertUnwindSafe(|| self.state.safe_state(reason))).is_err() {
            self.logger.log(
                &self.name,
                FMI2_FATAL,
                CATEGORY_FATAL,
                &format!("the unit's safe-state hook panicked ({reason:?})"),
            );
        }
    }

    /// Logs a failure of `function` and enters the error state, after the unit's safe state.
    pub fn fail(&mut self, function: Function, failure: &Failure) -> fmi2Status {
        self.safe_state(SafeStateReason::Error);
        self.logger.log(
            &self.name,
            FMI2_ERROR,
            CATEGORY_ERROR,
            &format!("{}: {}", function.name, failure.0),
        );
        if self.lifecycle != Lifecycle::Fatal {
            self.lifecycle = Lifecycle::Error;
        }
        FMI2_ERROR
    }

    /// Logs a panic caught in `function` and enters the fatal state, after the unit's safe
    /// state.
    pub fn fatal(&mut self, function: Function, text: &str) -> fmi2Status {
        self.safe_state(SafeStateReason::Error);
        self.logger.log(
            &self.name,
            FMI2_FATAL,
            CATEGORY_FATAL,
            &format!("{}: internal error (panic): {text}", function.name),
        );
        self.lifecycle = Lifecycle::Fatal;
        FMI2_FATAL
    }

    /// Runs `call` when `function` is allowed in the current state, and turns the outcome into
    /// a status (logging and entering the error state on failure).
    pub fn call(
        &mut self,
        function: Function,
        call: impl FnOnce(&mut Instance) -> CallResult,
    ) -> fmi2Status {
        if !function.allowed_in(self.lifecycle) {
            let state = self.standard().state_name(self.lifecycle);
            let failure = Failure(format!("illegal call in state {state}"));
            return self.fail(function, &failure);
        }
        self.trace(function.name);
        match call(self) {
            Ok(()) => match self.discarded.take() {
                None => FMI2_OK,
                Some(reason) => {
                    self.safe_state(SafeStateReason::Terminated);
                    self.logger.log(
                        &self.name,
                        FMI2_DISCARD,
                        CATEGORY_WARNING,
                        &format!(
                            "{}: {reason}; the unit asks to end the simulation ({})",
                            function.name,
                            self.standard().termination_text()
                        ),
                    );
                    self.lifecycle = Lifecycle::StepFailed;
                    FMI2_DISCARD
                }
            },
            Err(failure) => self.fail(function, &failure),
        }
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> CallResult {
        for category in categories {
            if !LOG_CATEGORIES.iter().any(|(name, _)| name == category) {
                return Err(format!("unknown log category {category:?}").into());
            }
        }
        self.log_calls =
            logging_on && (categories.is_empty() || categories.contains(&CATEGORY_CALLS));
        Ok(())
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> CallResult {
        if !start_time.is_finite() {
            return Err(format!("startTime {start_time} must be finite").into());
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return Err(format!(
                    "stopTime {stop} must be finite and >= startTime {start_time}"
                )
                .into());
            }
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        Ok(())
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.lifecycle = Lifecycle::InitializationMode;
        self.outputs_current = false;
        Ok(())
    }

    /// Builds the model from the parameters unless it is current (the core's validation error
    /// or the unit's own on failure).
    fn prepare(&mut self) -> CallResult {
        with_environment(
            &self.logger,
            &self.name,
            self.log_calls,
            self.resource_directory.as_deref(),
            |environment| {
                self.state
                    .prepare(&mut self.values, &self.texts, environment)
            },
        )
        .map_err(|error| Failure(error.to_string()))
    }

    /// fmi2ExitInitializationMode: builds the model from the parameters.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.prepare()?;
        self.lifecycle = Lifecycle::StepComplete;
        self.outputs_current = false;
        Ok(())
    }

    /// fmi2Terminate: the unit's safe state first.
    pub fn terminate(&mut self) -> CallResult {
        self.safe_state(SafeStateReason::Terminate);
        self.lifecycle = Lifecycle::Terminated;
        Ok(())
    }

    /// Whether the unit asked to end the simulation (fmi2GetBooleanStatus(fmi2Terminated)).
    pub fn terminated_by_unit(&self) -> bool {
        self.terminated
    }

    /// fmi2Reset: the unit's safe state first, then back to the state after fmi2Instantiate,
    /// start values and time included.
    pub fn reset(&mut self) -> CallResult {
        self.safe_state(SafeStateReason::Reset);
        self.values = self.declaration().start_values();
        self.texts = self.declaration().start_texts();
        self.texts_changed();
        self.terminated = false;
        self.discarded = None;
        self.state.clear();
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.outputs_current = false;
        self.lifecycle = Lifecycle::Instantiated;
        Ok(())
    }

    fn variable(&self, value_reference: u32, kind: Kind) -> CallResult<&'static Variable> {
        let variable = self
            .declaration()
            .variable(value_reference)
            .ok_or_else(|| format!("unknown value reference {value_reference}"))?;
        if variable.kind != kind {
            let type_name = |kind| self.standard().kind_name(kind);
            return Err(format!(
                "value reference {value_reference} ({}) is {}, not {}",
                variable.name,
                type_name(variable.kind),
                type_name(kind)
            )
            .into());
        }
        Ok(variable)
    }

    fn refresh_outputs(&mut self) -> CallResult {
        if self.outputs_current {
            return Ok(());
        }
        if self.lifecycle == Lifecycle::InitializationMode {
            self.prepare()?;
        }
        if !self.state.is_prepared() {
            return Err("outputs are not available: the unit was not initialized".into());
        }
        self.state
            .evaluate(&mut self.values, &self.texts, self.time - self.start_time);
        self.outputs_current = true;
        Ok(())
    }

    /// Reads values of `kind`; outputs are computed for the current state and inputs, and an
    /// output that is not finite is an error naming it.
    pub fn get(
        &mut self,
        kind: Kind,
        value_references: &[u32],
        mut write: impl FnMut(usize, f64),
    ) -> CallResult {
        let mut needs_outputs = false;
        for &value_reference in value_references {
            needs_outputs |= self.variable(value_reference, kind)?.causality == Causality::Output;
        }
        if needs_outputs {
            self.refresh_outputs()?;
        }
        for (index, &value_reference) in value_references.iter().enumerate() {
            let value = self.values[value_reference as usize];
            if !value.is_finite() {
                let name = &self.declaration().variables[value_reference as usize].name;
                return Err(format!("{name} is {value}: the unit cannot compute it").into());
            }
            write(index, value);
        }
        Ok(())
    }

    /// Checks that `variable` may be set now.
    fn settable(&self, variable: &Variable) -> CallResult {
        match variable.causality {
            Causality::Output => {
                Err(format!("{} is an output and cannot be set", variable.name).into())
            }
            Causality::Parameter
                if !matches!(
                    self.lifecycle,
                    Lifecycle::Instantiated | Lifecycle::InitializationMode
                ) =>
            {
                Err(format!(
                    "{} is a fixed parameter and cannot be set in state {}",
                    variable.name,
                    self.standard().state_name(self.lifecycle)
                )
                .into())
            }
            _ => Ok(()),
        }
    }

    /// Refreshes the NUL-terminated copies after the texts changed.
    fn texts_changed(&mut self) {
        // A text set through the C API cannot hold a NUL; a start text never does.
        self.c_texts = self
            .texts
            .iter()
            .map(|text| CString::new(text.as_str()).unwrap_or_default())
            .collect();
    }

    /// fmi2GetString: the texts of String variables, NUL-terminated and valid until the texts
    /// change.
    pub fn get_texts(
        &self,
        value_references: &[u32],
        mut write: impl FnMut(usize, &std::ffi::CStr),
    ) -> CallResult {
        for &value_reference in value_references {
            self.variable(value_reference, Kind::String)?;
        }
        for (index, &value_reference) in value_references.iter().enumerate() {
            write(index, &self.c_texts[value_reference as usize]);
        }
        Ok(())
    }

    /// fmi2SetString: checks every value reference, then writes the texts.
    pub fn set_texts(&mut self, value_references: &[u32], texts: &[&str]) -> CallResult {
        for &value_reference in value_references {
            let variable = self.variable(value_reference, Kind::String)?;
            self.settable(variable)?;
        }
        for (&value_reference, &text) in value_references.iter().zip(texts) {
            self.texts[value_reference as usize] = text.to_owned();
        }
        self.texts_changed();
        self.outputs_current = false;
        Ok(())
    }

    /// Writes values of `kind` after checking every one (causality, state, finiteness).
    pub fn set(&mut self, kind: Kind, value_references: &[u32], values: &[f64]) -> CallResult {
        for (&value_reference, &value) in value_references.iter().zip(values) {
            let variable = self.variable(value_reference, kind)?;
            self.settable(variable)?;
            if !value.is_finite() {
                return Err(
                    format!("{} = {value}: the value must be finite", variable.name).into(),
                );
            }
        }
        for (&value_reference, &value) in value_references.iter().zip(values) {
            self.values[value_reference as usize] = value;
        }
        self.outputs_current = false;
        Ok(())
    }

    /// fmi2DoStep: the step must continue the last one, be positive, lie within the unit's
    /// step limits and not pass the stop time (docs/fmi.md, "Steps").
    pub fn do_step(&mut self, current_communication_point: f64, step: f64) -> CallResult {
        if !(step.is_finite() && step > 0.0) {
            return Err(format!("communicationStepSize {step} must be finite and > 0").into());
        }
        let limits = self.state.step_limits();
        // A unit without limits takes one period per step: the step is its scale.
        let scale = limits.map_or(step, |limits| limits.period);
        let tolerance = CONTINUITY_TOLERANCE * scale + 2.0 * unit_in_last_place(self.time);
        let gap = (current_communication_point - self.time).abs();
        if gap.is_nan() || gap > tolerance {
            return Err(format!(
                "currentCommunicationPoint {current_communication_point} does not continue the \
                 last step, which ended at {} (tolerance {tolerance:e} s)",
                self.time
            )
            .into());
        }
        if let Some(StepLimits {
            period,
            max_periods,
        }) = limits
        {
            let shortest = SHORTEST_STEP * period;
            if step < shortest {
                return Err(format!(
                    "communicationStepSize {step} s is below the shortest step, {SHORTEST_STEP:e} \
                     control periods ({shortest:e} s)"
                )
                .into());
            }
            if let Some(max_periods) = max_periods {
                let longest = max_periods as f64 * period;
                if step > longest + CONTINUITY_TOLERANCE * period {
                    return Err(format!(
                        "communicationStepSize {step} s exceeds the longest step, {max_periods} \
                         control periods of {period} s ({longest} s); split it into several steps"
                    )
                    .into());
                }
            }
            let since_start = current_communication_point + step - self.start_time;
            if since_start > LATEST_TIME_IN_PERIODS * period {
                return Err(format!(
                    "the step ends {since_start:e} s after the start time, beyond 2^52 control \
                     periods of {period} s"
                )
                .into());
            }
        }
        let end = current_communication_point + step;
        if end == current_communication_point {
            return Err(format!(
                "communicationStepSize {step} s does not advance the time {end} s (below its \
                 resolution)"
            )
            .into());
        }
        if let Some(stop) = self.stop_time {
            if end > stop + tolerance {
                return Err(format!("the step to {end} passes the stop time {stop}").into());
            }
        }
        let outcome = self.state.step(
            &mut self.values,
            &self.texts,
            current_communication_point - self.start_time,
            step,
        );
        // The outputs change even when the step fails (a unit reports why in them).
        self.outputs_current = false;
        match outcome.map_err(Failure)? {
            StepOutcome::Completed => self.time = end,
            StepOutcome::Terminate(reason) => {
                self.terminated = true;
                self.discarded = Some(reason);
            }
        }
        Ok(())
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the end of the last step (s).
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }

    /// Refuses the FMU state functions for a unit without `canGetAndSetFMUstate`.
    fn check_fmu_state_capability(&self) -> CallResult {
        if self.declaration().capabilities.fmu_state {
            Ok(())
        } else {
            Err(format!(
                "not supported: {} declares canGetAndSetFMUstate=\"false\" (its state is outside \
                 the process)",
                self.declaration().model_identifier
            )
            .into())
        }
    }

    /// fmi2GetFMUstate: a versioned snapshot tagged with the unit's GUID.
    pub fn get_state(&self) -> CallResult<SavedState> {
        self.check_fmu_state_capability()?;
        let snapshot = Snapshot {
            lifecycle: self.lifecycle,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            values: self.values.clone(),
            texts: self.texts.clone(),
            unit_state: self.state.save().map_err(Failure)?,
        };
        let payload =
            postcard::to_stdvec(&snapshot).map_err(|e| format!("cannot encode the state: {e}"))?;
        Ok(SavedState(snapshot::seal(
            &self.declaration().guid,
            &payload,
        )))
    }

    /// Keeps `saved` as one of the instance's FMU states: in `target` when it is one of them
    /// (FMI 2.0: a non-NULL FMUstate is reused), in a new one when `target` is NULL. Returns
    /// where it is.
    pub fn keep_state(
        &mut self,
        target: *const SavedState,
        saved: SavedState,
    ) -> CallResult<*mut SavedState> {
        if target.is_null() {
            self.saved_states.push(Box::new(saved));
            let kept = self.saved_states.last_mut().expect("just pushed");
            return Ok(&mut **kept);
        }
        let kept = self.owned_state_mut(target)?;
        *kept = saved;
        Ok(kept)
    }

    fn owned_state_mut(&mut self, state: *const SavedState) -> CallResult<&mut SavedState> {
        self.saved_states
            .iter_mut()
            .map(|kept| &mut **kept)
            .find(|kept| std::ptr::eq(*kept, state))
            .ok_or_else(|| "the FMUstate is not one of this instance's (or was freed)".into())
    }

    /// One of the instance's FMU states, found by its address.
    pub fn owned_state(&self, state: *const SavedState) -> CallResult<&SavedState> {
        self.saved_states
            .iter()
            .map(|kept| &**kept)
            .find(|kept| std::ptr::eq(*kept, state))
            .ok_or_else(|| "the FMUstate is not one of this instance's (or was freed)".into())
    }

    /// fmi2FreeFMUstate: frees one of the instance's FMU states.
    pub fn free_state(&mut self, state: *const SavedState) -> CallResult {
        let index = self
            .saved_states
            .iter()
            .position(|kept| std::ptr::eq(&**kept, state))
            .ok_or("the FMUstate is not one of this instance's (or was freed)")?;
        self.saved_states.swap_remove(index);
        Ok(())
    }

    /// Checks a serialized state's framing (magic, format, CRC-32, GUID, lengths), decodes
    /// its snapshot and checks every field the instance keeps: lengths, finite and ordered
    /// times, legal parameter and input values, a unit state wherever the lifecycle state
    /// needs one.
    fn decode(&self, bytes: &[u8]) -> CallResult<Snapshot> {
        self.check_fmu_state_capability()?;
        let payload = snapshot::open(bytes, &self.declaration().guid)?;
        let snapshot: Snapshot =
            postcard::from_bytes(payload).map_err(|e| format!("corrupt serialized state: {e}"))?;
        self.check_snapshot(&snapshot)
            .map_err(|problem| format!("the serialized state does not fit the unit: {problem}"))?;
        Ok(snapshot)
    }

    fn check_snapshot(&self, snapshot: &Snapshot) -> Result<(), String> {
        let declaration = self.declaration();
        if snapshot.values.len() != self.values.len() || snapshot.texts.len() != self.texts.len() {
            return Err(format!(
                "it has {} values and {} texts, the unit {} of each",
                snapshot.values.len(),
                snapshot.texts.len(),
                self.values.len()
            ));
        }
        let (start, time) = (snapshot.start_time, snapshot.time);
        if !(start.is_finite() && time.is_finite() && time >= start) {
            return Err(format!(
                "start time {start} and time {time} must be finite, time >= start time"
            ));
        }
        if let Some(stop) = snapshot.stop_time {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!(
                    "stop time {stop} must be finite and >= the start time {start}"
                ));
            }
        }
        match snapshot.lifecycle {
            Lifecycle::Fatal => return Err("it was taken in state Fatal".into()),
            Lifecycle::StepComplete | Lifecycle::Terminated | Lifecycle::StepFailed
                if snapshot.unit_state.is_none() =>
            {
                return Err(format!(
                    "state {} needs the unit's state, which it lacks",
                    self.standard().state_name(snapshot.lifecycle)
                ));
            }
            _ => {}
        }
        for (variable, (&value, text)) in declaration
            .variables
            .iter()
            .zip(snapshot.values.iter().zip(&snapshot.texts))
        {
            if variable.kind != Kind::String && !text.is_empty() {
                return Err(format!("{} carries a text", variable.name));
            }
            // Outputs are computed again before they are read; the rest is what the setters
            // accept.
            let legal = match (variable.causality, variable.kind) {
                (Causality::Output, _) | (_, Kind::String) => true,
                (_, Kind::Real) => value.is_finite(),
                (_, Kind::Integer) => {
                    value.fract() == 0.0
                        && (f64::from(i32::MIN)..=f64::from(i32::MAX)).contains(&value)
                }
                (_, Kind::Boolean) => value == 0.0 || value == 1.0,
            };
            if !legal {
                return Err(format!(
                    "{} = {value} is not a legal {}",
                    variable.name,
                    variable.kind.name()
                ));
            }
        }
        Ok(())
    }

    /// fmi2DeSerializeFMUstate: accepts only a complete state of this unit whose every field
    /// fits it (the unit's state checked against a model built for the state's parameters).
    pub fn check_serialized_state(&self, bytes: &[u8]) -> CallResult<SavedState> {
        let snapshot = self.decode(bytes)?;
        if let Some(unit_state) = &snapshot.unit_state {
            let mut values = snapshot.values.clone();
            with_environment(
                &self.logger,
                &self.name,
                self.log_calls,
                self.resource_directory.as_deref(),
                |environment| {
                    self.state.check(
                        &mut values,
                        &snapshot.texts,
                        environment,
                        unit_state,
                        snapshot.time - snapshot.start_time,
                    )
                },
            )?;
        }
        Ok(SavedState(bytes.to_vec()))
    }

    /// fmi2SetFMUstate: restores values, unit state, times and the lifecycle state.
    pub fn set_state(&mut self, saved: *const SavedState) -> CallResult {
        let snapshot = self.decode(&self.owned_state(saved)?.0)?;
        let mut values = snapshot.values;
        with_environment(
            &self.logger,
            &self.name,
            self.log_calls,
            self.resource_directory.as_deref(),
            |environment| {
                self.state.restore(
                    &mut values,
                    &snapshot.texts,
                    environment,
                    snapshot.unit_state.as_deref(),
                    snapshot.time - snapshot.start_time,
                )
            },
        )
        .map_err(Failure)?;
        self.values = values;
        self.texts = snapshot.texts;
        self.texts_changed();
        self.lifecycle = snapshot.lifecycle;
        self.start_time = snapshot.start_time;
        self.stop_time = snapshot.stop_time;
        self.time = snapshot.time;
        self.outputs_current = false;
        Ok(())
    }
}

impl Drop for Instance {
    /// fmi2FreeInstance: the unit's safe state first, then the instance's memory.
    fn drop(&mut self) {
        self.safe_state(SafeStateReason::Free);
        let declaration = self.declaration();
        if declaration.capabilities.once_per_process {
            single_instances().retain(|&live| live != declaration.model_identifier);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry::units;

    #[test]
    fn resource_uris_of_every_form() {
        let expected = PathBuf::from("/tmp/my fmu/resources");
        for uri in [
            "file:///tmp/my%20fmu/resources",
            "file:/tmp/my%20fmu/resources",
            "file://localhost/tmp/my%20fmu/resources",
        ] {
            assert_eq!(resource_directory(uri).unwrap(), expected, "{uri}");
        }
        assert!(resource_directory("http://host/x").is_err());
        assert!(resource_directory("file://server/x").is_err());
        assert!(resource_directory("file:///bad%2").is_err());
    }

    fn instantiate(guid: &str, resource_location: Option<&str>) -> Option<Box<Instance>> {
        Instance::instantiate(InstantiateArguments {
            instance_name: Some("test"),
            fmu_type: Some(FMI2_CO_SIMULATION),
            guid: Some(guid),
            resource_directory: resource_location.map(resource_directory),
            logger: Logger::Fmi2(crate::ffi::fmi2CallbackFunctions {
                logger: None,
                allocate_memory: None,
                free_memory: None,
                step_finished: None,
                component_environment: std::ptr::null_mut(),
            }),
            logging_on: false,
        })
    }

    #[test]
    fn instantiate_copies_the_resource_directory_and_checks_the_guid() {
        let guid = units()[0].declaration().guid.clone();
        let instance = instantiate(&guid, Some("file:///tmp/unit%20resources")).unwrap();
        assert_eq!(
            instance.resource_directory(),
            Some(std::path::Path::new("/tmp/unit resources"))
        );
        assert_eq!(instance.lifecycle(), Lifecycle::Instantiated);
        let instance = instantiate(&guid, Some("http://example.invalid/")).unwrap();
        assert_eq!(instance.resource_directory(), None);
        assert!(instantiate("{not-a-unit}", None).is_none());
    }

    #[test]
    fn every_failure_enters_the_error_state() {
        let guid = units()[1].declaration().guid.clone();
        let mut instance = instantiate(&guid, None).unwrap();
        let status = instance.call(functions::DO_STEP, |i| i.do_step(0.0, 0.002));
        assert_eq!(
            (status, instance.lifecycle()),
            (FMI2_ERROR, Lifecycle::Error)
        );
        let status = instance.call(functions::RESET, Instance::reset);
        assert_eq!(
            (status, instance.lifecycle()),
            (FMI2_OK, Lifecycle::Instantiated)
        );
        assert_eq!(instance.fatal(functions::DO_STEP, "boom"), FMI2_FATAL);
        assert_eq!(instance.call(functions::RESET, Instance::reset), FMI2_ERROR);
        assert_eq!(instance.lifecycle(), Lifecycle::Fatal);
    }

    #[test]
    fn refused_steps_name_their_bound() {
        let guid = units()[0].declaration().guid.clone();
        let mut instance = instantiate(&guid, None).unwrap();
        instance.setup_experiment(0.0, None).unwrap();
        instance.enter_initialization_mode().unwrap();
        instance.exit_initialization_mode().unwrap();
        let refusal = |instance: &mut Instance, point: f64, step: f64| {
            instance.do_step(point, step).unwrap_err().0
        };
        for step in [1e9, 1e300] {
            let message = refusal(&mut instance, 0.0, step);
            assert!(
                message.contains("exceeds the longest step, 100000 control periods of 0.002 s"),
                "{message}"
            );
        }
        let message = refusal(&mut instance, 0.0, 1e-300);
        assert!(message.contains("below the shortest step"), "{message}");
        let message = refusal(&mut instance, 1e-9, 0.002);
        assert!(
            message.contains("does not continue the last step"),
            "{message}"
        );
        assert_eq!(instance.do_step(0.0, 0.002), Ok(()));
    }

    #[test]
    fn allowed_states_follow_the_table() {
        use functions::*;
        assert!(DO_STEP.allowed_in(Lifecycle::StepComplete));
        assert!(!DO_STEP.allowed_in(Lifecycle::InitializationMode));
        assert!(!GET_REAL.allowed_in(Lifecycle::Instantiated));
        assert!(GET_REAL.allowed_in(Lifecycle::Error));
        assert!(RESET.allowed_in(Lifecycle::Error));
        assert!(!RESET.allowed_in(Lifecycle::Fatal));
        assert!(FREE_INSTANCE.allowed_in(Lifecycle::Fatal));
        assert!(!CANCEL_STEP.allowed_in(Lifecycle::StepComplete));
        assert!(!SET_REAL.allowed_in(Lifecycle::Terminated));
    }
}
