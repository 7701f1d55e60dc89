//! The exported FMI 2.0 Co-Simulation functions: the step, its cancellation and status, and
//! the input and output derivatives (not supported). Unsafe code as in the parent module: each
//! body is one `unsafe` block whose SAFETY comment names the pointers it relies on.

use crate::abi_common::*;
use crate::ffi::*;
use crate::instance::functions;

/// `fmi2SetRealInputDerivatives`: not supported (fmi2Error).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    component: fmi2Component,
    _value_references: *const fmi2ValueReference,
    _count: usize,
    _orders: *const fmi2Integer,
    _values: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); the other pointers are not read.
    unsafe {
        with_instance(component, functions::SET_REAL_INPUT_DERIVATIVES, |_| {
            not_supported("canInterpolateInputs is false")
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: not supported (fmi2Error).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    component: fmi2Component,
    _value_references: *const fmi2ValueReference,
    _count: usize,
    _orders: *const fmi2Integer,
    _values: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); the other pointers are not read.
    unsafe {
        with_instance(component, functions::GET_REAL_OUTPUT_DERIVATIVES, |_| {
            not_supported("maxOutputDerivativeOrder is 0")
        })
    }
}

/// `fmi2DoStep`: advances the unit from the current communication point by the step size.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    component: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc), the only pointer argument.
    unsafe {
        with_instance(component, functions::DO_STEP, |instance| {
            instance.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// `fmi2CancelStep`: not supported: steps are synchronous.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(component: fmi2Component) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc), the only pointer argument.
    unsafe {
        with_instance(component, functions::CANCEL_STEP, |_| {
            not_supported("steps are synchronous")
        })
    }
}

/// `fmi2GetStatus`: not supported (fmi2Error): steps are synchronous, no status is pending.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    component: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); the other pointers are not read.
    unsafe {
        with_instance(component, functions::GET_STATUS, |_| {
            not_supported("steps are synchronous, there is no pending status")
        })
    }
}

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime: the end of the last step (s).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    component: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `value` is NULL (refused before the write)
    // or points to a writable fmi2Real.
    unsafe {
        with_instance(component, functions::GET_REAL_STATUS, |instance| {
            if kind != FMI2_LAST_SUCCESSFUL_TIME {
                return not_supported("only fmi2LastSuccessfulTime is a Real status");
            }
            if value.is_null() {
                return Err("value is NULL".into());
            }
            *value = instance.last_successful_time();
            Ok(())
        })
    }
}

/// `fmi2GetIntegerStatus`: not supported (fmi2Error): there is no Integer status.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    component: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); the other pointers are not read.
    unsafe {
        with_instance(component, functions::GET_INTEGER_STATUS, |_| {
            not_supported("there is no Integer status")
        })
    }
}

/// `fmi2GetBooleanStatus`: fmi2Terminated: whether the unit asked to end the simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    component: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `value` is NULL (refused before the write)
    // or points to a writable fmi2Boolean.
    unsafe {
        with_instance(component, functions::GET_BOOLEAN_STATUS, |instance| {
            if kind != FMI2_TERMINATED {
                return not_supported("only fmi2Terminated is a Boolean status");
            }
            if value.is_null() {
                return Err("value is NULL".into());
            }
            *value = fmi2Boolean::from(instance.terminated_by_unit());
            Ok(())
        })
    }
}

/// `fmi2GetStringStatus`: not supported (fmi2Error): steps are synchronous, no status is pending.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    component: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); the other pointers are not read.
    unsafe {
        with_instance(component, functions::GET_STRING_STATUS, |_| {
            not_supported("steps are synchronous, there is no pending status")
        })
    }
}
