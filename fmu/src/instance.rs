//! The generic instance: its state machine, logging, time keeping and lifecycle calls, for any
//! unit, both standards and both interfaces (Co-Simulation, Model Exchange). The exported C
//! functions in `abi`, `fmi2_model_exchange` (FMI 2.0) and `fmi3` (FMI 3.0) only convert
//! pointers and delegate here; the log lines use the names of the standard the instance was
//! created through ([`Standard`]). Its other jobs are in the files below `instance/`: values,
//! Co-Simulation steps, Model Exchange, directional derivatives, FMU states.
//!
//! Every call is checked against the states it is allowed in ([`crate::function_table`]).
//! Whenever a call fails with fmi2Error the instance enters the error state, where only what
//! FMI 2.0 §2.1.3 allows then is accepted: getting values and FMU states, restoring a saved FMU
//! state, fmi2Reset and fmi2FreeInstance. After fmi2Fatal only fmi2FreeInstance is accepted.
//! StepFailed is entered when a unit ends a step with [`StepOutcome::Terminate`] (fmi2Discard,
//! fmi2Terminated true); StepInProgress and StepCanceled are never entered: steps are
//! synchronous.
//!
//! Before any call returns fmi2Error or fmi2Fatal, and on fmi2Terminate, fmi2Reset and
//! fmi2FreeInstance, the unit's safe-state hook runs first ([`Unit::safe_state`]), so that a
//! unit that drives hardware is safe even under masters that call nothing after an error.
//!
//! [`Unit::safe_state`]: crate::unit::Unit::safe_state
//! [`StepOutcome::Terminate`]: crate::unit::StepOutcome::Terminate

mod derivatives;
mod fmu_state;
mod instantiate;
mod model_exchange;
mod step;
mod values;

use std::ffi::CString;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::Mutex;

use crate::declaration::Declaration;
use crate::ffi::{
    fmi2Status, fmi2Type, FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL, FMI2_OK, FMI2_WARNING,
};
pub use crate::function_table::{functions, Function};
pub use crate::lifecycle::Lifecycle;
use crate::lifetime::{self, Alive};
pub use crate::log_categories::LOG_CATEGORIES;
pub use crate::logger::{Logger, Standard};
use crate::registry::{Hooks, RegisteredUnit, UnitState};
pub use crate::resource_uri::resource_directory;
use crate::unit::{Environment, SafeStateReason};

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

/// One instance of one unit.
pub struct Instance {
    name: CString,
    unit: &'static dyn RegisteredUnit,
    logger: Logger,
    log_calls: bool,
    /// Whether the instance was created for Model Exchange (else Co-Simulation).
    model_exchange: bool,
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
    /// fmuType of fmi2Instantiate: Model Exchange (0) or Co-Simulation (1); FMI 3.0 passes
    /// the one its instantiation function names.
    pub fmu_type: fmi2Type,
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

    /// Runs `body` on the unit's hooks on its model and data, bound to the values at `time`
    /// (s); the model is built first in Initialization Mode. Without a model, an error saying
    /// that `what` (plural) are not available.
    fn with_hooks<T>(
        &mut self,
        what: &str,
        time: f64,
        body: impl FnOnce(&mut dyn Hooks) -> T,
    ) -> CallResult<T> {
        if self.lifecycle == Lifecycle::InitializationMode {
            self.prepare()?;
        }
        let (mut body, mut result) = (Some(body), None);
        let time = time - self.start_time;
        self.state
            .with_hooks(&mut self.values, &self.texts, time, &mut |hooks| {
                result = body.take().map(|body| body(hooks));
            });
        result
            .ok_or_else(|| format!("{what} are not available: the unit was not initialized").into())
    }

    /// fmi2ExitInitializationMode: builds the model from the parameters; Co-Simulation goes on
    /// in StepComplete, Model Exchange in Event Mode.
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.prepare()?;
        self.lifecycle = if self.model_exchange {
            Lifecycle::EventMode
        } else {
            Lifecycle::StepComplete
        };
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
    use crate::ffi::FMI2_CO_SIMULATION;
    use crate::registry::units;

    fn instantiate(guid: &str, resource_location: Option<&str>) -> Option<Box<Instance>> {
        Instance::instantiate(InstantiateArguments {
            instance_name: Some("test"),
            fmu_type: FMI2_CO_SIMULATION,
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
}
