//! The exported FMI 3.0 Co-Simulation functions the units provide. Each converts its
//! arguments and delegates to the same [`Instance`] as FMI 2.0, with the FMI 3 names in the
//! log lines; panics are caught and answered with fmi3Fatal.
// Unsafe code allowed: the exported FMI 3.0 `extern "C"` functions (`#[no_mangle]`) take the
// importer's raw pointers. Each `unsafe` block's SAFETY comment names the pointers it relies
// on; "`instance` is NULL or an instance of this library that is not freed"
// is FMI 3.0's contract for every call on an instance.
#![allow(unsafe_code)]

use std::ffi::{c_char, c_void, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use super::time_reference;
use super::{fmi3Boolean, fmi3Instance, fmi3Status, functions, status};
use crate::abi_common::*;
use crate::declaration::Kind;
use crate::ffi::{fmi2Type, FMI2_CO_SIMULATION, FMI2_ERROR};
use crate::instance::{CallResult, Instance, InstantiateArguments, Logger, LOG_CATEGORIES};
use crate::logger::Fmi3LogMessage;

/// `fmi3GetVersion`: the FMI version, "3.0".
#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`: turns debug logging on or off for the given log categories.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `categories` is NULL or
/// points to `category_count` C strings.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    category_count: usize,
    categories: *const *const c_char,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, `categories` and `category_count`.
    status(unsafe {
        with_instance(instance, functions::SET_DEBUG_LOGGING, |instance| {
            set_debug_logging(instance, logging_on != 0, categories, category_count)
        })
    })
}

/// The resources directory of FMI 3.0's resourcePath: an absolute path (usually with a
/// trailing separator).
fn resource_directory(path: &str) -> Result<PathBuf, String> {
    if path.starts_with('/') {
        Ok(PathBuf::from(path))
    } else {
        Err(format!("resourcePath {path:?} is not an absolute path"))
    }
}

/// `fmi3InstantiateCoSimulation`: a new instance of the unit with this instantiationToken for
/// Co-Simulation; NULL, with the reason logged, when it cannot be made (or eventModeUsed is
/// true).
///
/// # Safety
/// The strings are NULL or NUL-terminated; `log_message` is NULL or the importer's callback.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const u32,
    _required_intermediate_variable_count: usize,
    instance_environment: *mut c_void,
    log_message: Fmi3LogMessage,
    _intermediate_update: *const c_void,
) -> fmi3Instance {
    let logger = Logger::Fmi3 {
        environment: instance_environment,
        log_message,
    };
    if event_mode_used != 0 {
        // SAFETY: the caller's contract on `instance_name`.
        let name = unsafe { text(instance_name) };
        let name = CString::new(name.unwrap_or("")).unwrap_or_default();
        logger.log(
            &name,
            FMI2_ERROR,
            LOG_CATEGORIES[1].0,
            "fmi3InstantiateCoSimulation: eventModeUsed is true, but the units have no \
             Event Mode (hasEventMode=\"false\")",
        );
        return std::ptr::null_mut();
    }
    // SAFETY: the caller's contract on the strings.
    unsafe {
        instantiate(
            FMI2_CO_SIMULATION,
            instance_name,
            instantiation_token,
            resource_path,
            logging_on,
            logger,
        )
    }
}

/// A new instance for `fmu_type` (the FMI 2 numbering of the interfaces), NULL when refused
/// (the reason logged); panics are caught.
///
/// # Safety
/// The strings are NULL or NUL-terminated.
pub(super) unsafe fn instantiate(
    fmu_type: fmi2Type,
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    logging_on: fmi3Boolean,
    logger: Logger,
) -> fmi3Instance {
    let instantiated = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the three strings are NULL or NUL-terminated (caller's contract).
        let arguments = unsafe {
            InstantiateArguments {
                instance_name: text(instance_name),
                fmu_type,
                guid: text(instantiation_token),
                resource_directory: text(resource_path).map(resource_directory),
                logger,
                logging_on: logging_on != 0,
            }
        };
        Instance::instantiate(arguments)
    }));
    match instantiated {
        Ok(Some(instance)) => Box::into_raw(instance).cast(),
        _ => std::ptr::null_mut(),
    }
}

/// `fmi3FreeInstance`: sends the unit to its safe state and frees the instance.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; the importer does not use
/// it after this call.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: the caller's contract on `instance`, also that it is not used again once freed.
    unsafe { free_instance(instance, functions::FREE_INSTANCE) };
}

/// `fmi3EnterInitializationMode`: the start and stop times (s), then Initialization Mode; the
/// tolerance is not used.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: fmi3Boolean,
    stop_time: f64,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, the only pointer argument.
    status(unsafe {
        with_instance(instance, functions::ENTER_INITIALIZATION_MODE, |instance| {
            instance.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))?;
            instance.enter_initialization_mode()
        })
    })
}

/// `fmi3ExitInitializationMode`: builds the model from the parameters; Co-Simulation goes on in
/// Step Mode, Model Exchange in Event Mode.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, the only pointer argument.
    status(unsafe {
        with_instance(
            instance,
            functions::EXIT_INITIALIZATION_MODE,
            Instance::exit_initialization_mode,
        )
    })
}

/// `fmi3Terminate`: ends the simulation (the unit's safe state first).
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, the only pointer argument.
    status(unsafe { with_instance(instance, functions::TERMINATE, Instance::terminate) })
}

/// `fmi3Reset`: back to the instantiated state with the start values (the unit's safe state
/// first).
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, the only pointer argument.
    status(unsafe { with_instance(instance, functions::RESET, Instance::reset) })
}

/// The value references of a get or set: every variable is a scalar, so nValues must equal
/// nValueReferences.
///
/// # Safety
/// `value_references` is NULL or points to `reference_count` readable value references.
pub(crate) unsafe fn scalar_references<'a>(
    value_references: *const u32,
    reference_count: usize,
    value_count: usize,
) -> CallResult<&'a [u32]> {
    if value_count != reference_count {
        return Err(format!(
            "nValues {value_count} differs from nValueReferences {reference_count}: every \
             variable is a scalar"
        )
        .into());
    }
    // SAFETY: the caller's contract on `value_references` and `reference_count`.
    unsafe { input_slice(value_references, reference_count, "valueReferences") }
}

/// Reads values of `kind`; `time` answers the current time.
fn get_numbers(
    instance: &mut Instance,
    kind: Kind,
    references: &[u32],
    mut write: impl FnMut(usize, f64),
) -> CallResult {
    let time = time_reference(instance.declaration());
    if !(kind == Kind::Real && references.contains(&time)) {
        return instance.get(kind, references, write);
    }
    for (index, &reference) in references.iter().enumerate() {
        if reference == time {
            write(index, instance.last_successful_time());
        } else {
            instance.get(kind, &[reference], |_, value| write(index, value))?;
        }
    }
    Ok(())
}

/// `fmi3GetFloat64`: the values of Float64 variables (`time` among them, s), in their units.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `value_references` and
/// `values` are NULL or point to `reference_count` readable value references and `value_count`
/// writable values.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *mut f64,
    value_count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, `value_references` and `values`; the lengths are
    // checked equal first.
    status(unsafe {
        with_instance(instance, functions::GET_FLOAT64, |instance| {
            let references = scalar_references(value_references, reference_count, value_count)?;
            let values = output_slice(values, value_count, "values")?;
            get_numbers(instance, Kind::Real, references, |index, value| {
                values[index] = value
            })
        })
    })
}

/// `fmi3GetInt32`: the values of Int32 variables.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `value_references` and
/// `values` are NULL or point to `reference_count` readable value references and `value_count`
/// writable values.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *mut i32,
    value_count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, `value_references` and `values`; the lengths are
    // checked equal first.
    status(unsafe {
        with_instance(instance, functions::GET_INT32, |instance| {
            let references = scalar_references(value_references, reference_count, value_count)?;
            let values = output_slice(values, value_count, "values")?;
            get_numbers(instance, Kind::Integer, references, |index, value| {
                values[index] = value as i32
            })
        })
    })
}

/// `fmi3GetBoolean`: the values of Boolean variables (0 or 1).
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `value_references` and
/// `values` are NULL or point to `reference_count` readable value references and `value_count`
/// writable values.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *mut fmi3Boolean,
    value_count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, `value_references` and `values`; the lengths are
    // checked equal first.
    status(unsafe {
        with_instance(instance, functions::GET_BOOLEAN, |instance| {
            let references = scalar_references(value_references, reference_count, value_count)?;
            let values = output_slice(values, value_count, "values")?;
            get_numbers(instance, Kind::Boolean, references, |index, value| {
                values[index] = fmi3Boolean::from(value != 0.0)
            })
        })
    })
}

/// `fmi3GetString`: the values of String variables, valid until the next call on the instance.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `value_references` and
/// `values` are NULL or point to `reference_count` readable value references and `value_count`
/// writable pointers.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *mut *const c_char,
    value_count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, `value_references` and `values`; the lengths are
    // checked equal first.
    status(unsafe {
        with_instance(instance, functions::GET_STRING, |instance| {
            let references = scalar_references(value_references, reference_count, value_count)?;
            get_strings(instance, references, values)
        })
    })
}

/// Writes values of `kind`; `time` is the independent variable and cannot be set.
fn set_numbers(
    instance: &mut Instance,
    kind: Kind,
    references: &[u32],
    values: &[f64],
) -> CallResult {
    let time = time_reference(instance.declaration());
    if references.contains(&time) {
        return Err(format!(
            "value reference {time} (time) is the independent variable and cannot be set"
        )
        .into());
    }
    instance.set(kind, references, values)
}

/// `fmi3SetFloat64`: sets Float64 variables (not `time`), in their units.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `value_references` and
/// `values` are NULL or point to `reference_count` value references and `value_count` values, all
/// readable.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *const f64,
    value_count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, `value_references` and `values`; the lengths are
    // checked equal first.
    status(unsafe {
        with_instance(instance, functions::SET_FLOAT64, |instance| {
            let references = scalar_references(value_references, reference_count, value_count)?;
            let values = input_slice(values, value_count, "values")?;
            set_numbers(instance, Kind::Real, references, values)
        })
    })
}

/// `fmi3SetInt32`: sets Int32 variables.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `value_references` and
/// `values` are NULL or point to `reference_count` value references and `value_count` values, all
/// readable.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *const i32,
    value_count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, `value_references` and `values`; the lengths are
    // checked equal first.
    status(unsafe {
        with_instance(instance, functions::SET_INT32, |instance| {
            let references = scalar_references(value_references, reference_count, value_count)?;
            let values: Vec<f64> = input_slice(values, value_count, "values")?
                .iter()
                .map(|&value| value.into())
                .collect();
            set_numbers(instance, Kind::Integer, references, &values)
        })
    })
}

/// `fmi3SetBoolean`: sets Boolean variables (any value but 0 is true).
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `value_references` and
/// `values` are NULL or point to `reference_count` value references and `value_count` values, all
/// readable.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *const fmi3Boolean,
    value_count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, `value_references` and `values`; the lengths are
    // checked equal first.
    status(unsafe {
        with_instance(instance, functions::SET_BOOLEAN, |instance| {
            let references = scalar_references(value_references, reference_count, value_count)?;
            let values: Vec<f64> = input_slice(values, value_count, "values")?
                .iter()
                .map(|&value| if value != 0 { 1.0 } else { 0.0 })
                .collect();
            set_numbers(instance, Kind::Boolean, references, &values)
        })
    })
}

/// `fmi3SetString`: sets String variables (UTF-8 texts).
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `value_references` and
/// `values` are NULL or point to `reference_count` value references and `value_count` pointers,
/// each NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *const *const c_char,
    value_count: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, `value_references` and `values`; the lengths are
    // checked equal first.
    status(unsafe {
        with_instance(instance, functions::SET_STRING, |instance| {
            let references = scalar_references(value_references, reference_count, value_count)?;
            set_strings(instance, references, values)
        })
    })
}

/// fmi3DoStep. The units never return early and have no events; terminateSimulation is true
/// when a unit ended the step to stop the run (fmi3Discard), and lastSuccessfulTime is where
/// the instance is after the call: the step's end, or its start when the step was refused or
/// discarded. The out-arguments are written whatever the status, even for a call in a state
/// that does not allow it.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; the four outputs are NULL
/// or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut f64,
) -> fmi3Status {
    let flags = [event_handling_needed, terminate_simulation, early_return];
    let any_null = flags.iter().any(|flag| flag.is_null()) || last_successful_time.is_null();
    // SAFETY: the caller's contract on `instance`, the only pointer the call reads.
    let result = status(unsafe {
        with_instance(instance, functions::DO_STEP, |instance| {
            if any_null {
                return Err("eventHandlingNeeded, terminateSimulation, earlyReturn or \
                            lastSuccessfulTime is NULL"
                    .into());
            }
            instance.do_step(current_communication_point, communication_step_size)
        })
    });
    if !(instance.is_null() || any_null) {
        // SAFETY: `instance` is not NULL, so it is a live instance of this library (caller's
        // contract) that the call above no longer borrows; the four outputs are not NULL, so
        // they are writable.
        unsafe {
            let instance = &*instance.cast::<Instance>();
            *event_handling_needed = 0;
            *early_return = 0;
            *terminate_simulation = fmi3Boolean::from(instance.terminated_by_unit());
            *last_successful_time = instance.last_successful_time();
        }
    }
    result
}
