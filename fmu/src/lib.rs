//! FMI 2.0 Co-Simulation export of the soft-fingertip manipulation system (B.-H. Kim, "Motion
//! Analysis of Soft-Fingertip Manipulation Tasks").
//!
//! One shared library contains every unit; `fmi2Instantiate` picks the unit by its GUID, and
//! `fmu-build` packs the same library into each unit's FMU. The layers:
//! - [`abi`]: every exported `fmi2*` function, each only converting and delegating;
//! - [`instance`]: the generic instance (state machine, checks, logging, FMU states);
//! - [`lifetime`]: what the library keeps while it is loaded, freed when it is unloaded;
//! - [`declaration`] and [`unit`]: how a unit declares its variables once and its hooks;
//! - [`units`]: the four units; [`registry`]: the immutable list of them;
//! - [`model_description`]: modelDescription.xml generated from the declarations;
//! - [`snapshot`]: the serialized FMU state's framing and the checks of a decoded one.

pub mod abi;
pub mod declaration;
pub mod ffi;
pub mod instance;
pub mod lifetime;
pub mod log_categories;
pub mod model_description;
pub mod registry;
pub mod snapshot;
pub mod unit;
pub mod units;
