//! The cross-check tree that fmu-build writes: every model's directory holds its FMU, a
//! `_ref.opt` with the rules' four keys, a `_ref.csv` with time and every output, an `_in.csv`
//! with time and every input exactly when the unit has inputs, and a ReadMe.md.

use std::path::Path;

use fmu_build::cross_check::{cross_check_directory, model_directory, MODELS, STOP_TIME};
use softfinger_fmu::declaration::Causality;
use softfinger_fmu::registry::unit_by_identifier;

/// Rows from 0 to 1.6 s every 2 ms.
const ROWS: usize = 801;
const STEP_SIZE: f64 = 0.002;

/// The header and the rows of a CSV file, every value parsed as f64 (the files have no quoted
/// fields: the names are like `tau[1]`, the values plain numbers).
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text =
        std::fs::read_to_string(path).unwrap_or_else(|error| panic!("{}: {error}", path.display()));
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap_or_else(|| panic!("{} is empty", path.display()))
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|line| {
            line.split(',')
                .map(|field| {
                    field
                        .parse::<f64>()
                        .unwrap_or_else(|error| panic!("{}: {field:?}: {error}", path.display()))
                })
                .collect()
        })
        .collect();
    (header, rows)
}

/// Checks one CSV: the header is time and `names`, one finite row per 2 ms from 0 to 1.6 s.
fn check_table(path: &Path, names: &[String]) {
    let (header, rows) = read_csv(path);
    let mut expected = vec!["time".to_owned()];
    expected.extend(names.iter().cloned());
    assert_eq!(header, expected, "{}", path.display());
    assert_eq!(rows.len(), ROWS, "{}", path.display());
    for (index, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), header.len(), "{} row {index}", path.display());
        assert!(
            (row[0] - index as f64 * STEP_SIZE).abs() < 1e-12,
            "{} row {index}: time {}",
            path.display(),
            row[0]
        );
        assert!(
            row.iter().all(|value| value.is_finite()),
            "{}",
            path.display()
        );
    }
    assert!((rows[ROWS - 1][0] - STOP_TIME).abs() < 1e-12);
}

#[test]
fn every_model_has_the_cross_check_files_with_the_right_headers() {
    fmu_build::build_all().unwrap_or_else(|error| panic!("fmu-build failed: {error}"));
    let root = cross_check_directory();
    for model in MODELS {
        let declaration = unit_by_identifier(model)
            .unwrap_or_else(|| panic!("{model} is registered"))
            .declaration();
        let directory = model_directory(&root, model);
        let names = |causality: Causality| -> Vec<String> {
            declaration
                .variables
                .iter()
                .filter(|variable| variable.causality == causality)
                .map(|variable| variable.name.clone())
                .collect()
        };
        assert!(
            directory.join(format!("{model}.fmu")).is_file(),
            "{model}.fmu"
        );
        assert!(directory.join("ReadMe.md").is_file(), "{model} ReadMe.md");
        let options = std::fs::read_to_string(directory.join(format!("{model}_ref.opt")))
            .unwrap_or_else(|error| panic!("{model}_ref.opt: {error}"));
        assert_eq!(
            options,
            "StartTime, 0.0\nStopTime, 1.6\nStepSize, 0.002\nRelTol, 1e-6\n"
        );
        check_table(
            &directory.join(format!("{model}_ref.csv")),
            &names(Causality::Output),
        );
        let inputs = names(Causality::Input);
        let input_file = directory.join(format!("{model}_in.csv"));
        if inputs.is_empty() {
            assert!(!input_file.exists(), "{model} has no inputs");
        } else {
            check_table(&input_file, &inputs);
        }
    }
}
