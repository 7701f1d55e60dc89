//! Scenario files: the shipped ones load; each kind of bad file gives an error that names the
//! problem, the key and the line.

use std::path::Path;

use softfinger::{GammaMode, Scenario};

fn shipped(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/scenarios")
        .join(format!("{name}.toml"));
    Scenario::load(&path).unwrap()
}

fn error_of(text: &str) -> String {
    Scenario::parse(text, Path::new("bad.toml"))
        .unwrap_err()
        .to_string()
}

fn case_a_text() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenarios/case-a.toml");
    std::fs::read_to_string(path).unwrap()
}

#[test]
fn shipped_scenarios_are_the_papers_cases() {
    let a = shipped("case-a");
    assert_eq!(a.parameters, softfinger::Parameters::paper_case_a());
    assert_eq!(
        shipped("case-b").parameters.controller.gamma_mode,
        GammaMode::None
    );
    let d = shipped("case-d").parameters;
    assert_eq!(d.fingertips[1].normal_stiffness(), 425.0);
    assert_eq!(d.fingertips[1].normal_damping(), 10.0);
    let e = shipped("case-e");
    assert!(e.notes.unwrap().contains("m_o = 2.2 kg"));
    // Eq. (34): d0 = f_g / K.
    assert_eq!(
        e.parameters.fingertips[0].initial_deformation[0],
        4.0 / 2500.0
    );
    assert_eq!(
        e.parameters.fingertips[1].initial_deformation[0],
        -4.0 / 2300.0
    );
    assert_eq!(e.parameters.controller.position_gain, 300.0);
}

#[test]
fn unknown_key_names_the_key_and_line() {
    let text = case_a_text().replace("Kv = 0.012", "Kv = 0.012\nKi = 3.0");
    let error = error_of(&text);
    assert!(error.contains("unknown field `Ki`"), "{error}");
    assert!(error.contains("line 25"), "{error}");
    assert!(error.starts_with("bad.toml"), "{error}");
}

#[test]
fn wrong_type_names_the_key_and_line() {
    let error = error_of(&case_a_text().replace("m_o = 2.2", "m_o = \"heavy\""));
    assert!(error.contains("line 17"), "{error}");
    assert!(error.contains("m_o"), "{error}");
    assert!(error.contains("invalid type"), "{error}");
}

#[test]
fn missing_field_names_the_key() {
    let text = case_a_text().replace("T_c = 0.002", "");
    let error = error_of(&text);
    assert!(error.contains("missing field `T_c`"), "{error}");
    assert!(error.contains("line 22"), "{error}");
}

#[test]
fn bad_gamma_mode_lists_the_choices() {
    let error = error_of(&case_a_text().replace("\"model\"", "\"magic\""));
    assert!(error.contains("unknown variant `magic`"), "{error}");
    assert!(error.contains("none"), "{error}");
}

#[test]
fn non_physical_values_name_the_parameter_and_bound() {
    let error = error_of(&case_a_text().replace("K = [500.0, 500.0]", "K = [500.0, -1.0]"));
    assert_eq!(error, "bad.toml: K[2] = -1: must be >= 0 N/m");
    let error = error_of(&case_a_text().replace("m_o = 2.2", "m_o = nan"));
    assert_eq!(error, "bad.toml: m_o is NaN: it must be a finite number");
    let error = error_of(&case_a_text().replace("t_stop = 1.6", "t_stop = -1.0"));
    assert_eq!(error, "bad.toml: t_stop = -1: must be > 0 s");
}

#[test]
fn lists_must_have_one_entry_per_finger() {
    let error = error_of(&case_a_text().replace("l = [0.03, 0.03]", "l = [0.03]"));
    assert!(
        error.contains("object.l has 1 entries but hand.m_f has 2"),
        "{error}"
    );
}

#[test]
fn exactly_one_of_d0_and_grasp_force() {
    let text = case_a_text().replace(
        "d0 = [0.0025, -0.0025]",
        "d0 = [0.0025, -0.0025]\ngrasp_force = [1.0, -1.0]",
    );
    assert!(error_of(&text).contains("exactly one of fingertips.d0"));
}

#[test]
fn unreadable_file_names_the_path() {
    let error = Scenario::load(Path::new("/nonexistent/case.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        error.starts_with("cannot read scenario /nonexistent/case.toml"),
        "{error}"
    );
}

#[test]
fn the_paper_cases_are_exactly_the_shipped_scenarios() {
    let directory = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenarios");
    let mut stems: Vec<String> = std::fs::read_dir(&directory)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| {
            path.extension()
                .is_some_and(|extension| extension == "toml")
        })
        .map(|path| path.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    stems.sort();
    let mut cases = softfinger::scenario::PAPER_CASES.map(String::from).to_vec();
    cases.sort();
    assert_eq!(cases, stems);
    for name in softfinger::scenario::PAPER_CASES {
        shipped(name);
    }
}
