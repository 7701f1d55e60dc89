//! The exported FMI 3.0 FMU state functions: get, set and free a state, and its serialized
//! form. Each delegates to the same [`Instance`](crate::instance::Instance) state machinery as
//! FMI 2.0; panics are caught and answered with fmi3Fatal.

// Unsafe code allowed: the exported FMI 3.0 `extern "C"` functions (`#[no_mangle]`) take the
// importer's raw pointers (see `abi.rs`).
#![allow(unsafe_code)]

use super::{fmi3FMUState, fmi3Instance, fmi3Status, functions, status};
use crate::abi_common::*;

/// `fmi3GetFMUState`: saves the instance's state into a new or the given FMU state.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `state` is NULL or points
/// to NULL or to a state this library made for this instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance` and `state` (NULL is refused).
    status(unsafe {
        with_instance(instance, functions::GET_FMU_STATE, |instance| {
            get_fmu_state(instance, state)
        })
    })
}

/// `fmi3SetFMUState`: restores a saved FMU state.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `state` is NULL or a state
/// this library made for this instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    state: fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`; `state` is only compared with the instance's
    // states.
    status(unsafe {
        with_instance(instance, functions::SET_FMU_STATE, |instance| {
            set_fmu_state(instance, state)
        })
    })
}

/// `fmi3FreeFMUState`: frees an FMU state and sets the pointer to NULL.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `state` is NULL or points
/// to NULL or to a state this library made for this instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance` and `state` (NULL is refused).
    status(unsafe {
        with_instance(instance, functions::FREE_FMU_STATE, |instance| {
            free_fmu_state(instance, state)
        })
    })
}

/// `fmi3SerializedFMUStateSize`: the size (bytes) of an FMU state serialized.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `size` is NULL or points to
/// a writable `usize`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance` and `size` (NULL is refused).
    status(unsafe {
        with_instance(instance, functions::SERIALIZED_FMU_STATE_SIZE, |instance| {
            serialized_size(instance, state, size)
        })
    })
}

/// `fmi3SerializeFMUState`: writes an FMU state into `size` bytes.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `bytes` is NULL or points
/// to `size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut u8,
    size: usize,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, `bytes` and `size`.
    status(unsafe {
        with_instance(instance, functions::SERIALIZE_FMU_STATE, |instance| {
            serialize(instance, state, bytes, size)
        })
    })
}

/// `fmi3DeserializeFMUState`: a new or the given FMU state from `size` serialized bytes.
///
/// # Safety
/// `instance` is NULL or an instance of this library that is not freed; `bytes` is NULL or points
/// to `size` readable bytes; `state` is NULL or points to NULL or to a state this library made for
/// this instance.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    bytes: *const u8,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the caller's contract on `instance`, `bytes`, `size` and `state` (NULL is refused).
    status(unsafe {
        with_instance(instance, functions::DESERIALIZE_FMU_STATE, |instance| {
            deserialize(instance, bytes, size, state)
        })
    })
}
