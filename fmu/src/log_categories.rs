//! The log categories of every unit: declared in modelDescription.xml, used by the instance's
//! logger (a leaf, so the XML writer does not import the instance).

/// Log categories declared in modelDescription.xml: (name, description).
pub const LOG_CATEGORIES: [(&str, &str); 4] = [
    (
        "logStatusWarning",
        "Problems that do not stop the unit, e.g. an unusable resource location (always logged)",
    ),
    (
        "logStatusError",
        "Calls that return fmi2Error (always logged)",
    ),
    (
        "logStatusFatal",
        "Calls that return fmi2Fatal, with the panic text (always logged)",
    ),
    (
        "logCalls",
        "Every FMI call and its arguments (with debug logging on)",
    ),
];
