//! The one declaration of a unit's variables. Everything else is derived from it: the
//! value storage and the get/set checks of the generic layer, the modelDescription.xml, the
//! GUID and the documentation page.
//!
//! Value references are the 0-based positions in `ModelVariables`, unique across types. Real,
//! Integer and Boolean values are stored as `f64` (Integer and Boolean values are exact in it);
//! String values (parameters only) are stored beside them, one text per value reference.
//!
//! The variables and their handles are in `variable`, the fluent builder and the GUID in
//! `builder`, the finished declaration in `complete`, value access by handle in `values`, the
//! units' roles per value reference in `roles`; all
//! re-exported here.

mod builder;
mod complete;
mod roles;
mod values;
mod variable;

pub use builder::{Builder, Finger, Handle, VariableBuilder};
pub use complete::{Capabilities, Declaration, DEFAULT_EXPERIMENT};
pub use roles::Roles;
pub use values::Values;
pub use variable::{Boolean, Causality, Integer, Kind, PerFinger, Real, Text, Variable, FINGERS};
