//! The FMI functions and the instance states each may be called in (FMI 2.0 §4.2.4 for
//! Co-Simulation, §3.2.3 for Model Exchange): the table [`crate::instance::Instance::call`]
//! checks every call against.

use crate::lifecycle::Lifecycle;

pub(crate) const INSTANTIATED: u16 = Lifecycle::Instantiated.bit();
pub(crate) const INITIALIZATION: u16 = Lifecycle::InitializationMode.bit();
pub(crate) const STEP_COMPLETE: u16 = Lifecycle::StepComplete.bit();
pub(crate) const TERMINATED: u16 = Lifecycle::Terminated.bit();
pub(crate) const ERROR: u16 = Lifecycle::Error.bit();
pub(crate) const FATAL: u16 = Lifecycle::Fatal.bit();
pub(crate) const STEP_FAILED: u16 = Lifecycle::StepFailed.bit();
pub(crate) const EVENT_MODE: u16 = Lifecycle::EventMode.bit();
pub(crate) const CONTINUOUS_TIME_MODE: u16 = Lifecycle::ContinuousTimeMode.bit();
/// Event Mode and Continuous-Time Mode: the Model Exchange states after initialization.
pub(crate) const RUNNING_MODEL_EXCHANGE: u16 = EVENT_MODE | CONTINUOUS_TIME_MODE;
/// Every state but Fatal.
pub(crate) const ALIVE: u16 = INSTANTIATED
    | INITIALIZATION
    | STEP_COMPLETE
    | TERMINATED
    | ERROR
    | STEP_FAILED
    | RUNNING_MODEL_EXCHANGE;
pub(crate) const READABLE: u16 =
    INITIALIZATION | STEP_COMPLETE | TERMINATED | ERROR | STEP_FAILED | RUNNING_MODEL_EXCHANGE;
/// Where the status getters may be called (FMI 2.0 §4.2.4: also after a discarded step).
pub(crate) const STATUS: u16 = STEP_COMPLETE | TERMINATED | STEP_FAILED;
pub(crate) const WRITABLE: u16 =
    INSTANTIATED | INITIALIZATION | STEP_COMPLETE | RUNNING_MODEL_EXCHANGE;
/// Where the Model Exchange getters of states and indicators may be called (FMI 2.0 §3.2.3;
/// in Initialization Mode the model is built from the parameters first).
pub(crate) const MODEL_EXCHANGE_READABLE: u16 =
    INITIALIZATION | RUNNING_MODEL_EXCHANGE | TERMINATED | ERROR;

/// An FMI function and the states it may be called in (FMI 2.0 §4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Function {
    /// The C name, e.g. `fmi2DoStep`.
    pub name: &'static str,
    allowed: u16,
}

impl Function {
    pub(crate) const fn new(name: &'static str, allowed: u16) -> Self {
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
    pub const TERMINATE: Function = Function::new(
        "fmi2Terminate",
        STEP_COMPLETE | STEP_FAILED | RUNNING_MODEL_EXCHANGE,
    );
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
    /// `fmi2SetTime` and the states it is allowed in.
    pub const SET_TIME: Function = Function::new("fmi2SetTime", RUNNING_MODEL_EXCHANGE);
    /// `fmi2SetContinuousStates` and the states it is allowed in.
    pub const SET_CONTINUOUS_STATES: Function =
        Function::new("fmi2SetContinuousStates", CONTINUOUS_TIME_MODE);
    /// `fmi2EnterEventMode` and the states it is allowed in.
    pub const ENTER_EVENT_MODE: Function =
        Function::new("fmi2EnterEventMode", RUNNING_MODEL_EXCHANGE);
    /// `fmi2NewDiscreteStates` and the states it is allowed in.
    pub const NEW_DISCRETE_STATES: Function = Function::new("fmi2NewDiscreteStates", EVENT_MODE);
    /// `fmi2EnterContinuousTimeMode` and the states it is allowed in.
    pub const ENTER_CONTINUOUS_TIME_MODE: Function =
        Function::new("fmi2EnterContinuousTimeMode", EVENT_MODE);
    /// `fmi2CompletedIntegratorStep` and the states it is allowed in.
    pub const COMPLETED_INTEGRATOR_STEP: Function =
        Function::new("fmi2CompletedIntegratorStep", CONTINUOUS_TIME_MODE);
    /// `fmi2GetDerivatives` and the states it is allowed in.
    pub const GET_DERIVATIVES: Function =
        Function::new("fmi2GetDerivatives", MODEL_EXCHANGE_READABLE);
    /// `fmi2GetEventIndicators` and the states it is allowed in.
    pub const GET_EVENT_INDICATORS: Function =
        Function::new("fmi2GetEventIndicators", MODEL_EXCHANGE_READABLE);
    /// `fmi2GetContinuousStates` and the states it is allowed in.
    pub const GET_CONTINUOUS_STATES: Function =
        Function::new("fmi2GetContinuousStates", MODEL_EXCHANGE_READABLE);
    /// `fmi2GetNominalsOfContinuousStates` and the states it is allowed in.
    pub const GET_NOMINALS_OF_CONTINUOUS_STATES: Function =
        Function::new("fmi2GetNominalsOfContinuousStates", MODEL_EXCHANGE_READABLE);
}

#[cfg(test)]
mod tests {
    use super::*;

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
        assert!(SET_REAL.allowed_in(Lifecycle::ContinuousTimeMode));
        assert!(!DO_STEP.allowed_in(Lifecycle::EventMode));
        assert!(!SET_CONTINUOUS_STATES.allowed_in(Lifecycle::EventMode));
        assert!(NEW_DISCRETE_STATES.allowed_in(Lifecycle::EventMode));
        assert!(!NEW_DISCRETE_STATES.allowed_in(Lifecycle::ContinuousTimeMode));
    }
}
