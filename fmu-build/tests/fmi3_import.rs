//! The FMI 3.0 FMUs loaded through an independent importer, the `fmi` crate's FMI 3.0 import
//! (bindings generated from the official headers): every paper unit instantiates, initializes
//! and steps, and its Float64 outputs after every step equal those of the same unit imported
//! as FMI 2.0 bit for bit. The FMUs are built as `cargo run --release -p fmu-build` does.

use std::path::PathBuf;
use std::sync::OnceLock;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model as _, GetSet as _};
use fmi::traits::FmiImport as _;
use softfinger_fmu::declaration::{Causality, Kind};
use softfinger_fmu::registry::unit_by_identifier;

const UNITS: [&str; 4] = [
    "SoftFingerManipulation",
    "SoftFingerHand",
    "SoftFingerController",
    "TrapezoidalTrajectory",
];
const PERIOD: f64 = 0.002;
const STEPS: usize = 50;

/// Builds the FMUs once per test run and returns where the FMI 2.0 ones are.
fn fmu_directory() -> PathBuf {
    static BUILT: OnceLock<Result<PathBuf, String>> = OnceLock::new();
    BUILT
        .get_or_init(|| {
            fmu_build::build_all()
                .map(|_| fmu_build::output_directory())
                .map_err(|error| error.to_string())
        })
        .clone()
        .unwrap_or_else(|error| panic!("building the FMUs failed: {error}"))
}

/// The Real outputs of a unit (the same value references in both standards).
fn real_outputs(identifier: &str) -> Vec<u32> {
    let declaration = unit_by_identifier(identifier)
        .expect("registered")
        .declaration();
    (0..declaration.variables.len() as u32)
        .filter(|&r| {
            let variable = &declaration.variables[r as usize];
            variable.causality == Causality::Output && variable.kind == Kind::Real
        })
        .collect()
}

fn fmi3_trace(identifier: &str, outputs: &[u32]) -> Vec<u64> {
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
    assert_eq!(instance.get_version(), "3.0");
    instance
        .enter_initialization_mode(None, 0.0, None)
        .expect("enter initialization");
    instance
        .exit_initialization_mode()
        .expect("exit initialization");
    let mut values = vec![0.0; outputs.len()];
    let mut trace = Vec::new();
    for k in 0..STEPS {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        let point = k as f64 * PERIOD;
        instance
            .do_step(
                point,
                PERIOD,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
            .expect("do step");
        assert!(!(event || terminate || early), "{identifier}");
        assert_eq!(last, point + PERIOD, "{identifier}");
        instance
            .get_float64(outputs, &mut values)
            .expect("get outputs");
        trace.extend(values.iter().map(|v| v.to_bits()));
    }
    instance.terminate().expect("terminate");
    trace
}

fn fmi2_trace(identifier: &str, outputs: &[u32]) -> Vec<u64> {
    let path = fmu_directory().join(format!("{identifier}.fmu"));
    let import: Fmi2Import = fmi::import::from_path(&path).expect("the fmi crate imports it");
    let mut instance = import
        .instantiate_cs(&format!("{identifier}-fmi2"), false, false)
        .expect("instantiate");
    instance.setup_experiment(None, 0.0, None).expect("setup");
    instance.enter_initialization_mode().expect("enter init");
    instance.exit_initialization_mode().expect("exit init");
    let mut values = vec![0.0; outputs.len()];
    let mut trace = Vec::new();
    for k in 0..STEPS {
        instance
            .do_step(k as f64 * PERIOD, PERIOD, true)
            .expect("do step");
        instance
            .get_real(outputs, &mut values)
            .expect("get outputs");
        trace.extend(values.iter().map(|v| v.to_bits()));
    }
    trace
}

#[test]
fn every_paper_unit_runs_in_the_fmi_crate_as_its_fmi2_twin() {
    for identifier in UNITS {
        let outputs = real_outputs(identifier);
        assert!(!outputs.is_empty(), "{identifier}");
        assert_eq!(
            fmi3_trace(identifier, &outputs),
            fmi2_trace(identifier, &outputs),
            "{identifier}"
        );
    }
}
