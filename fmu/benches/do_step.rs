//! Cost of the FMI layer for the closed loop of case A at T_c = 2 ms, in one process:
//! - the core's own `ClosedLoop::step`;
//! - `fmi2DoStep` linked statically from this crate, so it runs the very same machine code of
//!   the core: the difference is the FMI layer's overhead;
//! - `fmi2DoStep` of the built shared library, dlopened as a master loads it (its copy of the
//!   core is compiled separately, so it may differ by code placement);
//! - `fmi2DoStep` followed by `fmi2GetReal` of every Real output, as a master records them.
//!
//! Batches of the measurements are interleaved and the fastest batch of each counts, which
//! filters out the other work on a shared machine. Run `cargo run --release -p fmu-build`
//! first, then `cargo bench -p softfinger-fmu --bench do_step`.
// Unsafe code allowed: the library's C functions, linked and through dlopen.
#![allow(unsafe_code)]

use std::ffi::c_void;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

use libloading::Library;
use softfinger::{ClosedLoop, ContactLaw, Parameters};
use softfinger_fmu::abi;
use softfinger_fmu::declaration::{Causality, Kind};
use softfinger_fmu::ffi::*;
use softfinger_fmu::registry::unit_by_identifier;

/// Steps per timed batch and batches per measurement (the fastest batch counts).
const STEPS: usize = 10_000;
const BATCHES: usize = 31;
const PERIOD: f64 = 0.002;

fn library_path() -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target"));
    target.join("release").join("libsoftfinger_fmu.so")
}

/// Nanoseconds per call of each measurement: the fastest of `BATCHES` interleaved batches of
/// `STEPS` calls.
fn nanoseconds_per_call<const N: usize>(batches: &mut [&mut dyn FnMut(); N]) -> [f64; N] {
    let mut fastest = [f64::INFINITY; N];
    for _ in 0..BATCHES {
        for (batch, best) in batches.iter_mut().zip(&mut fastest) {
            let start = Instant::now();
            batch();
            *best = best.min(start.elapsed().as_nanos() as f64 / STEPS as f64);
        }
    }
    fastest
}

/// An initialized SoftFingerManipulation instance made by `instantiate`.
unsafe fn closed_loop_instance(
    instantiate: Instantiate,
    setup: Setup,
    enter: Simple,
    exit: Simple,
    guid: &std::ffi::CStr,
    callbacks: &fmi2CallbackFunctions,
) -> fmi2Component {
    // SAFETY: the library's own functions, called as FMI 2.0 prescribes, with C strings and
    // callbacks that outlive the instance.
    unsafe {
        let component = instantiate(
            c"bench".as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            callbacks,
            0,
            0,
        );
        assert!(!component.is_null());
        assert_eq!(setup(component, 0, 0.0, 0.0, 0, 0.0), FMI2_OK);
        assert_eq!(enter(component), FMI2_OK);
        assert_eq!(exit(component), FMI2_OK);
        component
    }
}

/// A batch of `STEPS` communication steps of `h = T_c`, optionally reading the outputs.
fn stepper<'a>(
    do_step: DoStep,
    get_real: Option<(GetReal, &'a [u32], &'a mut [f64])>,
    component: fmi2Component,
) -> impl FnMut() + 'a {
    let mut step_index = 0usize;
    let mut get_real = get_real;
    move || {
        for _ in 0..STEPS {
            let time = step_index as f64 * PERIOD;
            // SAFETY: an initialized instance, stepped from where it stands.
            unsafe {
                assert_eq!(do_step(black_box(component), time, PERIOD, 1), FMI2_OK);
                if let Some((get_real, outputs, values)) = &mut get_real {
                    let status = get_real(
                        component,
                        outputs.as_ptr(),
                        outputs.len(),
                        values.as_mut_ptr(),
                    );
                    assert_eq!(status, FMI2_OK);
                }
            }
            step_index += 1;
        }
    }
}

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Setup = unsafe extern "C" fn(
    fmi2Component,
    fmi2Boolean,
    fmi2Real,
    fmi2Real,
    fmi2Boolean,
    fmi2Real,
) -> fmi2Status;
type Simple = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
type GetReal = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2Real,
) -> fmi2Status;
type Free = unsafe extern "C" fn(fmi2Component);

fn main() {
    let parameters = Parameters::paper_case_a();
    let closed_loop =
        ClosedLoop::new(&parameters, ContactLaw::Unilateral).expect("case A is valid");
    let mut data = closed_loop.initial_data();
    let mut core = || {
        for _ in 0..STEPS {
            closed_loop.step(black_box(&mut data));
        }
    };

    let path = library_path();
    // SAFETY: the library is this workspace's FMU binary; the symbols have the FMI 2.0 types
    // (checked against the official headers in fmu-build's abi_types test).
    let library = unsafe { Library::new(&path) }.unwrap_or_else(|error| {
        panic!(
            "{}: {error}; run `cargo run --release -p fmu-build` first",
            path.display()
        )
    });
    let declaration = unit_by_identifier("SoftFingerManipulation")
        .expect("registered")
        .declaration();
    let guid = std::ffi::CString::new(declaration.guid.clone()).expect("GUID has no NUL");
    let outputs: Vec<u32> = declaration
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output && v.kind == Kind::Real)
        .map(|(index, _)| index as u32)
        .collect();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut::<c_void>(),
    };
    // SAFETY: symbols of an FMI 2.0 library with the header's types.
    let (instantiate, setup, enter, exit, do_step, get_real, free) = unsafe {
        (
            *library
                .get::<Instantiate>(b"fmi2Instantiate")
                .expect("symbol"),
            *library
                .get::<Setup>(b"fmi2SetupExperiment")
                .expect("symbol"),
            *library
                .get::<Simple>(b"fmi2EnterInitializationMode")
                .expect("symbol"),
            *library
                .get::<Simple>(b"fmi2ExitInitializationMode")
                .expect("symbol"),
            *library.get::<DoStep>(b"fmi2DoStep").expect("symbol"),
            *library.get::<GetReal>(b"fmi2GetReal").expect("symbol"),
            *library.get::<Free>(b"fmi2FreeInstance").expect("symbol"),
        )
    };
    let mut values = vec![0.0; outputs.len()];
    // SAFETY: FMI calls on instances made here, freed at the end.
    unsafe {
        let linked = closed_loop_instance(
            abi::fmi2Instantiate,
            abi::fmi2SetupExperiment,
            abi::fmi2EnterInitializationMode,
            abi::fmi2ExitInitializationMode,
            &guid,
            &callbacks,
        );
        let loaded = closed_loop_instance(instantiate, setup, enter, exit, &guid, &callbacks);
        let recorded = closed_loop_instance(instantiate, setup, enter, exit, &guid, &callbacks);
        let mut linked_steps = stepper(abi::fmi2DoStep, None, linked);
        let mut loaded_steps = stepper(do_step, None, loaded);
        let mut recorded_steps =
            stepper(do_step, Some((get_real, &outputs, &mut values)), recorded);
        let [core, linked_time, loaded_time, recorded_time] = nanoseconds_per_call(&mut [
            &mut core,
            &mut linked_steps,
            &mut loaded_steps,
            &mut recorded_steps,
        ]);
        abi::fmi2FreeInstance(linked);
        free(loaded);
        free(recorded);
        println!("| call (SoftFingerManipulation, case A, h = T_c = 2 ms) | ns per call |");
        println!("|---|---|");
        println!("| core `ClosedLoop::step` | {core:.1} |");
        println!("| `fmi2DoStep`, linked statically (same core code) | {linked_time:.1} |");
        println!(
            "| FMI layer overhead per step | {:.1} |",
            linked_time - core
        );
        println!("| `fmi2DoStep` of the dlopened .so | {loaded_time:.1} |");
        println!(
            "| `fmi2DoStep` + `fmi2GetReal` of all {} Real outputs, dlopened | {recorded_time:.1} |",
            outputs.len()
        );
    }
}
