//! Every unit in the shared library, found by model identifier or GUID (the type-erased unit and
//! its per-instance model state, which the generic layer drives, are in [`crate::units::erased`]).
//!
//! The registry is built once on first use and never changes; it is kept while the library is
//! loaded and freed when it is unloaded ([`crate::lifetime`]).

use std::path::Path;
use std::sync::OnceLock;

use crate::lifetime::keep;
use crate::units::controller::SoftFingerController;
use crate::units::erased::register;
pub use crate::units::erased::{Hooks, RegisteredUnit, UnitState};
use crate::units::general::{hand_units, HAND_FILE};
use crate::units::hand::SoftFingerHand;
use crate::units::hand_hil::SoftFingerHandHIL;
use crate::units::manipulation::SoftFingerManipulation;
use crate::units::trajectory::TrapezoidalTrajectory;

/// Every unit in the library, in a fixed order (declared on first use and kept while the
/// library is loaded).
pub fn units() -> &'static [Box<dyn RegisteredUnit>] {
    static UNITS: OnceLock<&'static [Box<dyn RegisteredUnit>]> = OnceLock::new();
    UNITS.get_or_init(|| {
        keep(vec![
            register::<SoftFingerManipulation>(&()),
            register::<SoftFingerHand>(&()),
            register::<SoftFingerController>(&()),
            register::<TrapezoidalTrajectory>(&()),
            register::<SoftFingerHandHIL>(&()),
        ])
    })
}

/// The unit with this GUID.
pub fn unit_by_guid(guid: &str) -> Option<&'static dyn RegisteredUnit> {
    units()
        .iter()
        .find(|unit| unit.declaration().guid == guid)
        .map(|unit| unit.as_ref())
}

/// The unit with this GUID: one of the paper's, or one generated from the hand file
/// ([`HAND_FILE`]) in the FMU's resources, which is read, validated and declared on first use.
pub fn find_unit(
    guid: &str,
    resource_directory: Option<&Path>,
) -> Result<&'static dyn RegisteredUnit, String> {
    if let Some(unit) = unit_by_guid(guid) {
        return Ok(unit);
    }
    let known = |units: &[Box<dyn RegisteredUnit>]| {
        units
            .iter()
            .map(|u| {
                format!(
                    "{} {}",
                    u.declaration().model_identifier,
                    u.declaration().guid
                )
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    let hand_file = resource_directory
        .map(|directory| directory.join(HAND_FILE))
        .filter(|path| path.is_file());
    let Some(path) = hand_file else {
        return Err(format!(
            "fmuGUID {guid} matches no unit of this library (known: {}) and the resources              hold no {HAND_FILE}",
            known(units())
        ));
    };
    let origin = path.display().to_string();
    let text = std::fs::read_to_string(&path)
        .map_err(|error| format!("fmuGUID {guid}: cannot read {origin}: {error}"))?;
    let hand_units = hand_units(&text, &origin)?;
    hand_units
        .iter()
        .find(|unit| unit.declaration().guid == guid)
        .map(|unit| unit.as_ref())
        .ok_or_else(|| {
            format!(
                "fmuGUID {guid} matches no unit of the hand file {origin} (it declares: {});                  the modelDescription and the resources come from different builds",
                known(hand_units)
            )
        })
}

/// The unit with this model identifier.
pub fn unit_by_identifier(model_identifier: &str) -> Option<&'static dyn RegisteredUnit> {
    units()
        .iter()
        .find(|unit| unit.declaration().model_identifier == model_identifier)
        .map(|unit| unit.as_ref())
}
