//! Every exported FMI 2.0 function (common and Co-Simulation), and nothing else. Each one
//! answers NULL pointers, converts its arguments, catches panics (turning them into fmi2Fatal
//! with the panic text logged) and delegates to [`Instance`].
// Unsafe code allowed: the exported `extern "C"` functions (`#[no_mangle]`) take the
// master's raw pointers.
#![allow(unsafe_code)]
// The bodies of the `unsafe extern "C"` functions are not yet split into `unsafe` blocks with
// their own SAFETY comments: left to the FMI 3.0 work, which rewrites this file.
#![allow(unsafe_op_in_unsafe_fn)]
// The safety contract of every function here is the FMI 2.0 standard's: the master passes
// pointers it got from this library or arrays of the stated lengths.
#![allow(clippy::missing_safety_doc)]

use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::abi_common::*;
use crate::declaration::Kind;
use crate::ffi::*;
use crate::instance::{functions, resource_directory, Instance, InstantiateArguments, Logger};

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
    with_instance(component, functions::SET_DEBUG_LOGGING, |instance| {
        set_debug_logging(instance, logging_on != 0, categories, category_count)
    })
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
        Instance::instantiate(InstantiateArguments {
            instance_name: text(instance_name),
            fmu_type,
            guid: text(guid),
            resource_directory: text(resource_location).map(resource_directory),
            logger: Logger::Fmi2(*callbacks),
            logging_on: logging_on != 0,
        })
    }));
    match instantiated {
        Ok(Some(instance)) => Box::into_raw(instance).cast(),
        _ => std::ptr::null_mut(),
    }
}

/// `fmi2FreeInstance`: sends the unit to its safe state and frees the instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(component: fmi2Component) {
    free_instance(component, functions::FREE_INSTANCE)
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
    with_instance(component, functions::SETUP_EXPERIMENT, |instance| {
        instance.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
    })
}

/// `fmi2EnterInitializationMode`: enters initialization mode.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(component: fmi2Component) -> fmi2Status {
    with_instance(
        component,
        functions::ENTER_INITIALIZATION_MODE,
        |instance| instance.enter_initialization_mode(),
    )
}

/// `fmi2ExitInitializationMode`: builds the model from the parameters and leaves initialization mode.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(component: fmi2Component) -> fmi2Status {
    with_instance(component, functions::EXIT_INITIALIZATION_MODE, |instance| {
        instance.exit_initialization_mode()
    })
}

/// `fmi2Terminate`: ends the simulation (the unit's safe state first).
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(component: fmi2Component) -> fmi2Status {
    with_instance(component, functions::TERMINATE, Instance::terminate)
}

/// `fmi2Reset`: back to the instantiated state with the start values (the unit's safe state first).
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(component: fmi2Component) -> fmi2Status {
    with_instance(component, functions::RESET, Instance::reset)
}

/// `fmi2GetReal`: Real values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *mut fmi2Real,
) -> fmi2Status {
    with_instance(component, functions::GET_REAL, |instance| {
        let references = input_slice(value_references, count, "vr")?;
        let values = output_slice(values, count, "value")?;
        instance.get(Kind::Real, references, |index, value| values[index] = value)
    })
}

/// `fmi2GetInteger`: Integer values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(component, functions::GET_INTEGER, |instance| {
        let references = input_slice(value_references, count, "vr")?;
        let values = output_slice(values, count, "value")?;
        instance.get(Kind::Integer, references, |index, value| {
            values[index] = value as fmi2Integer
        })
    })
}

/// `fmi2GetBoolean`: Boolean values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(component, functions::GET_BOOLEAN, |instance| {
        let references = input_slice(value_references, count, "vr")?;
        let values = output_slice(values, count, "value")?;
        instance.get(Kind::Boolean, references, |index, value| {
            values[index] = fmi2Boolean::from(value != 0.0)
        })
    })
}

/// `fmi2GetString`: String values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *mut fmi2String,
) -> fmi2Status {
    with_instance(component, functions::GET_STRING, |instance| {
        get_strings(
            instance,
            input_slice(value_references, count, "vr")?,
            values,
        )
    })
}

/// `fmi2SetReal`: sets Real values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *const fmi2Real,
) -> fmi2Status {
    with_instance(component, functions::SET_REAL, |instance| {
        let references = input_slice(value_references, count, "vr")?;
        let values = input_slice(values, count, "value")?;
        instance.set(Kind::Real, references, values)
    })
}

/// `fmi2SetInteger`: sets Integer values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *const fmi2Integer,
) -> fmi2Status {
    with_instance(component, functions::SET_INTEGER, |instance| {
        let references = input_slice(value_references, count, "vr")?;
        let values: Vec<f64> = input_slice(values, count, "value")?
            .iter()
            .map(|&value| value.into())
            .collect();
        instance.set(Kind::Integer, references, &values)
    })
}

/// `fmi2SetBoolean`: sets Boolean values by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *const fmi2Boolean,
) -> fmi2Status {
    with_instance(component, functions::SET_BOOLEAN, |instance| {
        let references = input_slice(value_references, count, "vr")?;
        let values: Vec<f64> = input_slice(values, count, "value")?
            .iter()
            .map(|&value| if value != 0 { 1.0 } else { 0.0 })
            .collect();
        instance.set(Kind::Boolean, references, &values)
    })
}

/// `fmi2SetString`: sets String parameters by value reference.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    component: fmi2Component,
    value_references: *const fmi2ValueReference,
    count: usize,
    values: *const fmi2String,
) -> fmi2Status {
    with_instance(component, functions::SET_STRING, |instance| {
        set_strings(
            instance,
            input_slice(value_references, count, "vr")?,
            values,
        )
    })
}

/// `fmi2GetFMUstate`: saves the instance's state into a new or the given FMU state.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    component: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(component, functions::GET_FMU_STATE, |instance| {
        get_fmu_state(instance, state)
    })
}

/// `fmi2SetFMUstate`: restores a saved FMU state.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(
    component: fmi2Component,
    state: fmi2FMUstate,
) -> fmi2Status {
    with_instance(component, functions::SET_FMU_STATE, |instance| {
        set_fmu_state(instance, state)
    })
}

/// `fmi2FreeFMUstate`: frees an FMU state.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    component: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(component, functions::FREE_FMU_STATE, |instance| {
        free_fmu_state(instance, state)
    })
}

/// `fmi2SerializedFMUstateSize`: the size (bytes) of an FMU state serialized.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    component: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with_instance(
        component,
        functions::SERIALIZED_FMU_STATE_SIZE,
        |instance| serialized_size(instance, state, size),
    )
}

/// `fmi2SerializeFMUstate`: writes an FMU state into the master's buffer.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    component: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with_instance(component, functions::SERIALIZE_FMU_STATE, |instance| {
        serialize(instance, state, bytes.cast(), size)
    })
}

/// `fmi2DeSerializeFMUstate`: reads an FMU state from bytes, checked before it is accepted.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    component: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(component, functions::DESERIALIZE_FMU_STATE, |instance| {
        deserialize(instance, bytes.cast(), size, state)
    })
}

/// `fmi2GetDirectionalDerivative`: exact for the plant in Model Exchange (d derivatives / d
/// states, inputs); fmi2Error for every Co-Simulation instance.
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

/// `fmi2SetRealInputDerivatives`: not supported (fmi2Error).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    component: fmi2Component,
    _value_references: *const fmi2ValueReference,
    _count: usize,
    _orders: *const fmi2Integer,
    _values: *const fmi2Real,
) -> fmi2Status {
    with_instance(component, functions::SET_REAL_INPUT_DERIVATIVES, |_| {
        not_supported("canInterpolateInputs is false")
    })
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
    with_instance(component, functions::GET_REAL_OUTPUT_DERIVATIVES, |_| {
        not_supported("maxOutputDerivativeOrder is 0")
    })
}

/// `fmi2DoStep`: advances the unit from the current communication point by the step size.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    component: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    with_instance(component, functions::DO_STEP, |instance| {
        instance.do_step(current_communication_point, communication_step_size)
    })
}

/// `fmi2CancelStep`: not supported: steps are synchronous.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(component: fmi2Component) -> fmi2Status {
    with_instance(component, functions::CANCEL_STEP, |_| {
        not_supported("steps are synchronous")
    })
}

/// `fmi2GetStatus`: not supported (fmi2Error): steps are synchronous, no status is pending.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    component: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    with_instance(component, functions::GET_STATUS, |_| {
        not_supported("steps are synchronous, there is no pending status")
    })
}

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime: the end of the last step (s).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    component: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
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

/// `fmi2GetIntegerStatus`: not supported (fmi2Error): there is no Integer status.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    component: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(component, functions::GET_INTEGER_STATUS, |_| {
        not_supported("there is no Integer status")
    })
}

/// `fmi2GetBooleanStatus`: fmi2Terminated: whether the unit asked to end the simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    component: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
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

/// `fmi2GetStringStatus`: not supported (fmi2Error): steps are synchronous, no status is pending.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    component: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    with_instance(component, functions::GET_STRING_STATUS, |_| {
        not_supported("steps are synchronous, there is no pending status")
    })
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
        let component = fmi2Instantiate(
            c"abi-test".as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &no_callbacks(),
            0,
            0,
        );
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
