//! FMI 2.0 and FMI 3.0 Co-Simulation (and, for the plant, Model Exchange) export of the
//! soft-fingertip manipulation system (B.-H. Kim, "Motion Analysis of Soft-Fingertip
//! Manipulation Tasks").
//!
//! One shared library contains every unit in both standards; `fmi2Instantiate` picks the unit
//! by its GUID and `fmi3InstantiateCoSimulation` by its instantiationToken (the same GUID), and
//! `fmu-build` packs the same library into each unit's FMUs. The layers:
//! - [`abi`]: every exported `fmi2*` function of Co-Simulation and of both interfaces, each only
//!   converting and delegating; [`fmi2_model_exchange`]: the FMI 2.0 Model Exchange ones;
//! - [`fmi3`]: every exported `fmi3*` function and the FMI 3.0 modelDescription.xml;
//! - [`abi_common`]: what the two standards' functions share;
//! - [`instance`]: the generic instance (state machine, checks, logging, FMU states, Model
//!   Exchange), for both standards; [`function_table`]: the states each function is allowed
//!   in; [`resource_uri`]: fmuResourceLocation; [`logger`]: the master's logger and names of
//!   each standard;
//! - [`lifetime`]: what the library keeps while it is loaded, freed when it is unloaded;
//! - [`declaration`] and [`unit`](mod@unit): how a unit declares its variables once and its hooks;
//! - [`units`]: the paper's units, the HIL hand and the units of any hand file;
//!   [`registry`]: the immutable list of them;
//! - [`model_description`]: the FMI 2.0 modelDescription.xml generated from the declarations;
//! - [`snapshot`]: the serialized FMU state's framing and the checks of a decoded one.

pub mod abi;
pub mod abi_common;
pub mod declaration;
pub mod ffi;
pub mod fmi2_model_exchange;
pub mod fmi3;
pub mod function_table;
pub mod instance;
pub mod lifecycle;
pub mod lifetime;
pub mod log_categories;
pub mod logger;
pub mod model_description;
pub mod registry;
pub mod resource_uri;
pub mod snapshot;
pub mod unit;
pub mod units;
