//! The generated modelDescription.xml copies in `modelDescription/` (FMI 2.0) and
//! `modelDescription/fmi3/` (FMI 3.0) must match the declarations. Regenerate them with `SOFTFINGER_BLESS=1 cargo test -p softfinger-fmu --test
//! model_description`.

use std::path::PathBuf;

use softfinger_fmu::declaration::{Causality, Declaration};
use softfinger_fmu::fmi3::model_description as fmi3;
use softfinger_fmu::model_description::generate;
use softfinger_fmu::registry::{unit_by_identifier, units};
use softfinger_fmu::unit::ModelExchange;
use softfinger_fmu::units::general::hand_units;

/// The shipped hand files whose generated units' descriptions are kept in
/// `modelDescription/hands/`.
const SHIPPED_HANDS: [&str; 3] = [
    "kim-two-finger.toml",
    "planar-three-finger.toml",
    "spatial-three-finger.toml",
];

fn repository() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Every declaration with the path of its committed copy: the paper's units in
/// `modelDescription/`, the shipped hands' units in `modelDescription/hands/`.
fn declarations_and_copies() -> Vec<(
    &'static Declaration,
    Option<&'static ModelExchange>,
    PathBuf,
)> {
    let directory = repository().join("modelDescription");
    let mut pairs: Vec<(
        &'static Declaration,
        Option<&'static ModelExchange>,
        PathBuf,
    )> = units()
        .iter()
        .map(|unit| {
            let declaration = unit.declaration();
            let path = directory.join(format!("{}.xml", declaration.model_identifier));
            (declaration, unit.model_exchange(), path)
        })
        .collect();
    for file in SHIPPED_HANDS {
        let path = repository().join("examples/hands").join(file);
        let text = std::fs::read_to_string(&path).expect("shipped hand file");
        for unit in hand_units(&text, file).expect("valid shipped hand") {
            let declaration = unit.declaration();
            let copy = directory
                .join("hands")
                .join(format!("{}.xml", declaration.model_identifier));
            pairs.push((declaration, unit.model_exchange(), copy));
        }
    }
    pairs
}

/// The FMI 3.0 copy of the FMI 2.0 copy at `path`: `modelDescription/fmi3/` in place of
/// `modelDescription/` (`hands/` kept).
fn fmi3_copy(path: &std::path::Path) -> PathBuf {
    let directory = repository().join("modelDescription");
    let relative = path
        .strip_prefix(&directory)
        .expect("under modelDescription/");
    directory.join("fmi3").join(relative)
}

#[test]
fn committed_model_descriptions_are_current() {
    let bless = std::env::var_os("SOFTFINGER_BLESS").is_some();
    let mut stale = Vec::new();
    let both_standards =
        declarations_and_copies()
            .into_iter()
            .flat_map(|(declaration, model_exchange, path)| {
                let fmi3_path = fmi3_copy(&path);
                [
                    (generate(declaration, model_exchange), path),
                    (fmi3::generate(declaration, model_exchange), fmi3_path),
                ]
            });
    for (generated, path) in both_standards {
        if bless {
            std::fs::create_dir_all(path.parent().expect("a directory"))
                .expect("modelDescription/");
            std::fs::write(&path, &generated).expect("writing modelDescription/");
            continue;
        }
        match std::fs::read_to_string(&path) {
            Ok(committed) if committed == generated => {}
            _ => stale.push(path.display().to_string()),
        }
    }
    assert!(
        stale.is_empty(),
        "stale or missing: {stale:?}; regenerate with SOFTFINGER_BLESS=1 cargo test -p softfinger-fmu --test model_description"
    );
}

#[test]
fn every_unit_has_its_own_guid_and_documented_variables() {
    let declarations: Vec<&Declaration> = declarations_and_copies()
        .into_iter()
        .map(|(declaration, _, _)| declaration)
        .collect();
    let mut guids: Vec<&str> = declarations.iter().map(|d| d.guid.as_str()).collect();
    guids.sort_unstable();
    guids.dedup();
    assert_eq!(guids.len(), declarations.len());
    for declaration in declarations {
        for variable in &declaration.variables {
            assert!(!variable.description.is_empty(), "{}", variable.name);
            let required = variable.causality != Causality::Output;
            assert_eq!(
                variable.start_text().is_some(),
                required,
                "{}",
                variable.name
            );
        }
    }
}

/// The `<Unknown>` line of variable `name` inside the `section` element of `document`.
fn unknown_line<'a>(document: &'a str, section: &str, index: usize) -> &'a str {
    let inside = document
        .split(&format!("<{section}>"))
        .nth(1)
        .and_then(|rest| rest.split(&format!("</{section}>")).next())
        .expect("the section exists");
    let needle = format!("<Unknown index=\"{index}\"");
    inside
        .lines()
        .find(|line| line.contains(&needle))
        .expect("the unknown is listed")
}

#[test]
fn direct_feedthrough_is_declared_with_one_based_indices() {
    let controller = unit_by_identifier("SoftFingerController")
        .expect("controller registered")
        .declaration();
    let document = generate(controller, None);
    let index_of = |name: &str| {
        1 + controller
            .variables
            .iter()
            .position(|v| v.name == name)
            .expect("declared")
    };
    let inputs: Vec<String> = controller
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Input)
        .map(|(position, _)| (position + 1).to_string())
        .collect();
    assert_eq!(inputs.len(), 11);
    let torque = unknown_line(&document, "Outputs", index_of("tau[1]"));
    assert!(
        torque.contains(&format!("dependencies=\"{}\"", inputs.join(" "))),
        "{torque}"
    );
    let error = unknown_line(&document, "Outputs", index_of("e_o"));
    let mut expected = [index_of("x_o"), index_of("x_d")];
    expected.sort_unstable();
    assert!(
        error.contains(&format!("dependencies=\"{} {}\"", expected[0], expected[1])),
        "{error}"
    );
    // The hand's outputs are functions of its state: no direct feedthrough, an empty list
    // (not a missing one), but for the finger accelerations, which feed the torque through.
    let hand = unit_by_identifier("SoftFingerHand")
        .expect("hand registered")
        .declaration();
    let document = generate(hand, None);
    let hand_index = |name: &str| {
        1 + hand
            .variables
            .iter()
            .position(|v| v.name == name)
            .expect("declared")
    };
    for (position, variable) in hand.variables.iter().enumerate() {
        if variable.causality == Causality::Output {
            let line = unknown_line(&document, "Outputs", position + 1);
            let expected = match variable.name.strip_prefix("a_f") {
                Some(finger) => hand_index(&format!("tau{finger}")).to_string(),
                None => String::new(),
            };
            assert!(
                line.contains(&format!("dependencies=\"{expected}\"")),
                "{line}"
            );
        }
    }
}
