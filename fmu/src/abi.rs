//! Every exported FMI 2.0 function (common and Co-Simulation), and nothing else. Each one
//! answers NULL pointers, converts its arguments, catches panics (turning them into fmi2Fatal
//! with the panic text logged) and delegates to [`Instance`]. The common functions are here,
//! those on FMU states in `fmu_state`, the Co-Simulation ones in `co_simulation`; all are
//! re-exported here.
// Unsafe code allowed: the exported `extern "C"` functions (`#[no_mangle]`) take the
// master's raw pointers. Each body is one `unsafe` block whose SAFETY comment names the
// pointers it relies on; "`component` is live or NULL" is FMI 2.0's contract for every call on
// an instance: NULL (answered by `with_instance`) or an instance this library returned from
// fmi2Instantiate and has not freed.
#![allow(unsafe_code)]
// The safety contract of every function here is the FMI 2.0 standard's: the master passes
// pointers it got from this library or arrays of the stated lengths.
#![allow(clippy::missing_safety_doc)]

mod co_simulation;
mod fmu_state;

use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::abi_common::*;
use crate::declaration::Kind;
use crate::ffi::*;
use crate::instance::{functions, resource_directory, Instance, InstantiateArguments, Logger};
pub use co_simulation::{
    fmi2CancelStep, fmi2DoStep, fmi2GetBooleanStatus, fmi2GetIntegerStatus,
    fmi2GetRealOutputDerivatives, fmi2GetRealStatus, fmi2GetStatus, fmi2GetStringStatus,
    fmi2SetRealInputDerivatives,
};
pub use fmu_state::{
    fmi2DeSerializeFMUstate, fmi2FreeFMUstate, fmi2GetFMUstate, fmi2SerializeFMUstate,
    fmi2SerializedFMUstateSize, fmi2SetFMUstate,
};

/// `fmi2GetTypesPlatform`: the types platform of the headers, "default".
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: the FMI version, "2.0".
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> fmi2String {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`: turns debug logging on or off for the given log categories.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    component: fmi2Component,
    logging_on: fmi2Boolean,
    category_count: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `categories` is NULL or points to
    // `category_count` C strings, as the standard requires.
    unsafe {
        with_instance(component, functions::SET_DEBUG_LOGGING, |instance| {
            set_debug_logging(instance, logging_on != 0, categories, category_count)
        })
    }
}

/// `fmi2Instantiate`: a new instance of the unit with the given GUID (NULL, with the reason logged, when it cannot be made).
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    callbacks: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if callbacks.is_null() {
        return std::ptr::null_mut();
    }
    let instantiated = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the three strings are NULL or NUL-terminated and `callbacks` (not NULL) points to
        // the master's callback functions, as FMI 2.0 requires of fmi2Instantiate.
        let arguments = unsafe {
            InstantiateArguments {
                instance_name: text(instance_name),
                fmu_type,
                guid: text(guid),
                resource_directory: text(resource_location).map(resource_directory),
                logger: Logger::Fmi2(*callbacks),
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

/// `fmi2FreeInstance`: sends the unit to its safe state and frees the instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(component: fmi2Component) {
    // SAFETY: `component` is NULL or an instance this library returned from fmi2Instantiate and has
    // not freed; the master does not use it after this call (FMI 2.0).
    unsafe { free_instance(component, functions::FREE_INSTANCE) }
}

/// `fmi2SetupExperiment`: the start time, the stop time and the tolerance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    component: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc), the only pointer argument.
    unsafe {
        with_instance(component, functions::SETUP_EXPERIMENT, |instance| {
            instance.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
        })
    }
}

/// `fmi2EnterInitializationMode`: enters initialization mode.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(component: fmi2Component) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc), the only pointer argument.
    unsafe {
        with_instance(
            component,
            functions::ENTER_INITIALIZATION_MODE,
            |instance| instance.enter_initialization_mode(),
        )
    }
}

/// `fmi2ExitInitializationMode`: builds the model from the parameters and leaves initialization mode.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(component: fmi2Component) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc), the only pointer argument.
    unsafe {
        with_instance(component, functions::EXIT_INITIALIZATION_MODE, |instance| {
            instance.exit_initialization_mode()
        })
    }
}

/// `fmi2Terminate`: ends the simulation (the unit's safe state first).
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(component: fmi2Component) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc), the only pointer argument.
    unsafe { with_instance(component, functions::TERMINATE, Instance::terminate) }
}

/// `fmi2Reset`: back to the instantiated state with the start values (the unit's safe state first).
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(component: fmi2Component) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc), the only pointer argument.
    unsafe { with_instance(component, functions::RESET, Instance::reset) }
}

/// `fmi2GetReal`: Real values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `value_references` and `values` point to
    // `count` elements each (input_slice and output_slice refuse NULL unless `count` is 0).
    unsafe {
        with_instance(component, functions::GET_REAL, |instance| {
            let references = input_slice(value_references, count, "vr")?;
            let values = output_slice(values, count, "value")?;
            instance.get(Kind::Real, references, |index, value| values[index] = value)
        })
    }
}

/// `fmi2GetInteger`: Integer values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `value_references` and `values` point to
    // `count` elements each (input_slice and output_slice refuse NULL unless `count` is 0).
    unsafe {
        with_instance(component, functions::GET_INTEGER, |instance| {
            let references = input_slice(value_references, count, "vr")?;
            let values = output_slice(values, count, "value")?;
            instance.get(Kind::Integer, references, |index, value| {
                values[index] = value as fmi2Integer
            })
        })
    }
}

/// `fmi2GetBoolean`: Boolean values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `value_references` and `values` point to
    // `count` elements each (input_slice and output_slice refuse NULL unless `count` is 0).
    unsafe {
        with_instance(component, functions::GET_BOOLEAN, |instance| {
            let references = input_slice(value_references, count, "vr")?;
            let values = output_slice(values, count, "value")?;
            instance.get(Kind::Boolean, references, |index, value| {
                values[index] = fmi2Boolean::from(value != 0.0)
            })
        })
    }
}

/// `fmi2GetString`: String values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `value_references` points to `count`
    // elements and `values` to `count` writable string pointers (NULL is refused unless `count` is
    // 0).
    unsafe {
        with_instance(component, functions::GET_STRING, |instance| {
            get_strings(
                instance,
                input_slice(value_references, count, "vr")?,
                values,
            )
        })
    }
}

/// `fmi2SetReal`: sets Real values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `value_references` and `values` point to
    // `count` elements each (input_slice and output_slice refuse NULL unless `count` is 0).
    unsafe {
        with_instance(component, functions::SET_REAL, |instance| {
            let references = input_slice(value_references, count, "vr")?;
            let values = input_slice(values, count, "value")?;
            instance.set(Kind::Real, references, values)
        })
    }
}

/// `fmi2SetInteger`: sets Integer values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `value_references` and `values` point to
    // `count` elements each (input_slice and output_slice refuse NULL unless `count` is 0).
    unsafe {
        with_instance(component, functions::SET_INTEGER, |instance| {
            let references = input_slice(value_references, count, "vr")?;
            let values: Vec<f64> = input_slice(values, count, "value")?
                .iter()
                .map(|&value| value.into())
                .collect();
            instance.set(Kind::Integer, references, &values)
        })
    }
}

/// `fmi2SetBoolean`: sets Boolean values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `value_references` and `values` point to
    // `count` elements each (input_slice and output_slice refuse NULL unless `count` is 0).
    unsafe {
        with_instance(component, functions::SET_BOOLEAN, |instance| {
            let references = input_slice(value_references, count, "vr")?;
            let values: Vec<f64> = input_slice(values, count, "value")?
                .iter()
                .map(|&value| if value != 0 { 1.0 } else { 0.0 })
                .collect();
            instance.set(Kind::Boolean, references, &values)
        })
    }
}

/// `fmi2SetString`: sets String parameters by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *const fmi2String,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `value_references` points to `count`
    // elements and `values` to `count` C strings (NULL is refused unless `count` is 0).
    unsafe {
        with_instance(component, functions::SET_STRING, |instance| {
            set_strings(
                instance,
                input_slice(value_references, count, "vr")?,
                values,
            )
        })
    }
}

/// `fmi2GetDirectionalDerivative`: exact partial derivatives of outputs with respect to states
/// and inputs, in Model Exchange and Co-Simulation, for the units that declare them.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    component: fmi2Component,
    unknowns: *const fmi2ValueReference,
    unknown_count: usize,
    knowns: *const fmi2ValueReference,
    known_count: usize,
    seed: *const fmi2Real,
    sensitivity: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `unknowns` and `sensitivity` point to
    // `unknown_count` elements, `knowns` and `seed` to `known_count` (NULL is refused unless the
    // count is 0).
    unsafe {
        with_instance(
            component,
            functions::GET_DIRECTIONAL_DERIVATIVE,
            |instance| {
                instance.get_directional_derivative(
                    input_slice(unknowns, unknown_count, "vUnknown_ref")?,
                    input_slice(knowns, known_count, "vKnown_ref")?,
                    input_slice(seed, known_count, "dvKnown")?,
                    output_slice(sensitivity, unknown_count, "dvUnknown")?,
                )
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry::unit_by_identifier;

    fn no_callbacks() -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        }
    }

    unsafe fn instantiate(identifier: &str) -> fmi2Component {
        let unit = unit_by_identifier(identifier).expect("registered");
        let guid = std::ffi::CString::new(unit.declaration().guid.clone()).expect("no NUL");
        // SAFETY: NUL-terminated strings and callbacks that live through the call.
        let component = unsafe {
            fmi2Instantiate(
                c"abi-test".as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                &no_callbacks(),
                0,
                0,
            )
        };
        assert!(!component.is_null());
        component
    }

    #[test]
    fn a_panic_becomes_fmi2_fatal_and_only_free_remains() {
        // SAFETY: an instance of this library, freed once at the end.
        unsafe {
            let component = instantiate("TrapezoidalTrajectory");
            let status = with_instance(component, functions::RESET, |_| {
                panic!("deliberate panic in a test")
            });
            assert_eq!(status, FMI2_FATAL);
            assert_eq!(fmi2Reset(component), FMI2_ERROR);
            assert_eq!(fmi2EnterInitializationMode(component), FMI2_ERROR);
            fmi2FreeInstance(component);
        }
    }

    #[test]
    fn null_arrays_and_states_are_answered() {
        // SAFETY: an instance of this library; the NULL arrays are what the test passes.
        unsafe {
            let component = instantiate("SoftFingerHand");
            assert_eq!(fmi2SetupExperiment(component, 0, 0.0, 0.0, 0, 0.0), FMI2_OK);
            assert_eq!(fmi2EnterInitializationMode(component), FMI2_OK);
            assert_eq!(fmi2ExitInitializationMode(component), FMI2_OK);
            let mut value = 0.0;
            let reference = 0;
            // Empty arrays may be NULL.
            assert_eq!(
                fmi2GetReal(component, std::ptr::null(), 0, std::ptr::null_mut()),
                FMI2_OK
            );
            assert_eq!(
                fmi2GetReal(component, std::ptr::null(), 1, &mut value),
                FMI2_ERROR
            );
            assert_eq!(fmi2Reset(component), FMI2_OK);
            assert_eq!(
                fmi2SetReal(component, &reference, 1, std::ptr::null()),
                FMI2_ERROR
            );
            assert_eq!(fmi2Reset(component), FMI2_OK);
            assert_eq!(fmi2GetFMUstate(component, std::ptr::null_mut()), FMI2_ERROR);
            assert_eq!(fmi2Reset(component), FMI2_OK);
            assert_eq!(fmi2SetFMUstate(component, std::ptr::null_mut()), FMI2_ERROR);
            assert_eq!(fmi2Reset(component), FMI2_OK);
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(component, &mut state), FMI2_OK);
            let mut size = 0;
            assert_eq!(
                fmi2SerializedFMUstateSize(component, state, &mut size),
                FMI2_OK
            );
            let mut bytes = vec![0 as fmi2Byte; size - 1];
            assert_eq!(
                fmi2SerializeFMUstate(component, state, bytes.as_mut_ptr(), bytes.len()),
                FMI2_ERROR
            );
            assert_eq!(fmi2Reset(component), FMI2_OK);
            assert_eq!(fmi2FreeFMUstate(component, &mut state), FMI2_OK);
            assert!(state.is_null());
            assert_eq!(
                fmi2GetDirectionalDerivative(
                    component,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null_mut()
                ),
                FMI2_ERROR
            );
            fmi2FreeInstance(component);
        }
    }
}
