//! The FMI 3.0 functions for what the units do not have: variables of the other types (Float32,
//! the other integers, Binary, Clock), Scheduled Execution, Co-Simulation's Event Mode,
//! Configuration Mode, adjoint derivatives, clocks, derivatives and dependencies. Importers such
//! as fmpy load every function of the standard, so each exists; each logs why it is refused and
//! answers fmi3Error (an empty list of value references is accepted by the getters and setters,
//! as there is nothing to refuse). The instantiation functions of the other interfaces answer NULL.
// Unsafe code allowed: the exported FMI 3.0 `extern "C"` functions (`#[no_mangle]`) take the
// importer's raw pointers. Each body's `unsafe` block names the pointers it relies on;
// "`instance` is NULL or an instance of this library that is not freed" is FMI 3.0's contract
// for every call on an instance.
#![allow(unsafe_code)]

use std::ffi::{c_char, c_void, CString};

use super::{fmi3Boolean, fmi3Instance, fmi3Status, status, time_reference};
use crate::abi_common::{input_slice, not_supported, text, with_instance};
use crate::ffi::FMI2_ERROR;
use crate::function_table::{ALIVE, READABLE, WRITABLE};
use crate::instance::{CallResult, Function, Instance, Logger, LOG_CATEGORIES};
use crate::logger::{Fmi3LogMessage, Standard};

/// Refuses value references given to the getter or setter of `type_name`, a type no variable
/// has, naming the type the first one is.
fn refuse_type(instance: &Instance, references: &[u32], type_name: &str) -> CallResult {
    let Some(&reference) = references.first() else {
        return Ok(());
    };
    let declaration = instance.declaration();
    let found = if reference == time_reference(declaration) {
        format!("value reference {reference} (time) is Float64")
    } else if let Some(variable) = declaration.variable(reference) {
        format!(
            "value reference {reference} ({}) is {}",
            variable.name,
            Standard::Fmi3.kind_name(variable.kind)
        )
    } else {
        format!("value reference {reference} is unknown")
    };
    Err(format!("{found}; no variable of the unit is {type_name}").into())
}

/// One function, allowed in `$allowed`, refusing the value references it is given as not of
/// `$type_name`; `$extra` are its arguments after the value references.
macro_rules! refuse_values_of {
    ($type_name:literal, $name:ident, $allowed:expr, ($($extra:ident: $extra_type:ty),*)) => {
        #[doc = concat!(
            "`", stringify!($name), "`: no variable of the unit is ", $type_name,
            ", so any value reference is refused (an empty list is accepted)."
        )]
        ///
        /// # Safety
        /// `instance` is NULL or an instance of this library that is not freed;
        /// `value_references` is NULL or points to `reference_count` readable value references.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            value_references: *const u32,
            reference_count: usize,
            $($extra: $extra_type),*
        ) -> fmi3Status {
            const FUNCTION: Function = Function::new(stringify!($name), $allowed);
            // SAFETY: the caller's contract on `instance`, `value_references` and
            // `reference_count`; the values are not read or written.
            status(unsafe {
                with_instance(instance, FUNCTION, |instance| {
                    let references =
                        input_slice(value_references, reference_count, "valueReferences")?;
                    refuse_type(instance, references, $type_name)
                })
            })
        }
    };
}

/// The getter and setter of a type no variable has.
macro_rules! no_variables_of {
    ($type_name:literal, $get:ident, $set:ident, $extra:tt) => {
        refuse_values_of!($type_name, $get, READABLE, $extra);
        refuse_values_of!($type_name, $set, WRITABLE, $extra);
    };
}

no_variables_of!("Float32", fmi3GetFloat32, fmi3SetFloat32, (_values: *mut c_void, _count: usize));
no_variables_of!("Int8", fmi3GetInt8, fmi3SetInt8, (_values: *mut c_void, _count: usize));
no_variables_of!("UInt8", fmi3GetUInt8, fmi3SetUInt8, (_values: *mut c_void, _count: usize));
no_variables_of!("Int16", fmi3GetInt16, fmi3SetInt16, (_values: *mut c_void, _count: usize));
no_variables_of!("UInt16", fmi3GetUInt16, fmi3SetUInt16, (_values: *mut c_void, _count: usize));
no_variables_of!("UInt32", fmi3GetUInt32, fmi3SetUInt32, (_values: *mut c_void, _count: usize));
no_variables_of!("Int64", fmi3GetInt64, fmi3SetInt64, (_values: *mut c_void, _count: usize));
no_variables_of!("UInt64", fmi3GetUInt64, fmi3SetUInt64, (_values: *mut c_void, _count: usize));
no_variables_of!(
    "Binary",
    fmi3GetBinary,
    fmi3SetBinary,
    (_sizes: *mut usize, _values: *mut c_void, _count: usize)
);
no_variables_of!("Clock", fmi3GetClock, fmi3SetClock, (_values: *mut fmi3Boolean));

/// Functions refused in every state but Fatal with the reason; the arguments after the
/// instance are never read.
macro_rules! not_provided {
    ($($name:ident($($argument:ident: $argument_type:ty),*) => $reason:literal;)*) => {
        $(
            #[doc = concat!("`", stringify!($name), "`: refused (fmi3Error): ", $reason, ".")]
            ///
            /// # Safety
            /// `instance` is NULL or an instance of this library that is not freed.
            #[no_mangle]
            pub unsafe extern "C" fn $name(
                instance: fmi3Instance,
                $($argument: $argument_type),*
            ) -> fmi3Status {
                const FUNCTION: Function = Function::new(stringify!($name), ALIVE);
                // SAFETY: the caller's contract on `instance`; the other pointers are not read.
                status(unsafe { with_instance(instance, FUNCTION, |_| not_supported($reason)) })
            }
        )*
    };
}

not_provided! {
    fmi3GetNumberOfVariableDependencies(_reference: u32, _count: *mut usize)
        => "the dependencies are in modelDescription.xml";
    fmi3GetVariableDependencies(
        _dependent: u32,
        _element_indices_of_dependent: *mut usize,
        _independents: *mut u32,
        _element_indices_of_independents: *mut usize,
        _kinds: *mut c_void,
        _count: usize
    ) => "the dependencies are in modelDescription.xml";
    fmi3GetAdjointDerivative(
        _unknowns: *const u32,
        _unknown_count: usize,
        _knowns: *const u32,
        _known_count: usize,
        _seed: *const f64,
        _seed_count: usize,
        _sensitivity: *mut f64,
        _sensitivity_count: usize
    ) => "providesAdjointDerivatives is false";
    fmi3EnterConfigurationMode() => "the units have no structural parameters";
    fmi3ExitConfigurationMode() => "the units have no structural parameters";
    fmi3GetIntervalDecimal(
        _references: *const u32,
        _count: usize,
        _intervals: *mut f64,
        _qualifiers: *mut c_void
    ) => "the units have no clocks";
    fmi3GetIntervalFraction(
        _references: *const u32,
        _count: usize,
        _counters: *mut u64,
        _resolutions: *mut u64,
        _qualifiers: *mut c_void
    ) => "the units have no clocks";
    fmi3GetShiftDecimal(_references: *const u32, _count: usize, _shifts: *mut f64)
        => "the units have no clocks";
    fmi3GetShiftFraction(
        _references: *const u32,
        _count: usize,
        _counters: *mut u64,
        _resolutions: *mut u64
    ) => "the units have no clocks";
    fmi3SetIntervalDecimal(_references: *const u32, _count: usize, _intervals: *const f64)
        => "the units have no clocks";
    fmi3SetIntervalFraction(
        _references: *const u32,
        _count: usize,
        _counters: *const u64,
        _resolutions: *const u64
    ) => "the units have no clocks";
    fmi3SetShiftDecimal(_references: *const u32, _count: usize, _shifts: *const f64)
        => "the units have no clocks";
    fmi3SetShiftFraction(
        _references: *const u32,
        _count: usize,
        _counters: *const u64,
        _resolutions: *const u64
    ) => "the units have no clocks";
    fmi3EvaluateDiscreteStates() => "providesEvaluateDiscreteStates is false";
    fmi3GetOutputDerivatives(
        _references: *const u32,
        _count: usize,
        _orders: *const i32,
        _values: *mut f64,
        _value_count: usize
    ) => "maxOutputDerivativeOrder is 0";
    fmi3ActivateModelPartition(_clock: u32, _activation_time: f64)
        => "Scheduled Execution is not provided";
}

/// `fmi3EnterStepMode`: refused: the units enter Step Mode at fmi3ExitInitializationMode.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, the only pointer argument.
    status(unsafe {
        with_instance(instance, super::functions::ENTER_STEP_MODE, |_| {
            not_supported("the units enter Step Mode at fmi3ExitInitializationMode")
        })
    })
}

/// Logs through the importer's callback why an interface the units lack cannot be
/// instantiated.
///
/// # Safety
/// `instance_name` is NULL or NUL-terminated; `log_message` is NULL or the importer's callback.
unsafe fn refuse_interface(
    function: &str,
    instance_name: *const c_char,
    environment: *mut c_void,
    log_message: Fmi3LogMessage,
    interface: &str,
) -> fmi3Instance {
    let logger = Logger::Fmi3 {
        environment,
        log_message,
    };
    // SAFETY: the caller's contract on `instance_name`.
    let name = unsafe { text(instance_name) };
    let name = CString::new(name.unwrap_or("")).unwrap_or_default();
    let message = format!(
        "{function}: {interface} is not provided; the units are Co-Simulation (and Model \
         Exchange where their modelDescription.xml says so)"
    );
    logger.log(&name, FMI2_ERROR, LOG_CATEGORIES[1].0, &message);
    std::ptr::null_mut()
}

/// `fmi3InstantiateScheduledExecution`: NULL, the reason logged: Scheduled Execution is not
/// provided.
///
/// # Safety
/// `instance_name` is NULL or NUL-terminated; `log_message` is NULL or the importer's callback.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instance_name: *const c_char,
    _instantiation_token: *const c_char,
    _resource_path: *const c_char,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    environment: *mut c_void,
    log_message: Fmi3LogMessage,
    _clock_update: *const c_void,
    _lock_preemption: *const c_void,
    _unlock_preemption: *const c_void,
) -> fmi3Instance {
    // SAFETY: the caller's contract on `instance_name` and `log_message`.
    unsafe {
        refuse_interface(
            "fmi3InstantiateScheduledExecution",
            instance_name,
            environment,
            log_message,
            "Scheduled Execution",
        )
    }
}
