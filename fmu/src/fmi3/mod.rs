//! FMI 3.0 Co-Simulation face of the same units and instances as FMI 2.0: the C types, the
//! table of the states each `fmi3*` function is allowed in, and the independent variable
//! `time`. The instance, its checks and its FMU states are the FMI 2 ones ([`crate::instance`]);
//! only the arguments differ:
//! - [`abi`]: the functions the units provide (lifecycle, Float64/Int32/Boolean/String values,
//!   steps); [`fmu_state`]: their FMU states;
//! - [`unsupported`]: every other function of the standard, answering fmi3Error with the reason;
//! - [`model_description`]: the FMI 3.0 modelDescription.xml from the same declarations.
//!
//! FMI 3.0 has no StepComplete: the instance's StepComplete is FMI 3's Step Mode, entered at
//! fmi3ExitInitializationMode since the units have no Event Mode (`hasEventMode="false"`).
// The C names of the FMI 3.0 headers.
#![allow(non_camel_case_types)]

pub mod abi;
pub mod fmu_state;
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

    /// `fmi3SetDebugLogging` and the states it is allowed in.
    pub const SET_DEBUG_LOGGING: Function = Function::new("fmi3SetDebugLogging", ALIVE);
    /// `fmi3FreeInstance` and the states it is allowed in.
    pub const FREE_INSTANCE: Function = Function::new("fmi3FreeInstance", ALIVE | FATAL);
    /// Also takes the experiment's start and stop times (fmi2SetupExperiment in FMI 2).
    pub const ENTER_INITIALIZATION_MODE: Function =
        Function::new("fmi3EnterInitializationMode", INSTANTIATED);
    /// `fmi3ExitInitializationMode` and the states it is allowed in.
    pub const EXIT_INITIALIZATION_MODE: Function =
        Function::new("fmi3ExitInitializationMode", INITIALIZATION);
    /// `fmi3Terminate` and the states it is allowed in.
    pub const TERMINATE: Function = Function::new(
        "fmi3Terminate",
        STEP_COMPLETE | STEP_FAILED | RUNNING_MODEL_EXCHANGE,
    );
    /// `fmi3Reset` and the states it is allowed in.
    pub const RESET: Function = Function::new("fmi3Reset", ALIVE);
    /// `fmi3GetFloat64` and the states it is allowed in.
    pub const GET_FLOAT64: Function = Function::new("fmi3GetFloat64", READABLE);
    /// `fmi3GetInt32` and the states it is allowed in.
    pub const GET_INT32: Function = Function::new("fmi3GetInt32", READABLE);
    /// `fmi3GetBoolean` and the states it is allowed in.
    pub const GET_BOOLEAN: Function = Function::new("fmi3GetBoolean", READABLE);
    /// `fmi3GetString` and the states it is allowed in.
    pub const GET_STRING: Function = Function::new("fmi3GetString", READABLE);
    /// `fmi3SetFloat64` and the states it is allowed in.
    pub const SET_FLOAT64: Function = Function::new("fmi3SetFloat64", WRITABLE);
    /// `fmi3SetInt32` and the states it is allowed in.
    pub const SET_INT32: Function = Function::new("fmi3SetInt32", WRITABLE);
    /// `fmi3SetBoolean` and the states it is allowed in.
    pub const SET_BOOLEAN: Function = Function::new("fmi3SetBoolean", WRITABLE);
    /// `fmi3SetString` and the states it is allowed in.
    pub const SET_STRING: Function = Function::new("fmi3SetString", WRITABLE);
    /// `fmi3GetFMUState` and the states it is allowed in.
    pub const GET_FMU_STATE: Function = Function::new("fmi3GetFMUState", ALIVE);
    /// `fmi3SetFMUState` and the states it is allowed in.
    pub const SET_FMU_STATE: Function = Function::new("fmi3SetFMUState", ALIVE);
    /// `fmi3FreeFMUState` and the states it is allowed in.
    pub const FREE_FMU_STATE: Function = Function::new("fmi3FreeFMUState", ALIVE);
    /// `fmi3SerializedFMUStateSize` and the states it is allowed in.
    pub const SERIALIZED_FMU_STATE_SIZE: Function =
        Function::new("fmi3SerializedFMUStateSize", ALIVE);
    /// `fmi3SerializeFMUState` and the states it is allowed in.
    pub const SERIALIZE_FMU_STATE: Function = Function::new("fmi3SerializeFMUState", ALIVE);
    /// `fmi3DeserializeFMUState` and the states it is allowed in.
    pub const DESERIALIZE_FMU_STATE: Function = Function::new("fmi3DeserializeFMUState", ALIVE);
    /// `fmi3DoStep` and the states it is allowed in.
    pub const DO_STEP: Function = Function::new("fmi3DoStep", STEP_COMPLETE);
    /// Co-Simulation's Event Mode (`hasEventMode`) is never entered.
    pub const ENTER_STEP_MODE: Function = Function::new("fmi3EnterStepMode", 0);
    /// Model Exchange only (Co-Simulation's `hasEventMode` is false).
    pub const ENTER_EVENT_MODE: Function =
        Function::new("fmi3EnterEventMode", CONTINUOUS_TIME_MODE);
    /// `fmi3UpdateDiscreteStates` and the states it is allowed in.
    pub const UPDATE_DISCRETE_STATES: Function =
        Function::new("fmi3UpdateDiscreteStates", EVENT_MODE);
    /// `fmi3EnterContinuousTimeMode` and the states it is allowed in.
    pub const ENTER_CONTINUOUS_TIME_MODE: Function =
        Function::new("fmi3EnterContinuousTimeMode", EVENT_MODE);
    /// `fmi3CompletedIntegratorStep` and the states it is allowed in.
    pub const COMPLETED_INTEGRATOR_STEP: Function =
        Function::new("fmi3CompletedIntegratorStep", CONTINUOUS_TIME_MODE);
    /// `fmi3SetTime` and the states it is allowed in.
    pub const SET_TIME: Function = Function::new("fmi3SetTime", RUNNING_MODEL_EXCHANGE);
    /// `fmi3SetContinuousStates` and the states it is allowed in.
    pub const SET_CONTINUOUS_STATES: Function =
        Function::new("fmi3SetContinuousStates", CONTINUOUS_TIME_MODE);
    /// `fmi3GetContinuousStateDerivatives` and the states it is allowed in.
    pub const GET_CONTINUOUS_STATE_DERIVATIVES: Function =
        Function::new("fmi3GetContinuousStateDerivatives", MODEL_EXCHANGE_READABLE);
    /// `fmi3GetEventIndicators` and the states it is allowed in.
    pub const GET_EVENT_INDICATORS: Function =
        Function::new("fmi3GetEventIndicators", MODEL_EXCHANGE_READABLE);
    /// `fmi3GetContinuousStates` and the states it is allowed in.
    pub const GET_CONTINUOUS_STATES: Function =
        Function::new("fmi3GetContinuousStates", MODEL_EXCHANGE_READABLE);
    /// `fmi3GetNominalsOfContinuousStates` and the states it is allowed in.
    pub const GET_NOMINALS_OF_CONTINUOUS_STATES: Function =
        Function::new("fmi3GetNominalsOfContinuousStates", MODEL_EXCHANGE_READABLE);
    /// `fmi3GetDirectionalDerivative` and the states it is allowed in: those of the Model
    /// Exchange getters, and Step Mode for Co-Simulation.
    pub const GET_DIRECTIONAL_DERIVATIVE: Function = Function::new(
        "fmi3GetDirectionalDerivative",
        MODEL_EXCHANGE_READABLE | STEP_COMPLETE,
    );
    /// The counts are the modelDescription's: known in every state.
    pub const GET_NUMBER_OF_EVENT_INDICATORS: Function =
        Function::new("fmi3GetNumberOfEventIndicators", ALIVE);
    /// `fmi3GetNumberOfContinuousStates` and the states it is allowed in.
    pub const GET_NUMBER_OF_CONTINUOUS_STATES: Function =
        Function::new("fmi3GetNumberOfContinuousStates", ALIVE);
}
