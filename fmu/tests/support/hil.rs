//! Shared by the SoftFingerHandHIL tests: the `softfinger-hand-emulator` binary as a child
//! process (built into this profile's target directory when missing), and units driven through
//! the library's own C ABI, with their log lines captured.
// Unsafe code allowed: drives the HIL unit through the library's exported C functions.
#![allow(unsafe_code)]
#![allow(dead_code)] // Each test file uses its own part of this module.

use std::ffi::{c_char, c_void, CStr, CString};
use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{self, Receiver};
use std::sync::Mutex;
use std::time::Duration;

use softfinger_fmu::abi::*;
use softfinger_fmu::declaration::{Declaration, Kind};
use softfinger_fmu::ffi::*;
use softfinger_fmu::registry::unit_by_identifier;

/// Longest wait for a line of the emulator.
pub const LINE_TIMEOUT: Duration = Duration::from_secs(20);

/// The emulator binary of this profile (target/<profile>/softfinger-hand-emulator), built with
/// cargo when missing (a test of one package does not build another package's binaries).
pub fn emulator_binary() -> PathBuf {
    static BUILT: Mutex<()> = Mutex::new(());
    let _guard = BUILT.lock().unwrap_or_else(|p| p.into_inner());
    let test = std::env::current_exe().expect("the test binary's path");
    // target/<profile>/deps/<test> -> target/<profile>
    let profile_directory = test
        .parent()
        .and_then(|deps| deps.parent())
        .expect("the test runs from target/<profile>/deps")
        .to_path_buf();
    let binary = profile_directory.join("softfinger-hand-emulator");
    if !binary.is_file() {
        let target = profile_directory.parent().expect("the target directory");
        let mut command = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
        command
            .args([
                "build",
                "-p",
                "softfinger-hil",
                "--bin",
                "softfinger-hand-emulator",
            ])
            .arg("--manifest-path")
            .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/../Cargo.toml"))
            .env("CARGO_TARGET_DIR", target);
        if profile_directory
            .file_name()
            .is_some_and(|name| name == "release")
        {
            command.arg("--release");
        }
        let status = command.status().expect("cargo runs");
        assert!(status.success(), "building the emulator failed: {status}");
    }
    binary
}

/// The emulator as a child process, its stdout lines read in a thread.
pub struct Emulator {
    child: Child,
    lines: Receiver<String>,
    /// Every line read so far after the first.
    pub seen: Vec<String>,
    /// The device string for the unit: `serial:/dev/pts/N` or `udp:HOST:PORT`.
    pub device: String,
}

impl Emulator {
    /// Starts the emulator with `arguments` (add `--udp 127.0.0.1:0` or `--pty`).
    pub fn start(arguments: &[&str]) -> Emulator {
        let mut child = Command::new(emulator_binary())
            .args(arguments)
            .args(["--run-for", "120"])
            .stdout(Stdio::piped())
            .spawn()
            .expect("the emulator starts");
        let stdout = child.stdout.take().expect("piped stdout");
        let (sender, lines) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if sender.send(line).is_err() {
                    break;
                }
            }
        });
        let first = lines
            .recv_timeout(LINE_TIMEOUT)
            .expect("the emulator names its link");
        let device = match first.split_once(' ') {
            Some(("pty", path)) => format!("serial:{path}"),
            Some(("udp", address)) => format!("udp:{address}"),
            _ => panic!("unexpected first line {first:?}"),
        };
        Emulator {
            child,
            lines,
            seen: Vec::new(),
            device,
        }
    }

    /// The first line (seen or coming within [`LINE_TIMEOUT`]) that starts with `prefix`.
    pub fn line(&mut self, prefix: &str) -> String {
        if let Some(line) = self.seen.iter().find(|line| line.starts_with(prefix)) {
            return line.clone();
        }
        loop {
            let line = self
                .lines
                .recv_timeout(LINE_TIMEOUT)
                .unwrap_or_else(|_| panic!("no line {prefix:?}; seen {:?}", self.seen));
            self.seen.push(line.clone());
            if line.starts_with(prefix) {
                return line;
            }
        }
    }

    /// Every line that arrives within `duration`, added to [`Emulator::seen`]; then the lines
    /// seen so far that start with `prefix`.
    pub fn lines_within(&mut self, duration: Duration, prefix: &str) -> Vec<String> {
        let deadline = std::time::Instant::now() + duration;
        while let Some(left) = deadline.checked_duration_since(std::time::Instant::now()) {
            match self.lines.recv_timeout(left) {
                Ok(line) => self.seen.push(line),
                Err(_) => break,
            }
        }
        self.seen
            .iter()
            .filter(|line| line.starts_with(prefix))
            .cloned()
            .collect()
    }

    /// The number after `key=` in the first line starting with `prefix`.
    pub fn field(&mut self, prefix: &str, key: &str) -> u64 {
        let line = self.line(prefix);
        line.split_whitespace()
            .find_map(|word| word.strip_prefix(&format!("{key}=")))
            .and_then(|value| value.parse().ok())
            .unwrap_or_else(|| panic!("no {key}= in {line:?}"))
    }
}

impl Drop for Emulator {
    fn drop(&mut self) {
        // This test's own child, by its handle.
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Log lines of every instance: (instance name, status, text).
static LOG: Mutex<Vec<(String, fmi2Status, String)>> = Mutex::new(Vec::new());

/// The FMI logger. The C type is variadic; the library always calls it with the format "%s"
/// and one string, which the x86-64 System V convention passes in the sixth integer register,
/// exactly as for this non-variadic function.
unsafe extern "C" fn record_log(
    _environment: *mut c_void,
    instance: fmi2String,
    status: fmi2Status,
    _category: fmi2String,
    _format: fmi2String,
    text: *const c_char,
) {
    // SAFETY: the library passes its instance name and the message as C strings.
    let (name, text) = unsafe { (CStr::from_ptr(instance), CStr::from_ptr(text)) };
    let (name, text) = (
        name.to_string_lossy().into_owned(),
        text.to_string_lossy().into_owned(),
    );
    LOG.lock()
        .unwrap_or_else(|p| p.into_inner())
        .push((name, status, text));
}

/// The log lines of instance `name`.
pub fn logged(name: &str) -> Vec<String> {
    LOG.lock()
        .unwrap_or_else(|p| p.into_inner())
        .iter()
        .filter(|(instance, _, _)| instance == name)
        .map(|(_, _, text)| text.clone())
        .collect()
}

fn callbacks() -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        *mut c_void,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );
    // SAFETY: see `record_log`; a C function pointer and an Option of one have the same
    // representation.
    let logger = unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(record_log) };
    fmi2CallbackFunctions {
        logger,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

/// The shipped calibration's directory as the FMU's resource location.
pub const RESOURCES: &str = concat!("file://", env!("CARGO_MANIFEST_DIR"), "/../hil/calibration");

/// One instance of a unit of this library, driven through its C ABI.
pub struct Unit {
    pub component: fmi2Component,
    pub declaration: &'static Declaration,
    pub name: String,
    freed: bool,
}

impl Unit {
    pub fn instantiate(identifier: &str, name: &str) -> Option<Unit> {
        let declaration = unit_by_identifier(identifier)
            .expect("registered")
            .declaration();
        let guid = CString::new(declaration.guid.clone()).unwrap();
        let instance_name = CString::new(name).unwrap();
        let resources = CString::new(RESOURCES).unwrap();
        // SAFETY: valid C strings and callbacks.
        let component = unsafe {
            fmi2Instantiate(
                instance_name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                resources.as_ptr(),
                &callbacks(),
                0,
                0,
            )
        };
        (!component.is_null()).then(|| Unit {
            component,
            declaration,
            name: name.to_owned(),
            freed: false,
        })
    }

    pub fn reference(&self, name: &str) -> u32 {
        self.declaration
            .variables
            .iter()
            .position(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}")) as u32
    }

    /// Sets a Real, Integer or Boolean value by name, as its declared type.
    pub fn set(&mut self, name: &str, value: f64) -> fmi2Status {
        let reference = self.reference(name);
        // SAFETY: one value reference and one value.
        unsafe {
            match self.declaration.variables[reference as usize].kind {
                Kind::Real => fmi2SetReal(self.component, &reference, 1, &value),
                Kind::Integer => fmi2SetInteger(self.component, &reference, 1, &(value as i32)),
                Kind::Boolean => {
                    fmi2SetBoolean(self.component, &reference, 1, &i32::from(value != 0.0))
                }
                Kind::String => panic!("{name} is a String"),
            }
        }
    }

    pub fn set_text(&mut self, name: &str, text: &str) -> fmi2Status {
        let reference = self.reference(name);
        let text = CString::new(text).unwrap();
        let pointer = text.as_ptr();
        // SAFETY: one value reference and one C string.
        unsafe { fmi2SetString(self.component, &reference, 1, &pointer) }
    }

    /// Gets a value by name as f64 (Integer and Boolean converted); panics on an error status.
    pub fn get(&mut self, name: &str) -> f64 {
        let reference = self.reference(name);
        // SAFETY: one value reference and one value.
        unsafe {
            match self.declaration.variables[reference as usize].kind {
                Kind::Real => {
                    let mut value = 0.0;
                    assert_eq!(
                        fmi2GetReal(self.component, &reference, 1, &mut value),
                        FMI2_OK
                    );
                    value
                }
                Kind::Integer => {
                    let mut value = 0;
                    assert_eq!(
                        fmi2GetInteger(self.component, &reference, 1, &mut value),
                        FMI2_OK
                    );
                    value.into()
                }
                Kind::Boolean => {
                    let mut value = 0;
                    assert_eq!(
                        fmi2GetBoolean(self.component, &reference, 1, &mut value),
                        FMI2_OK
                    );
                    f64::from(value)
                }
                Kind::String => panic!("{name} is a String"),
            }
        }
    }

    /// Setup, enter and exit initialization mode; the status of the exit.
    pub fn initialize(&mut self) -> fmi2Status {
        // SAFETY: a live component.
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(self.component, 0, 0.0, 0.0, 0, 0.0),
                FMI2_OK
            );
            assert_eq!(fmi2EnterInitializationMode(self.component), FMI2_OK);
            fmi2ExitInitializationMode(self.component)
        }
    }

    pub fn step(&mut self, time: f64, step: f64) -> fmi2Status {
        // SAFETY: a live component.
        unsafe { fmi2DoStep(self.component, time, step, 1) }
    }

    pub fn terminated(&mut self) -> bool {
        let mut value = 0;
        // SAFETY: a live component and one value.
        let status = unsafe { fmi2GetBooleanStatus(self.component, FMI2_TERMINATED, &mut value) };
        assert_eq!(status, FMI2_OK);
        value != 0
    }

    pub fn terminate(&mut self) -> fmi2Status {
        // SAFETY: a live component.
        unsafe { fmi2Terminate(self.component) }
    }

    pub fn reset(&mut self) -> fmi2Status {
        // SAFETY: a live component.
        unsafe { fmi2Reset(self.component) }
    }

    pub fn free(mut self) {
        self.freed = true;
        // SAFETY: a live component, freed once.
        unsafe { fmi2FreeInstance(self.component) };
    }

    pub fn log(&self) -> Vec<String> {
        logged(&self.name)
    }
}

impl Drop for Unit {
    fn drop(&mut self) {
        if !self.freed {
            // SAFETY: a live component, freed once.
            unsafe { fmi2FreeInstance(self.component) };
        }
    }
}

/// A HIL unit on `device` with the experiment's hand (case E: K = 2500 / 2300 N/m, grasp
/// +-4 N), not real time, with a long watchdog for a loaded test machine.
pub fn hil_unit(name: &str, device: &str) -> Unit {
    let mut unit = Unit::instantiate("SoftFingerHandHIL", name).expect("instantiates");
    assert_eq!(unit.set_text("device", device), FMI2_OK);
    set_case_e(&mut unit);
    assert_eq!(unit.set("realtime", 0.0), FMI2_OK);
    assert_eq!(unit.set("watchdog_periods", 500.0), FMI2_OK);
    unit
}

/// The experiment's hand parameters (examples/scenarios/case-e.toml).
pub fn set_case_e(unit: &mut Unit) {
    for (name, value) in [
        ("K[1]", 2500.0),
        ("K[2]", 2300.0),
        ("d0[1]", 4.0 / 2500.0),
        ("d0[2]", -4.0 / 2300.0),
    ] {
        assert_eq!(unit.set(name, value), FMI2_OK, "{name}");
    }
}
