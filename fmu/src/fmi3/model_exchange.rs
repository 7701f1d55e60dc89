//! The exported FMI 3.0 Model Exchange functions: the same instance and checks as FMI 2.0's
//! ([`crate::instance`]), with the FMI 3 arguments. On an instance created for Co-Simulation
//! each answers fmi3Error and logs why; panics are caught and answered with fmi3Fatal.
// Unsafe code allowed: the exported `extern "C"` functions (`#[no_mangle]`) take the
// importer's raw pointers.
#![allow(unsafe_code)]

use std::ffi::{c_char, c_void};

use super::abi::instantiate;
use super::{fmi3Boolean, fmi3Instance, fmi3Status, functions, status};
use crate::abi_common::{input_slice, output_slice, with_instance, with_model_exchange_instance};
use crate::ffi::FMI2_MODEL_EXCHANGE;
use crate::instance::{Function, Instance, Logger};
use crate::logger::Fmi3LogMessage;

/// `fmi3InstantiateModelExchange`: a new instance of the unit with this instantiationToken for
/// Model Exchange; NULL, with the reason logged, for a unit without it.
///
/// # Safety
/// The strings are NULL or NUL-terminated; `log_message` is NULL or the importer's callback.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: *mut c_void,
    log_message: Fmi3LogMessage,
) -> fmi3Instance {
    let logger = Logger::Fmi3 {
        environment: instance_environment,
        log_message,
    };
    // SAFETY: the caller's contract on the strings.
    unsafe {
        instantiate(
            FMI2_MODEL_EXCHANGE,
            instance_name,
            instantiation_token,
            resource_path,
            logging_on,
            logger,
        )
    }
}

/// `fmi3EnterEventMode`: from Continuous-Time Mode into Event Mode.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`.
    status(unsafe {
        with_model_exchange_instance(
            instance,
            functions::ENTER_EVENT_MODE,
            Instance::enter_event_mode,
        )
    })
}

/// `fmi3UpdateDiscreteStates`: takes the contact set the state implies; it settles in one
/// update and the continuous states never jump, so every flag is false.
///
/// # Safety
/// `instance` is NULL or an instance of this library; the outputs are NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut f64,
) -> fmi3Status {
    let flags = [
        discrete_states_need_update,
        terminate_simulation,
        nominals_changed,
        values_changed,
        next_event_time_defined,
    ];
    // SAFETY: the caller's contract on `instance`; every output is checked for NULL before
    // any is written.
    status(unsafe {
        with_model_exchange_instance(instance, functions::UPDATE_DISCRETE_STATES, |instance| {
            if flags.iter().any(|flag| flag.is_null()) || next_event_time.is_null() {
                return Err("an output argument is NULL".into());
            }
            instance.new_discrete_states()?;
            for flag in flags {
                *flag = 0;
            }
            *next_event_time = 0.0;
            Ok(())
        })
    })
}

/// `fmi3EnterContinuousTimeMode`: from Event Mode into Continuous-Time Mode.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`.
    status(unsafe {
        with_model_exchange_instance(
            instance,
            functions::ENTER_CONTINUOUS_TIME_MODE,
            Instance::enter_continuous_time_mode,
        )
    })
}

/// `fmi3CompletedIntegratorStep`: no step events, no request to end: both answers false.
///
/// # Safety
/// `instance` is NULL or an instance of this library; the flags are NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    _no_set_fmu_state_prior: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`; the flags are checked for NULL first.
    status(unsafe {
        with_model_exchange_instance(instance, functions::COMPLETED_INTEGRATOR_STEP, |_| {
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return Err("enterEventMode or terminateSimulation is NULL".into());
            }
            *enter_event_mode = 0;
            *terminate_simulation = 0;
            Ok(())
        })
    })
}

/// `fmi3SetTime`: the independent variable (s).
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: f64) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`.
    status(unsafe {
        with_model_exchange_instance(instance, functions::SET_TIME, |instance| {
            instance.set_time(time)
        })
    })
}

/// `fmi3SetContinuousStates`: the states of the importer's integrator, each finite.
///
/// # Safety
/// `instance` is NULL or an instance of this library; `states` holds `count` values.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    states: *const f64,
    count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance` and on `states` holding `count` values.
    status(unsafe {
        with_model_exchange_instance(instance, functions::SET_CONTINUOUS_STATES, |instance| {
            instance.set_continuous_states(input_slice(states, count, "continuousStates")?)
        })
    })
}

/// `fmi3GetContinuousStateDerivatives`: the derivatives of the continuous states.
///
/// # Safety
/// `instance` is NULL or an instance of this library; `derivatives` has room for `count`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut f64,
    count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance` and on `derivatives` having `count` places.
    status(unsafe {
        with_model_exchange_instance(
            instance,
            functions::GET_CONTINUOUS_STATE_DERIVATIVES,
            |instance| instance.get_derivatives(output_slice(derivatives, count, "derivatives")?),
        )
    })
}

/// `fmi3GetEventIndicators`: the contact indicators, two per fingertip.
///
/// # Safety
/// `instance` is NULL or an instance of this library; `indicators` has room for `count`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    indicators: *mut f64,
    count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance` and on `indicators` having `count` places.
    status(unsafe {
        with_model_exchange_instance(instance, functions::GET_EVENT_INDICATORS, |instance| {
            instance.get_event_indicators(output_slice(indicators, count, "eventIndicators")?)
        })
    })
}

/// `fmi3GetContinuousStates`: the continuous states.
///
/// # Safety
/// `instance` is NULL or an instance of this library; `states` has room for `count`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    states: *mut f64,
    count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance` and on `states` having `count` places.
    status(unsafe {
        with_model_exchange_instance(instance, functions::GET_CONTINUOUS_STATES, |instance| {
            instance.get_continuous_states(output_slice(states, count, "continuousStates")?)
        })
    })
}

/// `fmi3GetNominalsOfContinuousStates`: the nominal magnitudes of the continuous states.
///
/// # Safety
/// `instance` is NULL or an instance of this library; `nominals` has room for `count`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut f64,
    count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance` and on `nominals` having `count` places.
    status(unsafe {
        with_model_exchange_instance(
            instance,
            functions::GET_NOMINALS_OF_CONTINUOUS_STATES,
            |instance| instance.get_nominals(output_slice(nominals, count, "nominals")?),
        )
    })
}

/// `fmi3GetNumberOfEventIndicators`: the modelDescription's count.
///
/// # Safety
/// `instance` is NULL or an instance of this library; `count` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    count: *mut usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance` and `count`.
    unsafe {
        write_count(
            instance,
            functions::GET_NUMBER_OF_EVENT_INDICATORS,
            count,
            "nEventIndicators",
            |(_, indicators)| indicators,
        )
    }
}

/// `fmi3GetNumberOfContinuousStates`: the modelDescription's count.
///
/// # Safety
/// `instance` is NULL or an instance of this library; `count` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    count: *mut usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance` and `count`.
    unsafe {
        write_count(
            instance,
            functions::GET_NUMBER_OF_CONTINUOUS_STATES,
            count,
            "nContinuousStates",
            |(states, _)| states,
        )
    }
}

/// Writes one of the instance's Model Exchange counts, (continuous states, event indicators),
/// to `count`; a NULL `count` is refused by its FMI name `what`.
///
/// # Safety
/// `instance` is NULL or an instance of this library; `count` is NULL or writable.
unsafe fn write_count(
    instance: fmi3Instance,
    function: Function,
    count: *mut usize,
    what: &str,
    pick: fn((usize, usize)) -> usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`; `count` is checked for NULL first.
    status(unsafe {
        with_model_exchange_instance(instance, function, |instance| {
            let counts = instance.model_exchange_counts()?;
            if count.is_null() {
                return Err(format!("{what} is NULL").into());
            }
            *count = pick(counts);
            Ok(())
        })
    })
}

/// `fmi3GetDirectionalDerivative`: exact partial derivatives of outputs with respect to states
/// and inputs, in Model Exchange and Co-Simulation, for the units that declare them.
///
/// # Safety
/// `instance` is NULL or an instance of this library; the arrays hold their stated counts.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const u32,
    unknown_count: usize,
    knowns: *const u32,
    known_count: usize,
    seed: *const f64,
    seed_count: usize,
    sensitivity: *mut f64,
    sensitivity_count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance` and on each array holding its count.
    status(unsafe {
        with_instance(
            instance,
            functions::GET_DIRECTIONAL_DERIVATIVE,
            |instance| {
                if seed_count != known_count || sensitivity_count != unknown_count {
                    return Err(
                        "nSeed must equal nKnowns and nSensitivity nUnknowns (scalars)".into(),
                    );
                }
                instance.get_directional_derivative(
                    input_slice(unknowns, unknown_count, "unknowns")?,
                    input_slice(knowns, known_count, "knowns")?,
                    input_slice(seed, seed_count, "seed")?,
                    output_slice(sensitivity, sensitivity_count, "sensitivity")?,
                )
            },
        )
    })
}
