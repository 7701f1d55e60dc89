//! The exported FMI 3.0 Co-Simulation functions the units provide. Each converts its
//! arguments and delegates to the same [`Instance`] as FMI 2.0, with the FMI 3 names in the
//! log lines; panics are caught and answered with fmi3Fatal.
// Unsafe code allowed: the exported FMI 3.0 `extern "C"` functions (`#[no_mangle]`) and what
// they share with the FMI 2.0 ones take the master's raw pointers.
#![allow(unsafe_code)]
// The bodies of the `unsafe` functions are not yet split into `unsafe` blocks with their own
// SAFETY comments (as in abi.rs).
#![allow(unsafe_op_in_unsafe_fn)]
// Public items of the FMI 3.0 files still without a doc comment (issue 13): the lint is off
// here until they have one.
#![allow(missing_docs)]
// The safety contract of every function here is the FMI 3.0 standard's: the importer passes
// pointers it got from this library or arrays of the stated lengths.
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, c_void, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use super::time_reference;
use super::{fmi3Boolean, fmi3FMUState, fmi3Instance, fmi3Status, functions, status};
use crate::abi_common::*;
use crate::declaration::Kind;
use crate::ffi::{fmi2Type, FMI2_CO_SIMULATION, FMI2_ERROR};
use crate::instance::{CallResult, Instance, InstantiateArguments, Logger, LOG_CATEGORIES};
use crate::logger::Fmi3LogMessage;

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    category_count: usize,
    categories: *const *const c_char,
) -> fmi3Status {
    status(with_instance(
        instance,
        functions::SET_DEBUG_LOGGING,
        |instance| set_debug_logging(instance, logging_on != 0, categories, category_count),
    ))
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
        let name = CString::new(text(instance_name).unwrap_or("")).unwrap_or_default();
        logger.log(
            &name,
            FMI2_ERROR,
            LOG_CATEGORIES[1].0,
            "fmi3InstantiateCoSimulation: eventModeUsed is true, but the units have no \
             Event Mode (hasEventMode=\"false\")",
        );
        return std::ptr::null_mut();
    }
    instantiate(
        FMI2_CO_SIMULATION,
        instance_name,
        instantiation_token,
        resource_path,
        logging_on,
        logger,
    )
}

/// A new instance for `fmu_type` (the FMI 2 numbering of the interfaces), NULL when refused
/// (the reason logged); panics are caught.
pub(super) unsafe fn instantiate(
    fmu_type: fmi2Type,
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    logging_on: fmi3Boolean,
    logger: Logger,
) -> fmi3Instance {
    let instantiated = catch_unwind(AssertUnwindSafe(|| {
        Instance::instantiate(InstantiateArguments {
            instance_name: text(instance_name),
            fmu_type,
            guid: text(instantiation_token),
            resource_directory: text(resource_path).map(resource_directory),
            logger,
            logging_on: logging_on != 0,
        })
    }));
    match instantiated {
        Ok(Some(instance)) => Box::into_raw(instance).cast(),
        _ => std::ptr::null_mut(),
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    free_instance(instance, functions::FREE_INSTANCE);
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: fmi3Boolean,
    stop_time: f64,
) -> fmi3Status {
    status(with_instance(
        instance,
        functions::ENTER_INITIALIZATION_MODE,
        |instance| {
            instance.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))?;
            instance.enter_initialization_mode()
        },
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    status(with_instance(
        instance,
        functions::EXIT_INITIALIZATION_MODE,
        Instance::exit_initialization_mode,
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    status(with_instance(
        instance,
        functions::TERMINATE,
        Instance::terminate,
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    status(with_instance(instance, functions::RESET, Instance::reset))
}

/// The value references of a get or set: every variable is a scalar, so nValues must equal
/// nValueReferences.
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
    input_slice(value_references, reference_count, "valueReferences")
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

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *mut f64,
    value_count: usize,
) -> fmi3Status {
    status(with_instance(
        instance,
        functions::GET_FLOAT64,
        |instance| {
            let references = scalar_references(value_references, reference_count, value_count)?;
            let values = output_slice(values, value_count, "values")?;
            get_numbers(instance, Kind::Real, references, |index, value| {
                values[index] = value
            })
        },
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *mut i32,
    value_count: usize,
) -> fmi3Status {
    status(with_instance(instance, functions::GET_INT32, |instance| {
        let references = scalar_references(value_references, reference_count, value_count)?;
        let values = output_slice(values, value_count, "values")?;
        get_numbers(instance, Kind::Integer, references, |index, value| {
            values[index] = value as i32
        })
    }))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *mut fmi3Boolean,
    value_count: usize,
) -> fmi3Status {
    status(with_instance(
        instance,
        functions::GET_BOOLEAN,
        |instance| {
            let references = scalar_references(value_references, reference_count, value_count)?;
            let values = output_slice(values, value_count, "values")?;
            get_numbers(instance, Kind::Boolean, references, |index, value| {
                values[index] = fmi3Boolean::from(value != 0.0)
            })
        },
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *mut *const c_char,
    value_count: usize,
) -> fmi3Status {
    status(with_instance(instance, functions::GET_STRING, |instance| {
        let references = scalar_references(value_references, reference_count, value_count)?;
        get_strings(instance, references, values)
    }))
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

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *const f64,
    value_count: usize,
) -> fmi3Status {
    status(with_instance(
        instance,
        functions::SET_FLOAT64,
        |instance| {
            let references = scalar_references(value_references, reference_count, value_count)?;
            let values = input_slice(values, value_count, "values")?;
            set_numbers(instance, Kind::Real, references, values)
        },
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *const i32,
    value_count: usize,
) -> fmi3Status {
    status(with_instance(instance, functions::SET_INT32, |instance| {
        let references = scalar_references(value_references, reference_count, value_count)?;
        let values: Vec<f64> = input_slice(values, value_count, "values")?
            .iter()
            .map(|&value| value.into())
            .collect();
        set_numbers(instance, Kind::Integer, references, &values)
    }))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *const fmi3Boolean,
    value_count: usize,
) -> fmi3Status {
    status(with_instance(
        instance,
        functions::SET_BOOLEAN,
        |instance| {
            let references = scalar_references(value_references, reference_count, value_count)?;
            let values: Vec<f64> = input_slice(values, value_count, "values")?
                .iter()
                .map(|&value| if value != 0 { 1.0 } else { 0.0 })
                .collect();
            set_numbers(instance, Kind::Boolean, references, &values)
        },
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    value_references: *const u32,
    reference_count: usize,
    values: *const *const c_char,
    value_count: usize,
) -> fmi3Status {
    status(with_instance(instance, functions::SET_STRING, |instance| {
        let references = scalar_references(value_references, reference_count, value_count)?;
        set_strings(instance, references, values)
    }))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    status(with_instance(
        instance,
        functions::GET_FMU_STATE,
        |instance| get_fmu_state(instance, state),
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    state: fmi3FMUState,
) -> fmi3Status {
    status(with_instance(
        instance,
        functions::SET_FMU_STATE,
        |instance| set_fmu_state(instance, state),
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    status(with_instance(
        instance,
        functions::FREE_FMU_STATE,
        |instance| free_fmu_state(instance, state),
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    status(with_instance(
        instance,
        functions::SERIALIZED_FMU_STATE_SIZE,
        |instance| serialized_size(instance, state, size),
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut u8,
    size: usize,
) -> fmi3Status {
    status(with_instance(
        instance,
        functions::SERIALIZE_FMU_STATE,
        |instance| serialize(instance, state, bytes, size),
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    bytes: *const u8,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    status(with_instance(
        instance,
        functions::DESERIALIZE_FMU_STATE,
        |instance| deserialize(instance, bytes, size, state),
    ))
}

/// fmi3DoStep. The units never return early and have no events; terminateSimulation is true
/// when a unit ended the step to stop the run (fmi3Discard), and lastSuccessfulTime is where
/// the instance is after the call: the step's end, or its start when the step was refused or
/// discarded. The out-arguments are written whatever the status, even for a call in a state
/// that does not allow it.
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
    let result = status(with_instance(instance, functions::DO_STEP, |instance| {
        if any_null {
            return Err("eventHandlingNeeded, terminateSimulation, earlyReturn or \
                        lastSuccessfulTime is NULL"
                .into());
        }
        instance.do_step(current_communication_point, communication_step_size)
    }));
    if !(instance.is_null() || any_null) {
        let instance = &*instance.cast::<Instance>();
        *event_handling_needed = 0;
        *early_return = 0;
        *terminate_simulation = fmi3Boolean::from(instance.terminated_by_unit());
        *last_successful_time = instance.last_successful_time();
    }
    result
}
