//! Every exported FMI 2.0 Model Exchange function, and nothing else. Each one answers NULL
//! pointers, converts its arguments, catches panics (fmi2Fatal, the panic text logged) and
//! delegates to [`Instance`]; on an instance created for Co-Simulation (every unit but the
//! ones with a `<ModelExchange>` element) each answers fmi2Error and logs why.
// Unsafe code allowed: the exported `extern "C"` functions (`#[no_mangle]`) take the
// master's raw pointers.
#![allow(unsafe_code)]

use crate::abi_common::{input_slice, output_slice, with_model_exchange_instance};
use crate::ffi::{fmi2Boolean, fmi2Component, fmi2EventInfo, fmi2Real, fmi2Status};
use crate::instance::{functions, Instance};

/// `fmi2EnterEventMode`: from Continuous-Time Mode into Event Mode.
///
/// # Safety
/// `component` is NULL or an instance of this library that is not freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(component: fmi2Component) -> fmi2Status {
    // SAFETY: the caller's contract on `component`.
    unsafe {
        with_model_exchange_instance(
            component,
            functions::ENTER_EVENT_MODE,
            Instance::enter_event_mode,
        )
    }
}

/// `fmi2NewDiscreteStates`: takes the contact set the state implies; it settles in one update
/// and the continuous states never jump, so every flag of `event_info` is false.
///
/// # Safety
/// `component` is NULL or an instance of this library; `event_info` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    component: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    // SAFETY: the caller's contract on `component`; `event_info` is checked for NULL and
    // written only then.
    unsafe {
        with_model_exchange_instance(component, functions::NEW_DISCRETE_STATES, |instance| {
            if event_info.is_null() {
                return Err("eventInfo is NULL".into());
            }
            instance.new_discrete_states()?;
            *event_info = fmi2EventInfo::default();
            Ok(())
        })
    }
}

/// `fmi2EnterContinuousTimeMode`: from Event Mode into Continuous-Time Mode.
///
/// # Safety
/// `component` is NULL or an instance of this library that is not freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(component: fmi2Component) -> fmi2Status {
    // SAFETY: the caller's contract on `component`.
    unsafe {
        with_model_exchange_instance(
            component,
            functions::ENTER_CONTINUOUS_TIME_MODE,
            Instance::enter_continuous_time_mode,
        )
    }
}

/// `fmi2CompletedIntegratorStep`: the units have no step events and never ask to end the
/// simulation, so both answers are false.
///
/// # Safety
/// `component` is NULL or an instance of this library; the flags are NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    component: fmi2Component,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the caller's contract on `component`; the flags are checked for NULL and written
    // only then.
    unsafe {
        with_model_exchange_instance(component, functions::COMPLETED_INTEGRATOR_STEP, |_| {
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return Err("enterEventMode or terminateSimulation is NULL".into());
            }
            *enter_event_mode = 0;
            *terminate_simulation = 0;
            Ok(())
        })
    }
}

/// `fmi2SetTime`: the independent variable (s).
///
/// # Safety
/// `component` is NULL or an instance of this library that is not freed.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(component: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: the caller's contract on `component`.
    unsafe {
        with_model_exchange_instance(component, functions::SET_TIME, |instance| {
            instance.set_time(time)
        })
    }
}

/// `fmi2SetContinuousStates`: the states of the master's integrator, each finite.
///
/// # Safety
/// `component` is NULL or an instance of this library; `states` holds `count` values.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    component: fmi2Component,
    states: *const fmi2Real,
    count: usize,
) -> fmi2Status {
    // SAFETY: the caller's contract on `component` and on `states` holding `count` values.
    unsafe {
        with_model_exchange_instance(component, functions::SET_CONTINUOUS_STATES, |instance| {
            instance.set_continuous_states(input_slice(states, count, "x")?)
        })
    }
}

/// `fmi2GetDerivatives`: the derivatives of the continuous states.
///
/// # Safety
/// `component` is NULL or an instance of this library; `derivatives` has room for `count`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    component: fmi2Component,
    derivatives: *mut fmi2Real,
    count: usize,
) -> fmi2Status {
    // SAFETY: the caller's contract on `component` and on `derivatives` having `count` places.
    unsafe {
        with_model_exchange_instance(component, functions::GET_DERIVATIVES, |instance| {
            instance.get_derivatives(output_slice(derivatives, count, "derivatives")?)
        })
    }
}

/// `fmi2GetEventIndicators`: the contact indicators, two per fingertip.
///
/// # Safety
/// `component` is NULL or an instance of this library; `indicators` has room for `count`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    component: fmi2Component,
    indicators: *mut fmi2Real,
    count: usize,
) -> fmi2Status {
    // SAFETY: the caller's contract on `component` and on `indicators` having `count` places.
    unsafe {
        with_model_exchange_instance(component, functions::GET_EVENT_INDICATORS, |instance| {
            instance.get_event_indicators(output_slice(indicators, count, "eventIndicators")?)
        })
    }
}

/// `fmi2GetContinuousStates`: the continuous states.
///
/// # Safety
/// `component` is NULL or an instance of this library; `states` has room for `count`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    component: fmi2Component,
    states: *mut fmi2Real,
    count: usize,
) -> fmi2Status {
    // SAFETY: the caller's contract on `component` and on `states` having `count` places.
    unsafe {
        with_model_exchange_instance(component, functions::GET_CONTINUOUS_STATES, |instance| {
            instance.get_continuous_states(output_slice(states, count, "x")?)
        })
    }
}

/// `fmi2GetNominalsOfContinuousStates`: the nominal magnitudes of the continuous states.
///
/// # Safety
/// `component` is NULL or an instance of this library; `nominals` has room for `count`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    component: fmi2Component,
    nominals: *mut fmi2Real,
    count: usize,
) -> fmi2Status {
    // SAFETY: the caller's contract on `component` and on `nominals` having `count` places.
    unsafe {
        with_model_exchange_instance(
            component,
            functions::GET_NOMINALS_OF_CONTINUOUS_STATES,
            |instance| instance.get_nominals(output_slice(nominals, count, "x_nominal")?),
        )
    }
}
