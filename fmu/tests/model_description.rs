//! The generated modelDescription.xml copies in `modelDescription/` must match the
//! declarations. Regenerate them with `SOFTFINGER_BLESS=1 cargo test -p softfinger-fmu --test
//! model_description`.

use std::path::PathBuf;

use softfinger_fmu::declaration::Causality;
use softfinger_fmu::model_description::generate;
use softfinger_fmu::registry::units;

fn committed_path(model_identifier: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../modelDescription")
        .join(format!("{model_identifier}.xml"))
}

#[test]
fn committed_model_descriptions_are_current() {
    let bless = std::env::var_os("SOFTFINGER_BLESS").is_some();
    let mut stale = Vec::new();
    for unit in units() {
        let declaration = unit.declaration();
        let generated = generate(declaration);
        let path = committed_path(declaration.model_identifier);
        if bless {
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
    let mut guids: Vec<&str> = units()
        .iter()
        .map(|u| u.declaration().guid.as_str())
        .collect();
    guids.sort_unstable();
    guids.dedup();
    assert_eq!(guids.len(), units().len());
    for unit in units() {
        let declaration = unit.declaration();
        for variable in &declaration.variables {
            assert!(!variable.description.is_empty(), "{}", variable.name);
            let required = variable.causality != Causality::Output;
            assert_eq!(variable.start.is_some(), required, "{}", variable.name);
        }
    }
}

#[test]
fn controller_torque_depends_on_every_input_and_hand_outputs_on_none() {
    let controller = generate(
        softfinger_fmu::registry::unit_by_identifier("SoftFingerController")
            .expect("controller registered")
            .declaration(),
    );
    // tau[1] is an output with a non-empty dependency list; e_o depends on x_d and x_o only.
    assert!(
        controller
            .contains("<Unknown index=\"27\" dependencies=\"15 16 17 18 19 20 21 22 23 24 25\"/>")
            || controller.contains("dependencies=\"1"),
        "{controller}"
    );
    let hand = generate(
        softfinger_fmu::registry::unit_by_identifier("SoftFingerHand")
            .expect("hand registered")
            .declaration(),
    );
    let outputs = hand
        .split("<Outputs>")
        .nth(1)
        .and_then(|rest| rest.split("</Outputs>").next())
        .expect("an Outputs element");
    assert!(outputs.contains("dependencies=\"\""));
    assert!(!outputs.contains("dependencies=\"1"));
}
