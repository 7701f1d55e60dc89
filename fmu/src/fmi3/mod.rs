//! FMI 3.0 Co-Simulation face of the same units and instances as FMI 2.0: the C types, the
//! table of the states each `fmi3*` function is allowed in, and the independent variable
//! `time`. The instance, its checks and its FMU states are the FMI 2 ones ([`crate::instance`]);
//! only the arguments differ:
//! - [`abi`]: the functions the units provide (lifecycle, Float64/Int32/Boolean/String values,
//!   steps, FMU states);
//! - [`unsupported`]: every other function of the standard, answering fmi3Error with the reason;
//! - [`model_description`]: the FMI 3.0 modelDescription.xml from the same declarations.
//!
//! FMI 3.0 has no StepComplete: the instance's StepComplete is FMI 3's Step Mode, entered at
//! fmi3ExitInitializationMode since the units have no Event Mode (`hasEventMode="false"`).
// Public items of the FMI 3.0 files still without a doc comment (issue 13): the lint is off
// here until they have one.
#![allow(missing_docs)]
// The C names of the FMI 3.0 headers.
#![allow(non_camel_case_types)]

pub mod abi;
pub mod model_description;
pub mod model_exchange;
pub mod unsupported;

use std::ffi::{c_int, c_void};

use crate::declaration::Declaration;

/// `fmi3Status` (fmpy and the headers: a C enum, OK 0 .. Fatal 4, the values of fmi2Status).
pub type fmi3Status = c_int;
/// `fmi3Instance`.
pub type fmi3Instance = *mut c_void;
/// `fmi3FMUState`.
pub type fmi3FMUState = *mut c_void;
/// `fmi3Boolean`: C `bool`, read as a byte so that a value other than 0 and 1 is still defined
/// (anything else than 0 is true).
pub type fmi3Boolean = u8;

/// The status of a checked call, in FMI 3 terms.
pub fn status(status: crate::ffi::fmi2Status) -> fmi3Status {
    // Both standards give OK..Fatal the values 0..4.
    status as fmi3Status
}

/// The value reference of the independent variable `time`: the one after every declared
/// variable (FMI 3.0 requires exactly one independent variable; FMI 2 has none).
pub fn time_reference(declaration: &Declaration) -> u32 {
    declaration.variables.len() as u32
}

/// The `fmi3*` functions and the states they may be called in (FMI 3.0 §3.2 and §4.2).
pub mod functions {
    use crate::function_table::{
        Function, ALIVE, CONTINUOUS_TIME_MODE, EVENT_MODE, FATAL, INITIALIZATION, INSTANTIATED,
        MODEL_EXCHANGE_READABLE, READABLE, RUNNING_MODEL_EXCHANGE, STEP_COMPLETE, STEP_FAILED,
        WRITABLE,
    };

    pub const SET_DEBUG_LOGGING: Function = Function::new("fmi3SetDebugLogging", ALIVE);
    pub const FREE_INSTANCE: Function = Function::new("fmi3FreeInstance", ALIVE | FATAL);
    /// Also takes the experiment's start and stop times (fmi2SetupExperiment in FMI 2).
    pub const ENTER_INITIALIZATION_MODE: Function =
        Function::new("fmi3EnterInitializationMode", INSTANTIATED);
    pub const EXIT_INITIALIZATION_MODE: Function =
        Function::new("fmi3ExitInitializationMode", INITIALIZATION);
    pub const TERMINATE: Function = Function::new(
        "fmi3Terminate",
        STEP_COMPLETE | STEP_FAILED | RUNNING_MODEL_EXCHANGE,
    );
    pub const RESET: Function = Function::new("fmi3Reset", ALIVE);
    pub const GET_FLOAT64: Function = Function::new("fmi3GetFloat64", READABLE);
    pub const GET_INT32: Function = Function::new("fmi3GetInt32", READABLE);
    pub const GET_BOOLEAN: Function = Function::new("fmi3GetBoolean", READABLE);
    pub const GET_STRING: Function = Function::new("fmi3GetString", READABLE);
    pub const SET_FLOAT64: Function = Function::new("fmi3SetFloat64", WRITABLE);
    pub const SET_INT32: Function = Function::new("fmi3SetInt32", WRITABLE);
    pub const SET_BOOLEAN: Function = Function::new("fmi3SetBoolean", WRITABLE);
    pub const SET_STRING: Function = Function::new("fmi3SetString", WRITABLE);
    pub const GET_FMU_STATE: Function = Function::new("fmi3GetFMUState", ALIVE);
    pub const SET_FMU_STATE: Function = Function::new("fmi3SetFMUState", ALIVE);
    pub const FREE_FMU_STATE: Function = Function::new("fmi3FreeFMUState", ALIVE);
    pub const SERIALIZED_FMU_STATE_SIZE: Function =
        Function::new("fmi3SerializedFMUStateSize", ALIVE);
    pub const SERIALIZE_FMU_STATE: Function = Function::new("fmi3SerializeFMUState", ALIVE);
    pub const DESERIALIZE_FMU_STATE: Function = Function::new("fmi3DeserializeFMUState", ALIVE);
    pub const DO_STEP: Function = Function::new("fmi3DoStep", STEP_COMPLETE);
    /// Co-Simulation's Event Mode (`hasEventMode`) is never entered.
    pub const ENTER_STEP_MODE: Function = Function::new("fmi3EnterStepMode", 0);
    /// Model Exchange only (Co-Simulation's `hasEventMode` is false).
    pub const ENTER_EVENT_MODE: Function =
        Function::new("fmi3EnterEventMode", CONTINUOUS_TIME_MODE);
    pub const UPDATE_DISCRETE_STATES: Function =
        Function::new("fmi3UpdateDiscreteStates", EVENT_MODE);
    pub const ENTER_CONTINUOUS_TIME_MODE: Function =
        Function::new("fmi3EnterContinuousTimeMode", EVENT_MODE);
    pub const COMPLETED_INTEGRATOR_STEP: Function =
        Function::new("fmi3CompletedIntegratorStep", CONTINUOUS_TIME_MODE);
    pub const SET_TIME: Function = Function::new("fmi3SetTime", RUNNING_MODEL_EXCHANGE);
    pub const SET_CONTINUOUS_STATES: Function =
        Function::new("fmi3SetContinuousStates", CONTINUOUS_TIME_MODE);
    pub const GET_CONTINUOUS_STATE_DERIVATIVES: Function =
        Function::new("fmi3GetContinuousStateDerivatives", MODEL_EXCHANGE_READABLE);
    pub const GET_EVENT_INDICATORS: Function =
        Function::new("fmi3GetEventIndicators", MODEL_EXCHANGE_READABLE);
    pub const GET_CONTINUOUS_STATES: Function =
        Function::new("fmi3GetContinuousStates", MODEL_EXCHANGE_READABLE);
    pub const GET_NOMINALS_OF_CONTINUOUS_STATES: Function =
        Function::new("fmi3GetNominalsOfContinuousStates", MODEL_EXCHANGE_READABLE);
    pub const GET_DIRECTIONAL_DERIVATIVE: Function =
        Function::new("fmi3GetDirectionalDerivative", MODEL_EXCHANGE_READABLE);
    /// The counts are the modelDescription's: known in every state.
    pub const GET_NUMBER_OF_EVENT_INDICATORS: Function =
        Function::new("fmi3GetNumberOfEventIndicators", ALIVE);
    pub const GET_NUMBER_OF_CONTINUOUS_STATES: Function =
        Function::new("fmi3GetNumberOfContinuousStates", ALIVE);
}
