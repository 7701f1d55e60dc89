//! The units generated from a hand description file (`softfinger::general`): for a hand named
//! `kim_two_finger`, `KimTwoFingerHand` (the plant), `KimTwoFingerController` (eq. 33),
//! `KimTwoFingerTask` (the desired object motion) and `KimTwoFingerManipulation` (the closed
//! loop). Their variables are named per finger and joint (`finger[2].joint[1].tau`); the hand
//! file travels in the FMU's `resources/hand.toml`, and the GUIDs hash it, so every hand has its
//! own.
//!
//! These units are registered when an FMU of them is first instantiated (the library cannot know
//! the hand before it reads the resources) and are kept for the life of the process, like the
//! paper's units: one set per distinct hand file.

use std::sync::Mutex;

use softfinger::general::{HandDescription, HandModel};

use crate::lifetime::{keep, lock};
use crate::units::erased::{register, RegisteredUnit};

mod closed_loop;
mod controller;
mod plant;
mod plant_variables;
mod task;
mod variables;

pub use variables::HAND_FILE;
use variables::{camel_case, HandConfiguration};

/// Declares the four units of the hand file `text` (`origin` names it in errors).
pub fn declare_hand_units(
    text: &str,
    origin: &str,
) -> Result<Vec<Box<dyn RegisteredUnit>>, String> {
    let description = HandDescription::parse(text, origin).map_err(|error| error.to_string())?;
    let hand = HandModel::new(&description).map_err(|error| error.to_string())?;
    let configuration = HandConfiguration {
        prefix: camel_case(hand.name()),
        hand,
        text: keep(text.to_owned()),
    };
    // The units' variables borrow the configuration while the library is loaded.
    let configuration: &'static HandConfiguration = keep(configuration);
    Ok(vec![
        register::<plant::GeneralHandUnit>(&configuration),
        register::<controller::GeneralControllerUnit>(&configuration),
        register::<task::GeneralTaskUnit>(&configuration),
        register::<closed_loop::GeneralManipulationUnit>(&configuration),
    ])
}

/// The hand files declared so far and their units.
type Declared = Vec<(&'static str, &'static [Box<dyn RegisteredUnit>])>;
static DECLARED: Mutex<Declared> = Mutex::new(Vec::new());

/// The units of the hand file `text`, declared on first use and then reused (one set per
/// distinct file while the library is loaded).
pub fn hand_units(text: &str, origin: &str) -> Result<&'static [Box<dyn RegisteredUnit>], String> {
    let mut declared = lock(&DECLARED);
    if let Some((_, units)) = declared.iter().find(|(known, _)| *known == text) {
        return Ok(units);
    }
    let units: &'static [Box<dyn RegisteredUnit>] = keep(declare_hand_units(text, origin)?);
    declared.push((keep(text.to_owned()), units));
    Ok(units)
}

/// Frees the list of declared hand files when the library is unloaded (their units are
/// freed with everything else kept).
pub(crate) fn release_hand_units() {
    drop(std::mem::take(&mut *lock(&DECLARED)));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model_description::UNIT_DEFINITIONS;

    const SHIPPED_HANDS: [&str; 3] = [
        "kim-two-finger.toml",
        "planar-three-finger.toml",
        "spatial-three-finger.toml",
    ];

    fn shipped(file: &str) -> String {
        let path = format!("{}/../examples/hands/{file}", env!("CARGO_MANIFEST_DIR"));
        std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{path}: {error}"))
    }

    #[test]
    fn names_become_model_identifier_prefixes() {
        assert_eq!(camel_case("kim_two_finger"), "KimTwoFinger");
        assert_eq!(camel_case("hand"), "Hand");
    }

    #[test]
    fn every_shipped_hand_declares_four_consistent_units() {
        let mut guids = Vec::new();
        for file in SHIPPED_HANDS {
            let units = hand_units(&shipped(file), file).expect("the shipped hand is valid");
            let identifiers: Vec<&str> = units
                .iter()
                .map(|unit| unit.declaration().model_identifier)
                .collect();
            let prefix = identifiers[0]
                .strip_suffix("Hand")
                .expect("the plant comes first");
            for (identifier, kind) in
                identifiers
                    .iter()
                    .zip(["Hand", "Controller", "Task", "Manipulation"])
            {
                assert_eq!(*identifier, format!("{prefix}{kind}"));
            }
            for unit in units {
                let declaration = unit.declaration();
                guids.push(declaration.guid.clone());
                let mut names: Vec<&str> = declaration
                    .variables
                    .iter()
                    .map(|v| v.name.as_str())
                    .collect();
                names.sort_unstable();
                let count = names.len();
                names.dedup();
                assert_eq!(
                    names.len(),
                    count,
                    "{}: duplicate variable names",
                    declaration.model_identifier
                );
                for variable in &declaration.variables {
                    if let Some(unit) = variable.unit {
                        assert!(
                            UNIT_DEFINITIONS.iter().any(|d| d.name == unit),
                            "{}: {} uses the undefined unit {unit}",
                            declaration.model_identifier,
                            variable.name
                        );
                    }
                }
                assert_eq!(
                    declaration.resources,
                    vec![(HAND_FILE, declaration.resources[0].1)]
                );
            }
            // Declared once per distinct file: the second lookup is the same set.
            let again = hand_units(&shipped(file), file).expect("valid");
            assert!(std::ptr::eq(units, again));
        }
        let count = guids.len();
        guids.sort();
        guids.dedup();
        assert_eq!(guids.len(), count, "every generated unit has its own GUID");
    }

    #[test]
    fn the_guid_follows_the_hand_file_beyond_its_variables() {
        let text = shipped("kim-two-finger.toml");
        let original = declare_hand_units(&text, "original").expect("valid");
        let changed = text.replacen("[task]", "# a comment changes the file\n[task]", 1);
        assert_ne!(changed, text, "the shipped file has a [task] table");
        let changed = declare_hand_units(&changed, "changed").expect("valid");
        assert_eq!(
            original[0].declaration().variables,
            changed[0].declaration().variables
        );
        assert_ne!(
            original[0].declaration().guid,
            changed[0].declaration().guid
        );
    }

    #[test]
    fn a_bad_hand_file_is_an_error_naming_the_key() {
        let text = shipped("kim-two-finger.toml").replacen("control_period", "control_perod", 1);
        let error = declare_hand_units(&text, "bad.toml")
            .map(|_| ())
            .unwrap_err();
        assert!(
            error.contains("bad.toml") && error.contains("control_perod"),
            "{error}"
        );
    }
}
