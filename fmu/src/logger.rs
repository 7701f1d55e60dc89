//! What differs between the FMI 2.0 and FMI 3.0 faces of one instance: the master's logger
//! (FMI 2's variadic callback with the instance name, FMI 3's four-argument one) and the names
//! the log lines use for functions, states and types.
// Unsafe code allowed: calls the master's C logger (FMI 2.0 and 3.0).
#![allow(unsafe_code)]

use std::ffi::{c_char, c_int, c_void, CString};

use crate::declaration::Kind;
use crate::ffi::{fmi2CallbackFunctions, fmi2Status};
use crate::lifecycle::Lifecycle;

/// The standard an instance was created through.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standard {
    /// FMI 2.0 (`fmi2Instantiate`).
    Fmi2,
    /// FMI 3.0 (`fmi3InstantiateCoSimulation`).
    Fmi3,
}

impl Standard {
    /// The name of the function that creates an instance for Model Exchange or (false)
    /// Co-Simulation.
    pub fn instantiate_name(self, model_exchange: bool) -> &'static str {
        match (self, model_exchange) {
            (Standard::Fmi2, _) => "fmi2Instantiate",
            (Standard::Fmi3, false) => "fmi3InstantiateCoSimulation",
            (Standard::Fmi3, true) => "fmi3InstantiateModelExchange",
        }
    }

    /// The name of the argument that identifies the unit.
    pub fn guid_name(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmuGUID",
            Standard::Fmi3 => "instantiationToken",
        }
    }

    /// The standard's name of a state: FMI 3.0 calls StepComplete "StepMode".
    pub fn state_name(self, state: Lifecycle) -> &'static str {
        match (self, state) {
            (Standard::Fmi3, Lifecycle::StepComplete) => "StepMode",
            _ => state.name(),
        }
    }

    /// The standard's name of a variable type (FMI 3.0: Float64, Int32).
    pub fn kind_name(self, kind: Kind) -> &'static str {
        match (self, kind) {
            (Standard::Fmi3, Kind::Real) => "Float64",
            (Standard::Fmi3, Kind::Integer) => "Int32",
            _ => kind.name(),
        }
    }

    /// How a discarded step that ends the simulation is reported to the master.
    pub fn termination_text(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmi2Discard, fmi2Terminated",
            Standard::Fmi3 => "fmi3Discard, terminateSimulation",
        }
    }
}

/// `fmi3LogMessageCallback`: (instanceEnvironment, status, category, message).
pub type Fmi3LogMessage =
    Option<unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char)>;

/// The master's logger and the environment pointer handed back to it.
#[derive(Clone, Copy, Debug)]
pub enum Logger {
    /// FMI 2.0 callbacks.
    Fmi2(fmi2CallbackFunctions),
    /// FMI 3.0 `instanceEnvironment` and `logMessage`.
    Fmi3 {
        /// Passed back to the callback.
        environment: *mut c_void,
        /// May be NULL: then nothing is logged.
        log_message: Fmi3LogMessage,
    },
}

// SAFETY: the environment pointer is only handed back to the master's logger, never dereferenced.
unsafe impl Send for Logger {}

impl Logger {
    /// The standard of this logger.
    pub fn standard(&self) -> Standard {
        match self {
            Logger::Fmi2(_) => Standard::Fmi2,
            Logger::Fmi3 { .. } => Standard::Fmi3,
        }
    }

    /// Logs `text` under `category`; FMI 3's callback has no instance name argument.
    pub fn log(&self, instance_name: &CString, status: fmi2Status, category: &str, text: &str) {
        let text = CString::new(text.replace('\0', " ")).unwrap_or_default();
        let category = CString::new(category).unwrap_or_default();
        match *self {
            Logger::Fmi2(callbacks) => {
                let Some(logger) = callbacks.logger else {
                    return;
                };
                // SAFETY: the master gave this logger for this instance; the format "%s"
                // consumes exactly the one string argument, and every pointer is a valid C
                // string.
                unsafe {
                    logger(
                        callbacks.component_environment,
                        instance_name.as_ptr(),
                        status,
                        category.as_ptr(),
                        c"%s".as_ptr(),
                        text.as_ptr(),
                    );
                }
            }
            Logger::Fmi3 {
                environment,
                log_message,
            } => {
                let Some(log_message) = log_message else {
                    return;
                };
                // The statuses of both standards have the same values (OK 0 .. Fatal 4).
                let status = status as c_int;
                // SAFETY: the master gave this callback for this instance; both strings are
                // valid C strings for the duration of the call.
                unsafe { log_message(environment, status, category.as_ptr(), text.as_ptr()) };
            }
        }
    }
}
