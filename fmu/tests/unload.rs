//! The built shared library loaded, used and unloaded many times in one process, as fmpy does
//! for every simulation: nothing it allocated stays behind (issue 15). Each cycle dlopens
//! `libsoftfinger_fmu.so`, runs a paper unit and a unit of a hand file (instantiate,
//! initialize, steps, an FMU state kept over fmi2FreeInstance), and dlcloses it.
// Unsafe code allowed: dlopen of the built library and calls through its C symbols.
#![allow(unsafe_code)]

use std::ffi::{c_char, CString};
use std::path::PathBuf;
use std::process::Command;

use libc::RTLD_NOLOAD;
use libloading::os::unix::{Library, RTLD_LAZY, RTLD_LOCAL};
use softfinger_fmu::ffi::*;
use softfinger_fmu::registry::unit_by_identifier;
use softfinger_fmu::units::general::{hand_units, HAND_FILE};

/// Cycles of the resident-memory test, and the first ones left out (allocator warm-up).
const CYCLES: usize = 1000;
const WARM_UP: usize = 100;
/// Most resident memory one cycle may add on average (bytes): the 60 kB per load measured
/// before the library freed its declarations is 60 times this.
const GROWTH_PER_CYCLE: usize = 1024;
/// Cycles run under valgrind.
const VALGRIND_CYCLES: &str = "5";
/// Set to the number of cycles in the process that valgrind runs.
const CHILD: &str = "SOFTFINGER_UNLOAD_CYCLES";

/// The library built with this test: cargo builds the package's cdylib beside the test
/// binary, in target/<profile>/deps.
fn library_path() -> PathBuf {
    std::env::current_exe()
        .expect("the test binary's path")
        .with_file_name("libsoftfinger_fmu.so")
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
type Setup =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status;
type Simple = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;
type GetState = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
type Free = unsafe extern "C" fn(fmi2Component);

/// What one cycle instantiates: GUID and resource URI of each unit.
struct Cycle {
    units: Vec<(CString, Option<CString>)>,
    library: PathBuf,
}

impl Cycle {
    fn new() -> Cycle {
        let text = std::fs::read_to_string(format!(
            "{}/../examples/hands/kim-two-finger.toml",
            env!("CARGO_MANIFEST_DIR")
        ))
        .expect("the shipped hand file");
        let resources =
            std::env::temp_dir().join(format!("softfinger-unload-{}", std::process::id()));
        std::fs::create_dir_all(&resources).expect("a temporary directory");
        std::fs::write(resources.join(HAND_FILE), &text).expect("the hand file is written");
        let hand = hand_units(&text, "kim-two-finger.toml").expect("valid")[0].declaration();
        let paper = unit_by_identifier("SoftFingerManipulation").expect("registered");
        let guid = |text: &str| CString::new(text).expect("no NUL");
        let uri = CString::new(format!("file://{}", resources.display())).expect("no NUL");
        Cycle {
            units: vec![
                (guid(&paper.declaration().guid), None),
                (guid(&hand.guid), Some(uri)),
            ],
            library: library_path(),
        }
    }

    /// Loads, uses and unloads the library once.
    fn run(&self) {
        // SAFETY: the library is this crate's cdylib; every symbol has the type of the FMI
        // 2.0 header, and every pointer passed is valid for the call.
        unsafe {
            let library = Library::open(Some(&self.library), RTLD_LAZY | RTLD_LOCAL)
                .unwrap_or_else(|error| panic!("{}: {error}", self.library.display()));
            {
                let instantiate = library
                    .get::<Instantiate>(b"fmi2Instantiate")
                    .expect("symbol");
                let setup = library
                    .get::<Setup>(b"fmi2SetupExperiment")
                    .expect("symbol");
                let enter = library
                    .get::<Simple>(b"fmi2EnterInitializationMode")
                    .expect("symbol");
                let exit = library
                    .get::<Simple>(b"fmi2ExitInitializationMode")
                    .expect("symbol");
                let step = library.get::<DoStep>(b"fmi2DoStep").expect("symbol");
                let get_state = library.get::<GetState>(b"fmi2GetFMUstate").expect("symbol");
                let free = library.get::<Free>(b"fmi2FreeInstance").expect("symbol");
                let callbacks = fmi2CallbackFunctions {
                    logger: None,
                    allocate_memory: None,
                    free_memory: None,
                    step_finished: None,
                    component_environment: std::ptr::null_mut(),
                };
                for (guid, resources) in &self.units {
                    let resources: *const c_char = resources
                        .as_ref()
                        .map_or(std::ptr::null(), |uri| uri.as_ptr());
                    let component = instantiate(
                        c"unload".as_ptr(),
                        FMI2_CO_SIMULATION,
                        guid.as_ptr(),
                        resources,
                        &callbacks,
                        0,
                        0,
                    );
                    assert!(!component.is_null());
                    assert_eq!(setup(component, 0, 0.0, 0.0, 0, 0.0), FMI2_OK);
                    assert_eq!(enter(component), FMI2_OK);
                    assert_eq!(exit(component), FMI2_OK);
                    for k in 0..5 {
                        assert_eq!(step(component, k as f64 * 0.002, 0.002, 1), FMI2_OK);
                    }
                    // Not freed by the master: fmi2FreeInstance frees it.
                    let mut state: fmi2FMUstate = std::ptr::null_mut();
                    assert_eq!(get_state(component, &mut state), FMI2_OK);
                    free(component);
                }
            }
            library.close().expect("dlclose");
            // The cycle tests an unload only if the loader really unloaded the library.
            let still_loaded =
                Library::open(Some(&self.library), RTLD_LAZY | RTLD_LOCAL | RTLD_NOLOAD);
            assert!(still_loaded.is_err(), "dlclose left the library loaded");
        }
    }
}

/// Resident memory of this process (bytes).
fn resident_bytes() -> usize {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("Linux /proc");
    let pages: usize = statm
        .split_whitespace()
        .nth(1)
        .and_then(|field| field.parse().ok())
        .expect("statm's second field");
    // SAFETY: sysconf has no preconditions.
    pages * unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as usize
}

#[test]
fn a_thousand_loads_and_unloads_keep_resident_memory_flat() {
    let cycle = Cycle::new();
    for _ in 0..WARM_UP {
        cycle.run();
    }
    let before = resident_bytes();
    for _ in WARM_UP..CYCLES {
        cycle.run();
    }
    let growth = resident_bytes().saturating_sub(before);
    println!(
        "resident memory after {WARM_UP} cycles {before} B, {} cycles later +{growth} B \
         ({} B per cycle)",
        CYCLES - WARM_UP,
        growth / (CYCLES - WARM_UP)
    );
    assert!(
        growth <= GROWTH_PER_CYCLE * (CYCLES - WARM_UP),
        "resident memory grew by {growth} B over {} cycles",
        CYCLES - WARM_UP
    );
}

#[test]
fn valgrind_finds_nothing_definitely_lost_over_reloads() {
    if let Ok(cycles) = std::env::var(CHILD) {
        let cycle = Cycle::new();
        for _ in 0..cycles.parse().expect("a count") {
            cycle.run();
        }
        return;
    }
    let output = Command::new("valgrind")
        .args([
            "--leak-check=full",
            "--errors-for-leak-kinds=definite",
            "--error-exitcode=99",
        ])
        .arg(std::env::current_exe().expect("the test binary"))
        .args([
            "--exact",
            "valgrind_finds_nothing_definitely_lost_over_reloads",
            "--nocapture",
            "--test-threads=1",
        ])
        .env(CHILD, VALGRIND_CYCLES)
        .output()
        .expect("valgrind runs (scripts/install-system-deps installs it)");
    let report = String::from_utf8_lossy(&output.stderr);
    let summary: Vec<&str> = report
        .lines()
        .filter(|line| {
            line.contains("lost:") || line.contains("ERROR SUMMARY") || line.contains("no leaks")
        })
        .collect();
    println!(
        "valgrind over {VALGRIND_CYCLES} reloads:\n{}",
        summary.join("\n")
    );
    assert!(
        output.status.success(),
        "valgrind reports errors or definite leaks:\n{report}"
    );
    assert!(
        report.contains("definitely lost: 0 bytes") || report.contains("no leaks are possible"),
        "{report}"
    );
}
