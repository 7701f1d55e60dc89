//! What the exported FMI 2.0 and FMI 3.0 functions share: running a call on an instance with
//! panics caught, converting C arrays and strings, and the bodies of the functions whose
//! arguments are the same in both standards (FMU states, String values).
// Unsafe code allowed: the exported FMI 3.0 `extern "C"` functions (`#[no_mangle]`) and what
// they share with the FMI 2.0 ones take the master's raw pointers.
#![allow(unsafe_code)]

use std::any::Any;
use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::ffi::fmi2Status;
use crate::instance::{CallResult, Failure, Function, Instance};

fn panic_text(payload: &(dyn Any + Send)) -> String {
    if let Some(text) = payload.downcast_ref::<&str>() {
        (*text).to_owned()
    } else if let Some(text) = payload.downcast_ref::<String>() {
        text.clone()
    } else {
        "panic without a message".to_owned()
    }
}

/// Runs `body` on the instance behind `component` under the state table of `function`; NULL
/// answers Error (3 in both standards).
///
/// # Safety
/// `component` is NULL or an instance this library instantiated and has not freed, used by no
/// other call at the same time (both standards' contract).
pub unsafe fn with_instance(
    component: *mut c_void,
    function: Function,
    body: impl FnOnce(&mut Instance) -> CallResult,
) -> fmi2Status {
    // SAFETY: the caller's contract on `component`.
    unsafe { run_call(component, function, Instance::call, body) }
}

/// As [`with_instance`] for a Model Exchange function: an instance created for Co-Simulation
/// answers Error, the log saying why.
///
/// # Safety
/// As [`with_instance`].
pub unsafe fn with_model_exchange_instance(
    component: *mut c_void,
    function: Function,
    body: impl FnOnce(&mut Instance) -> CallResult,
) -> fmi2Status {
    // SAFETY: the caller's contract on `component`.
    unsafe { run_call(component, function, Instance::call_model_exchange, body) }
}

/// Runs `call(instance, function, body)` on the instance behind `component` with panics
/// caught (turned into Fatal); NULL answers Error.
///
/// # Safety
/// As [`with_instance`].
unsafe fn run_call<B: FnOnce(&mut Instance) -> CallResult>(
    component: *mut c_void,
    function: Function,
    call: fn(&mut Instance, Function, B) -> fmi2Status,
    body: B,
) -> fmi2Status {
    if component.is_null() {
        return crate::ffi::FMI2_ERROR;
    }
    let instance = component.cast::<Instance>();
    match catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `instance` is not NULL, so by the caller's contract it is a live `Instance`
        // no other call uses; this reference ends with the closure.
        let instance = unsafe { &mut *instance };
        call(instance, function, body)
    })) {
        Ok(status) => status,
        // SAFETY: as in the closure, whose reference is gone once `catch_unwind` returns.
        Err(payload) => unsafe { (*instance).fatal(function, &panic_text(payload.as_ref())) },
    }
}

/// Frees the instance behind `component` when `function` (the standard's FreeInstance) is
/// allowed in its state.
///
/// # Safety
/// As [`with_instance`]; after a call that frees it, `component` is dangling and must not be
/// used again.
pub unsafe fn free_instance(component: *mut c_void, function: Function) {
    if component.is_null() {
        return;
    }
    let instance = component.cast::<Instance>();
    // SAFETY: `instance` is not NULL, so by the caller's contract it is a live `Instance`.
    if function.allowed_in(unsafe { (*instance).lifecycle() }) {
        // Dropping owned memory cannot fail; a panic here could only come from a bug.
        let _ = catch_unwind(AssertUnwindSafe(|| {
            // SAFETY: `instance` came from `Box::into_raw` at instantiation and is not yet
            // freed (caller's contract); no reference to it outlives this call.
            drop(unsafe { Box::from_raw(instance) })
        }));
    }
}

/// An input array of `count` elements; NULL is accepted only when empty.
///
/// # Safety
/// `pointer` is NULL or points to `count` initialized elements that nothing writes to for `'a`.
pub unsafe fn input_slice<'a, T>(
    pointer: *const T,
    count: usize,
    what: &str,
) -> CallResult<&'a [T]> {
    if count == 0 {
        Ok(&[])
    } else if pointer.is_null() {
        Err(Failure(format!("{what} is NULL")))
    } else {
        // SAFETY: `pointer` is not NULL, so by the caller's contract it points to `count`
        // initialized elements left unchanged for `'a`.
        Ok(unsafe { std::slice::from_raw_parts(pointer, count) })
    }
}

/// An output array of `count` elements; NULL is accepted only when empty.
///
/// # Safety
/// `pointer` is NULL or points to `count` initialized elements that nothing else reads or
/// writes for `'a`.
pub unsafe fn output_slice<'a, T>(
    pointer: *mut T,
    count: usize,
    what: &str,
) -> CallResult<&'a mut [T]> {
    if count == 0 {
        Ok(&mut [])
    } else if pointer.is_null() {
        Err(Failure(format!("{what} is NULL")))
    } else {
        // SAFETY: `pointer` is not NULL, so by the caller's contract it points to `count`
        // initialized elements no one else touches for `'a`.
        Ok(unsafe { std::slice::from_raw_parts_mut(pointer, count) })
    }
}

/// A C string argument, none when NULL (or not UTF-8).
///
/// # Safety
/// `pointer` is NULL or points to a NUL-terminated string left unchanged for `'a`.
pub unsafe fn text<'a>(pointer: *const c_char) -> Option<&'a str> {
    if pointer.is_null() {
        None
    } else {
        // SAFETY: `pointer` is not NULL, so by the caller's contract it is a NUL-terminated
        // string left unchanged for `'a`.
        unsafe { CStr::from_ptr(pointer) }.to_str().ok()
    }
}

/// The failure of a function the units do not provide.
pub fn not_supported(what: &str) -> CallResult {
    Err(Failure(format!("not supported: {what}")))
}

/// SetDebugLogging: the category names, then the instance.
///
/// # Safety
/// `categories` is NULL or points to `category_count` pointers, each NULL or a NUL-terminated
/// string (both standards' contract).
pub unsafe fn set_debug_logging(
    instance: &mut Instance,
    logging_on: bool,
    categories: *const *const c_char,
    category_count: usize,
) -> CallResult {
    // SAFETY: the caller's contract on `categories` and `category_count`.
    let pointers = unsafe { input_slice(categories, category_count, "categories") }?;
    let mut names = Vec::with_capacity(pointers.len());
    for &pointer in pointers {
        // SAFETY: each category is NULL or a NUL-terminated string (caller's contract).
        names.push(unsafe { text(pointer) }.ok_or("a category is NULL or not UTF-8")?);
    }
    instance.set_debug_logging(logging_on, &names)
}

/// GetString: pointers to the instance's NUL-terminated texts, valid until they change
/// (both standards require them until the next call on the instance).
///
/// # Safety
/// `values` is NULL or points to `references.len()` writable pointers.
pub unsafe fn get_strings(
    instance: &mut Instance,
    references: &[u32],
    values: *mut *const c_char,
) -> CallResult {
    // SAFETY: the caller's contract on `values`.
    let values = unsafe { output_slice(values, references.len(), "value") }?;
    instance.get_texts(references, |index, text| values[index] = text.as_ptr())
}

/// SetString: every text must be a UTF-8 C string.
///
/// # Safety
/// `values` is NULL or points to `references.len()` pointers, each NULL or a NUL-terminated
/// string.
pub unsafe fn set_strings(
    instance: &mut Instance,
    references: &[u32],
    values: *const *const c_char,
) -> CallResult {
    // SAFETY: the caller's contract on `values`.
    let pointers = unsafe { input_slice(values, references.len(), "value") }?;
    let mut texts = Vec::with_capacity(pointers.len());
    for (&reference, &pointer) in references.iter().zip(pointers) {
        // SAFETY: each value is NULL or a NUL-terminated string (caller's contract).
        texts.push(unsafe { text(pointer) }.ok_or_else(|| {
            Failure(format!(
                "the value for value reference {reference} is NULL or not UTF-8"
            ))
        })?);
    }
    instance.set_texts(references, &texts)
}

/// GetFMUstate: a new state, or the one `*state` names when it is not NULL.
///
/// # Safety
/// `state` is NULL or points to a writable FMU state pointer, NULL or one this instance made.
pub unsafe fn get_fmu_state(instance: &mut Instance, state: *mut *mut c_void) -> CallResult {
    if state.is_null() {
        return Err("FMUstate is NULL".into());
    }
    let saved = instance.get_state()?;
    // SAFETY: `state` is not NULL, so by the caller's contract it points to a readable and
    // writable FMU state pointer.
    unsafe { *state = instance.keep_state((*state).cast(), saved)?.cast() };
    Ok(())
}

/// SetFMUstate: the instance takes the values of the saved state.
///
/// # Safety
/// No pointer is read through: `state` is only compared with the instance's own states (the
/// function is `unsafe` as its siblings are).
pub unsafe fn set_fmu_state(instance: &mut Instance, state: *mut c_void) -> CallResult {
    if state.is_null() {
        return Err("FMUstate is NULL".into());
    }
    instance.set_state(state.cast())
}

/// FreeFMUstate: frees `*state` (NULL is nothing to free) and sets it to NULL.
///
/// # Safety
/// `state` is NULL or points to a readable and writable FMU state pointer.
pub unsafe fn free_fmu_state(instance: &mut Instance, state: *mut *mut c_void) -> CallResult {
    if state.is_null() {
        return Err("FMUstate is NULL".into());
    }
    // SAFETY: `state` is not NULL, so by the caller's contract it points to a readable and
    // writable FMU state pointer.
    unsafe {
        if !(*state).is_null() {
            instance.free_state((*state).cast())?;
            *state = std::ptr::null_mut();
        }
    }
    Ok(())
}

/// SerializedFMUstateSize: the length (bytes) of the state serialized, written to `*size`.
///
/// # Safety
/// `size` is NULL or points to a writable `usize`.
pub unsafe fn serialized_size(
    instance: &mut Instance,
    state: *mut c_void,
    size: *mut usize,
) -> CallResult {
    if state.is_null() || size.is_null() {
        return Err("FMUstate or size is NULL".into());
    }
    // SAFETY: `size` is not NULL, so by the caller's contract it points to a writable `usize`.
    unsafe { *size = instance.owned_state(state.cast())?.0.len() };
    Ok(())
}

/// SerializeFMUstate into `size` bytes at `bytes`.
///
/// # Safety
/// `bytes` is NULL or points to `size` writable bytes.
pub unsafe fn serialize(
    instance: &mut Instance,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> CallResult {
    if state.is_null() {
        return Err("FMUstate is NULL".into());
    }
    let saved = &instance.owned_state(state.cast())?.0;
    if size < saved.len() {
        return Err(format!("size {size} is less than the {} bytes needed", saved.len()).into());
    }
    // SAFETY: `bytes` points to `size` writable bytes (caller's contract) and `saved.len()` is
    // no more than `size` (checked above).
    let target = unsafe { output_slice(bytes, saved.len(), "serializedState") }?;
    target.copy_from_slice(saved);
    Ok(())
}

/// DeSerializeFMUstate: only a complete, checked state of this unit is kept.
///
/// # Safety
/// `bytes` is NULL or points to `size` readable bytes; `state` is NULL or points to a readable
/// and writable FMU state pointer.
pub unsafe fn deserialize(
    instance: &mut Instance,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> CallResult {
    if state.is_null() {
        return Err("FMUstate is NULL".into());
    }
    // SAFETY: the caller's contract on `bytes` and `size`.
    let bytes = unsafe { input_slice(bytes, size, "serializedState") }?;
    let saved = instance.check_serialized_state(bytes)?;
    // SAFETY: `state` is not NULL, so by the caller's contract it points to a readable and
    // writable FMU state pointer.
    unsafe { *state = instance.keep_state((*state).cast(), saved)?.cast() };
    Ok(())
}
