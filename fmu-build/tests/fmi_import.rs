//! The built FMUs loaded through an independent importer, the `fmi` crate (FMI 2.0 import,
//! and FMI 3.0 import of the FMI 3.0 units, bindings generated from the official headers). The
//! first test to need them builds the FMUs as `cargo run --release -p fmu-build` does (an
//! up-to-date build takes a second), into `<target>/fmu`.
// Unsafe code allowed: calls through the fmi crate's raw bindings.
#![allow(unsafe_code)]

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Mutex;

use fmi::fmi2::binding;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation as _, Common as Fmi3Common, Fmi3Model as _, GetSet as _};
use fmi::traits::{FmiImport, FmiStatus};

mod support;
use support::{bits, fmu_directory};

/// Log lines of every instance: (instance name, message), captured through the `log` crate,
/// where the `fmi` crate's C logger forwards the FMU's messages.
static LOG: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        if let Ok(mut lines) = LOG.lock() {
            lines.push((record.target().to_owned(), record.args().to_string()));
        }
    }
    fn flush(&self) {}
}

fn capture_log() {
    static CAPTURE: Capture = Capture;
    // Several tests call this; only the first installs the logger.
    let _ = log::set_logger(&CAPTURE);
    log::set_max_level(log::LevelFilter::Trace);
}

fn logged(instance_name: &str) -> Vec<String> {
    LOG.lock()
        .map(|lines| {
            lines
                .iter()
                .filter(|(name, _)| name == instance_name)
                .map(|(_, text)| text.clone())
                .collect()
        })
        .unwrap_or_default()
}

const UNITS: [&str; 4] = [
    "SoftFingerManipulation",
    "SoftFingerHand",
    "SoftFingerController",
    "TrapezoidalTrajectory",
];

fn import(model_identifier: &str) -> Fmi2Import {
    capture_log();
    let path: PathBuf = fmu_directory().join(format!("{model_identifier}.fmu"));
    fmi::import::from_path(&path).expect("the fmi crate imports the FMU")
}

/// Value references by variable name, from the FMU's own modelDescription.xml.
fn references(import: &Fmi2Import) -> HashMap<String, u32> {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .map(|v| (v.name.clone(), v.value_reference))
        .collect()
}

fn real_outputs(import: &Fmi2Import) -> Vec<u32> {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .filter(|v| {
            matches!(v.causality, fmi::fmi2::schema::Causality::Output)
                && matches!(
                    v.elem,
                    fmi::fmi2::schema::ScalarVariableElement::Real { .. }
                )
        })
        .map(|v| v.value_reference)
        .collect()
}

fn initialized(import: &Fmi2Import, name: &str) -> InstanceCS {
    let mut instance = import
        .instantiate_cs(name, false, true)
        .expect("instantiate");
    instance.setup_experiment(None, 0.0, None).expect("setup");
    instance.enter_initialization_mode().expect("enter init");
    instance.exit_initialization_mode().expect("exit init");
    instance
}

/// Steps `count` times by `step` from `start` and returns every real output after each step.
fn run(
    instance: &mut InstanceCS,
    outputs: &[u32],
    start: f64,
    step: f64,
    count: usize,
) -> Vec<f64> {
    let mut values = vec![0.0; outputs.len()];
    let mut trace = Vec::with_capacity(count * outputs.len());
    for k in 0..count {
        instance
            .do_step(start + k as f64 * step, step, true)
            .expect("do step");
        instance
            .get_real(outputs, &mut values)
            .expect("get outputs");
        trace.extend_from_slice(&values);
    }
    trace
}

#[test]
fn full_call_sequence_for_every_unit() {
    for identifier in UNITS {
        let import = import(identifier);
        let outputs = real_outputs(&import);
        assert!(!outputs.is_empty(), "{identifier} has real outputs");
        let mut instance = import
            .instantiate_cs(&format!("{identifier}-sequence"), false, false)
            .expect("instantiate");
        assert_eq!(instance.get_version(), "2.0");
        assert_eq!(instance.get_types_platform(), "default");
        instance
            .set_debug_logging(true, &["logCalls"])
            .expect("debug logging");
        instance
            .setup_experiment(Some(1e-6), 0.0, Some(0.1))
            .expect("setup");
        instance.enter_initialization_mode().expect("enter init");
        let mut initial = vec![f64::NAN; outputs.len()];
        instance
            .get_real(&outputs, &mut initial)
            .expect("initial outputs");
        assert!(
            initial.iter().all(|v| v.is_finite()),
            "{identifier}: {initial:?}"
        );
        instance.exit_initialization_mode().expect("exit init");
        let trace = run(&mut instance, &outputs, 0.0, 0.002, 50);
        assert!(trace.iter().all(|v| v.is_finite()));
        // The stop time is 0.1 s: one more step passes it.
        assert!(instance.do_step(0.1, 0.002, true).is_err());
        assert!(logged(&format!("{identifier}-sequence"))
            .iter()
            .any(|line| line.contains("passes the stop time")));
        instance.reset().expect("reset after the error");
        instance
            .setup_experiment(None, 0.0, None)
            .expect("setup after reset");
        instance.enter_initialization_mode().expect("enter init");
        instance.exit_initialization_mode().expect("exit init");
        instance.do_step(0.0, 0.002, true).expect("step");
        instance.terminate().expect("terminate");
    }
}

#[test]
fn closed_loop_follows_the_move_and_keeps_contact() {
    let import = import("SoftFingerManipulation");
    let vr = references(&import);
    let mut instance = initialized(&import, "case-a");
    let trace = run(&mut instance, &[vr["x_o"]], 0.0, 0.002, 800);
    let final_position = trace[trace.len() - 1];
    assert!(
        (final_position - 0.032).abs() < 2e-4,
        "x_o(1.6) = {final_position}"
    );
    let mut contact = [0; 2];
    instance
        .get_boolean(&[vr["contact[1]"], vr["contact[2]"]], &mut contact)
        .expect("contact");
    assert_eq!(contact, [1, 1]);
}

#[test]
fn wrong_state_calls_are_refused_and_logged() {
    let import = import("SoftFingerHand");
    let vr = references(&import);
    let mut instance = import
        .instantiate_cs("wrong-state", false, false)
        .expect("instantiate");
    assert!(instance.do_step(0.0, 0.002, true).is_err());
    assert!(logged("wrong-state")
        .iter()
        .any(|line| line == "fmi2DoStep: illegal call in state Instantiated"));
    // After an error only reset, restoring a state and freeing are accepted.
    assert!(instance.setup_experiment(None, 0.0, None).is_err());
    instance.reset().expect("reset");
    instance.setup_experiment(None, 0.0, None).expect("setup");
    let mut value = [0.0];
    assert!(instance.get_real(&[vr["x_o"]], &mut value).is_err());
    instance.reset().expect("reset");
    instance.setup_experiment(None, 0.0, None).expect("setup");
    instance.enter_initialization_mode().expect("enter");
    instance.exit_initialization_mode().expect("exit");
    // A fixed parameter cannot change after initialization.
    assert!(instance.set_real(&[vr["K[1]"]], &[400.0]).is_err());
    assert!(logged("wrong-state")
        .iter()
        .any(|line| line.contains("K[1] is a fixed parameter")));
    instance.reset().expect("reset");
    instance.setup_experiment(None, 0.0, None).expect("setup");
    instance.enter_initialization_mode().expect("enter");
    instance.exit_initialization_mode().expect("exit");
    // A step must continue the last one.
    assert!(instance.do_step(0.5, 0.002, true).is_err());
    assert!(logged("wrong-state")
        .iter()
        .any(|line| line.contains("does not continue the last step")));
    instance.reset().expect("reset");
    instance.setup_experiment(None, 0.0, None).expect("setup");
    instance.enter_initialization_mode().expect("enter");
    instance.exit_initialization_mode().expect("exit");
    assert!(instance.do_step(0.0, 0.0, true).is_err());
    assert!(instance.do_step(0.0, -0.001, true).is_err());
}

#[test]
fn wrong_guid_and_wrong_fmu_type_give_null() {
    let controller = import("SoftFingerController");
    let hand = import("SoftFingerHand");
    let binding = hand.binding("SoftFingerHand").expect("binding");
    let callbacks = fmi::fmi2::CallbackFunctions::default();
    let resources = std::ffi::CString::new(hand.canonical_resource_path_string()).expect("uri");
    let name = c"foreign";
    let wrong = c"{00000000-0000-0000-0000-000000000000}";
    let guid = std::ffi::CString::new(hand.model_description().guid.clone()).expect("guid");
    // SAFETY: all pointers are valid C strings and a callbacks struct for the call's duration.
    unsafe {
        let component = binding.fmi2Instantiate(
            name.as_ptr(),
            binding::fmi2Type_fmi2CoSimulation,
            wrong.as_ptr(),
            resources.as_ptr(),
            &callbacks as *const _ as _,
            0,
            0,
        );
        assert!(component.is_null());
        // The hand holds Model Exchange as well; the controller is Co-Simulation only.
        let component = binding.fmi2Instantiate(
            name.as_ptr(),
            binding::fmi2Type_fmi2ModelExchange,
            guid.as_ptr(),
            resources.as_ptr(),
            &callbacks as *const _ as _,
            0,
            0,
        );
        assert!(!component.is_null());
        binding.fmi2FreeInstance(component);
        let controller_binding = controller.binding("SoftFingerController").expect("binding");
        let controller_guid =
            std::ffi::CString::new(controller.model_description().guid.clone()).expect("guid");
        let component = controller_binding.fmi2Instantiate(
            name.as_ptr(),
            binding::fmi2Type_fmi2ModelExchange,
            controller_guid.as_ptr(),
            resources.as_ptr(),
            &callbacks as *const _ as _,
            0,
            0,
        );
        assert!(component.is_null());
        let component = binding.fmi2Instantiate(
            name.as_ptr(),
            binding::fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            resources.as_ptr(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(component.is_null());
        // NULL instances are answered, not dereferenced.
        assert_eq!(
            binding.fmi2DoStep(std::ptr::null_mut(), 0.0, 0.002, 1),
            binding::fmi2Status_fmi2Error
        );
        binding.fmi2FreeInstance(std::ptr::null_mut());
    }
    let lines = logged("foreign");
    assert!(
        lines.iter().any(|l| l.contains("matches no unit")),
        "{lines:?}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.contains("SoftFingerController provides no Model Exchange")),
        "{lines:?}"
    );
}

#[test]
fn nan_input_and_invalid_parameter_are_errors_naming_the_variable() {
    let import = import("SoftFingerHand");
    let vr = references(&import);
    let mut instance = initialized(&import, "nan-input");
    assert!(instance.set_real(&[vr["tau[2]"]], &[f64::NAN]).is_err());
    assert!(logged("nan-input")
        .iter()
        .any(|line| line == "fmi2SetReal: tau[2] = NaN: the value must be finite"));
    assert!(instance.do_step(0.0, 0.002, true).is_err());

    let mut instance = import
        .instantiate_cs("bad-parameter", false, false)
        .expect("instantiate");
    instance.setup_experiment(None, 0.0, None).expect("setup");
    instance.set_real(&[vr["m_o"]], &[-2.2]).expect("set m_o");
    instance
        .set_real(&[vr["K[1]"]], &[f64::INFINITY])
        .unwrap_err();
    instance.reset().expect("reset");
    instance.setup_experiment(None, 0.0, None).expect("setup");
    instance.set_real(&[vr["m_o"]], &[-2.2]).expect("set m_o");
    instance.enter_initialization_mode().expect("enter");
    assert!(instance.exit_initialization_mode().is_err());
    assert!(logged("bad-parameter")
        .iter()
        .any(|line| line
            == "fmi2ExitInitializationMode: invalid parameters: m_o = -2.2: must be > 0 kg"));
}

#[test]
fn gamma_mode_outside_its_range_is_the_cores_error() {
    let import = import("SoftFingerController");
    let vr = references(&import);
    let mut instance = import
        .instantiate_cs("bad-mode", false, false)
        .expect("instantiate");
    instance.setup_experiment(None, 0.0, None).expect("setup");
    instance
        .set_integer(&[vr["gamma_mode"]], &[7])
        .expect("set");
    instance.enter_initialization_mode().expect("enter");
    assert!(instance.exit_initialization_mode().is_err());
    assert!(logged("bad-mode")
        .iter()
        .any(|line| line.contains("gamma_mode = 7")));
}

#[test]
fn parallel_instances_are_bit_identical_to_serial_runs() {
    let import = import("SoftFingerManipulation");
    let vr = references(&import);
    let outputs = real_outputs(&import);
    let run_mode = |name: &str, mode: i32| {
        let mut instance = import
            .instantiate_cs(name, false, false)
            .expect("instantiate");
        instance.setup_experiment(None, 0.0, None).expect("setup");
        instance
            .set_integer(&[vr["gamma_mode"]], &[mode])
            .expect("mode");
        instance.enter_initialization_mode().expect("enter");
        instance.exit_initialization_mode().expect("exit");
        bits(&run(&mut instance, &outputs, 0.0, 0.002, 150))
    };
    let serial = [run_mode("serial-0", 0), run_mode("serial-1", 1)];
    let parallel = std::thread::scope(|scope| {
        let first = scope.spawn(|| run_mode("parallel-0", 0));
        let second = scope.spawn(|| run_mode("parallel-1", 1));
        [
            first.join().expect("thread 0"),
            second.join().expect("thread 1"),
        ]
    });
    assert_eq!(serial, parallel);
    assert_ne!(serial[0], serial[1]);
}

#[test]
fn fmu_state_round_trip_continues_bit_identically() {
    for identifier in [
        "SoftFingerManipulation",
        "SoftFingerController",
        "SoftFingerHand",
    ] {
        let import = import(identifier);
        let outputs = real_outputs(&import);
        let mut instance = initialized(&import, &format!("{identifier}-state"));
        run(&mut instance, &outputs, 0.0, 0.0013, 77);
        let time = 77.0 * 0.0013;
        let saved = instance.get_fmu_state().expect("get state");
        let bytes = instance.serialize_fmu_state(&saved).expect("serialize");
        let reference = bits(&run(&mut instance, &outputs, time, 0.0013, 60));

        instance.set_fmu_state(&saved).ok().expect("set state");
        assert_eq!(
            bits(&run(&mut instance, &outputs, time, 0.0013, 60)),
            reference
        );

        let restored = instance.deserialize_fmu_state(&bytes).expect("deserialize");
        instance.set_fmu_state(&restored).ok().expect("set state");
        assert_eq!(
            bits(&run(&mut instance, &outputs, time, 0.0013, 60)),
            reference
        );

        // A fresh instance continues from the deserialized state as well.
        let mut other = import
            .instantiate_cs(&format!("{identifier}-other"), false, false)
            .expect("instantiate");
        let restored = other.deserialize_fmu_state(&bytes).expect("deserialize");
        other.set_fmu_state(&restored).ok().expect("set state");
        assert_eq!(
            bits(&run(&mut other, &outputs, time, 0.0013, 60)),
            reference
        );

        // Truncated and foreign blobs are refused.
        assert!(instance
            .deserialize_fmu_state(&bytes[..bytes.len() - 1])
            .is_err());
        let mut longer = bytes.clone();
        longer.push(0);
        instance.reset().expect("reset");
        assert!(instance.deserialize_fmu_state(&longer).is_err());
    }
    let hand = import("SoftFingerHand");
    let mut instance = initialized(&hand, "hand-state");
    let saved = instance.get_fmu_state().expect("get state");
    let hand_bytes = instance.serialize_fmu_state(&saved).expect("serialize");
    let controller = import("SoftFingerController");
    let mut instance = initialized(&controller, "foreign-state");
    assert!(instance.deserialize_fmu_state(&hand_bytes).is_err());
    assert!(logged("foreign-state")
        .iter()
        .any(|line| line.contains("belongs to GUID")));
}

#[test]
fn reset_then_rerun_is_identical() {
    for identifier in UNITS {
        let import = import(identifier);
        let outputs = real_outputs(&import);
        let mut instance = initialized(&import, &format!("{identifier}-reset"));
        let first = bits(&run(&mut instance, &outputs, 0.0, 0.002, 100));
        instance.reset().expect("reset");
        instance.setup_experiment(None, 0.0, None).expect("setup");
        instance.enter_initialization_mode().expect("enter");
        instance.exit_initialization_mode().expect("exit");
        assert_eq!(bits(&run(&mut instance, &outputs, 0.0, 0.002, 100)), first);
    }
}

#[test]
fn closed_loop_output_at_a_sample_does_not_depend_on_the_communication_step() {
    let import = import("SoftFingerManipulation");
    let outputs = real_outputs(&import);
    let at_tenth_of_a_second = |step: f64, count: usize| {
        let mut instance = initialized(&import, "communication-step");
        let trace = run(&mut instance, &outputs, 0.0, step, count);
        bits(&trace[trace.len() - outputs.len()..])
    };
    let reference = at_tenth_of_a_second(0.002, 50);
    assert_eq!(at_tenth_of_a_second(0.001, 100), reference);
    assert_eq!(at_tenth_of_a_second(0.010, 10), reference);
}

#[test]
fn controller_follows_inputs_at_a_sample_and_holds_between() {
    let import = import("SoftFingerController");
    let vr = references(&import);
    let mut instance = initialized(&import, "controller-sampling");
    let torque = [vr["tau[1]"], vr["tau[2]"]];
    let mut first = [0.0; 2];
    instance.get_real(&torque, &mut first).expect("tau");
    instance.set_real(&[vr["x_d"]], &[0.001]).expect("x_d");
    let mut changed = [0.0; 2];
    instance.get_real(&torque, &mut changed).expect("tau");
    assert_ne!(
        first, changed,
        "tau at a sample follows the inputs set there"
    );
    let mut again = [0.0; 2];
    instance.get_real(&torque, &mut again).expect("tau");
    assert_eq!(bits(&changed), bits(&again), "gets are idempotent");
    // Half a period later the torque is held whatever the inputs do.
    instance.do_step(0.0, 0.001, true).expect("step");
    instance.set_real(&[vr["x_d"]], &[0.005]).expect("x_d");
    let mut held = [0.0; 2];
    instance.get_real(&torque, &mut held).expect("tau");
    assert_eq!(bits(&held), bits(&changed));
    // At the next sample instant the new input counts.
    instance.do_step(0.001, 0.001, true).expect("step");
    let mut next = [0.0; 2];
    instance.get_real(&torque, &mut next).expect("tau");
    assert_ne!(bits(&next), bits(&held));
}

/// Steps the FMI 3.0 twin of `identifier` in the fmi crate's FMI 3.0 import `count` times by
/// `step` and returns its Real outputs after each step, as [`run`] does for FMI 2.0.
fn run_fmi3(identifier: &str, outputs: &[u32], step: f64, count: usize) -> Vec<f64> {
    let path = fmu_build::fmi3::directory(&fmu_directory()).join(format!("{identifier}.fmu"));
    let import: Fmi3Import = fmi::import::from_path(&path).expect("the fmi crate imports it");
    assert_eq!(import.model_description().fmi_version, "3.0");
    let mut instance = import
        .instantiate_cs(
            &format!("{identifier}-fmi3"),
            false,
            false,
            false,
            false,
            &[],
        )
        .expect("instantiate");
    assert_eq!(Fmi3Common::get_version(&instance), "3.0");
    instance
        .enter_initialization_mode(None, 0.0, None)
        .expect("enter initialization");
    Fmi3Common::exit_initialization_mode(&mut instance).expect("exit initialization");
    let mut values = vec![0.0; outputs.len()];
    let mut trace = Vec::with_capacity(count * outputs.len());
    for k in 0..count {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        let point = k as f64 * step;
        instance
            .do_step(
                point,
                step,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
            .expect("do step");
        assert!(!(event || terminate || early), "{identifier}");
        assert_eq!(last, point + step, "{identifier}");
        instance
            .get_float64(outputs, &mut values)
            .expect("get outputs");
        trace.extend_from_slice(&values);
    }
    Fmi3Common::terminate(&mut instance).expect("terminate");
    trace
}

#[test]
fn every_fmi3_unit_runs_in_the_fmi_crate_as_its_fmi2_twin() {
    for identifier in UNITS {
        let import = import(identifier);
        let outputs = real_outputs(&import);
        let mut instance = initialized(&import, &format!("{identifier}-twin"));
        let fmi2 = run(&mut instance, &outputs, 0.0, 0.002, 50);
        // The same value references in both standards.
        let fmi3 = run_fmi3(identifier, &outputs, 0.002, 50);
        assert_eq!(bits(&fmi3), bits(&fmi2), "{identifier}");
    }
}
