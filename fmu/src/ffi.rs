//! The C types of the FMI 2.0 headers (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`) that the
//! exported functions use. The integration tests check them against the `fmi` crate's
//! bindings generated from the official headers.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_uint, c_void};

// The enumerations are C enums without negative values: `unsigned int` with gcc and clang.

/// `fmi2Status`.
pub type fmi2Status = c_uint;
/// `fmi2OK`.
pub const FMI2_OK: fmi2Status = 0;
/// `fmi2Warning`.
pub const FMI2_WARNING: fmi2Status = 1;
/// `fmi2Discard`.
pub const FMI2_DISCARD: fmi2Status = 2;
/// `fmi2Error`.
pub const FMI2_ERROR: fmi2Status = 3;
/// `fmi2Fatal`.
pub const FMI2_FATAL: fmi2Status = 4;

/// `fmi2Type`: `fmi2ModelExchange` = 0, `fmi2CoSimulation` = 1.
pub type fmi2Type = c_uint;
/// `fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: fmi2Type = 1;

/// `fmi2StatusKind`.
pub type fmi2StatusKind = c_uint;
/// `fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const FMI2_TERMINATED: fmi2StatusKind = 3;

/// `fmi2Component`: the instance.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's pointer passed back to the logger.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: a saved state.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean`: 0 is false, anything else true.
pub type fmi2Boolean = c_int;
/// `fmi2Char`.
pub type fmi2Char = c_char;
/// `fmi2String`.
pub type fmi2String = *const fmi2Char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;

/// `fmi2CallbackLogger`: C-variadic, called as `logger(env, name, status, category, "%s", text)`.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
/// `fmi2CallbackAllocateMemory`.
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory`.
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished`.
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2CallbackFunctions {
    /// Logger; may be NULL, then nothing is logged.
    pub logger: fmi2CallbackLogger,
    /// Unused: the library allocates with Rust's allocator (canNotUseMemoryManagementFunctions).
    pub allocate_memory: fmi2CallbackAllocateMemory,
    /// Unused, as `allocate_memory`.
    pub free_memory: fmi2CallbackFreeMemory,
    /// Unused: steps are synchronous.
    pub step_finished: fmi2StepFinished,
    /// Passed back to the logger.
    pub component_environment: fmi2ComponentEnvironment,
}

/// `fmi2EventInfo`: what fmi2NewDiscreteStates tells the master.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct fmi2EventInfo {
    /// Whether the master must call fmi2NewDiscreteStates again.
    pub new_discrete_states_needed: fmi2Boolean,
    /// Whether the unit asks to end the simulation.
    pub terminate_simulation: fmi2Boolean,
    /// Whether the nominals of the continuous states changed.
    pub nominals_of_continuous_states_changed: fmi2Boolean,
    /// Whether the continuous states jumped (the integrator must restart from them).
    pub values_of_continuous_states_changed: fmi2Boolean,
    /// Whether `next_event_time` holds the next time event.
    pub next_event_time_defined: fmi2Boolean,
    /// The next time event (s), when defined.
    pub next_event_time: fmi2Real,
}
