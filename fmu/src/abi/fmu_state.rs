//! The exported FMI 2.0 functions on FMU states: get, set and free a state, and its
//! serialization (size, serialize, deserialize). Unsafe code as in the parent module: each body
//! is one `unsafe` block whose SAFETY comment names the pointers it relies on.

use crate::abi_common::*;
use crate::ffi::*;
use crate::instance::functions;

/// `fmi2GetFMUstate`: saves the instance's state into a new or the given FMU state.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    component: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `state` is NULL (refused) or points to NULL
    // or to a state this library made for this instance.
    unsafe {
        with_instance(component, functions::GET_FMU_STATE, |instance| {
            get_fmu_state(instance, state)
        })
    }
}

/// `fmi2SetFMUstate`: restores a saved FMU state.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(
    component: fmi2Component,
    state: fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `state` is NULL (refused) or a state this
    // library made for this instance and has not freed.
    unsafe {
        with_instance(component, functions::SET_FMU_STATE, |instance| {
            set_fmu_state(instance, state)
        })
    }
}

/// `fmi2FreeFMUstate`: frees an FMU state.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    component: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `state` is NULL (refused) or points to NULL
    // or to a state this library made for this instance.
    unsafe {
        with_instance(component, functions::FREE_FMU_STATE, |instance| {
            free_fmu_state(instance, state)
        })
    }
}

/// `fmi2SerializedFMUstateSize`: the size (bytes) of an FMU state serialized.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    component: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `state` is a state this library made for
    // this instance and `size` is writable (NULL pointers are refused).
    unsafe {
        with_instance(
            component,
            functions::SERIALIZED_FMU_STATE_SIZE,
            |instance| serialized_size(instance, state, size),
        )
    }
}

/// `fmi2SerializeFMUstate`: writes an FMU state into the master's buffer.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    component: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `state` is a state this library made for
    // this instance and `bytes` points to `size` writable bytes (NULL pointers are refused).
    unsafe {
        with_instance(component, functions::SERIALIZE_FMU_STATE, |instance| {
            serialize(instance, state, bytes.cast(), size)
        })
    }
}

/// `fmi2DeSerializeFMUstate`: reads an FMU state from bytes, checked before it is accepted.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    component: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `component` is live or NULL (module doc); `bytes` points to `size` bytes and `state`
    // to a writable state pointer (NULL pointers are refused).
    unsafe {
        with_instance(component, functions::DESERIALIZE_FMU_STATE, |instance| {
            deserialize(instance, bytes.cast(), size, state)
        })
    }
}
