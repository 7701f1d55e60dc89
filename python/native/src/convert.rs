//! Between Python objects and the core's types: a scenario, sweep or hand file given as a path,
//! TOML text or a dict ([`Source`]), and results back as dicts of numpy columns and metrics.

use std::path::{Path, PathBuf};

use numpy::PyArray1;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use softfinger::metrics::{Metrics, METRIC_COLUMNS};
use softfinger::Scenario;

use crate::errors::ScenarioError;

/// Where a scenario, sweep or hand file comes from.
pub(crate) enum Source {
    /// A file to read.
    File(PathBuf),
    /// TOML text; `origin` names it in the messages (`<string>`, `<dict>`).
    Text { text: String, origin: PathBuf },
}

impl Source {
    /// A path (str or os.PathLike), TOML text (a str with a newline or `=`), or a dict with the
    /// file's keys, written as TOML so that the core's parser checks it.
    pub(crate) fn from_python(object: &Bound<'_, PyAny>) -> PyResult<Source> {
        if let Ok(dict) = object.cast::<PyDict>() {
            let table = toml_table(dict, "")?;
            let text = toml::to_string(&table)
                .map_err(|error| PyValueError::new_err(format!("<dict>: {error}")))?;
            return Ok(Source::Text {
                text,
                origin: PathBuf::from("<dict>"),
            });
        }
        if let Ok(text) = object.cast::<PyString>() {
            let text: String = text.extract()?;
            if text.contains('\n') || text.contains('=') {
                return Ok(Source::Text {
                    text,
                    origin: PathBuf::from("<string>"),
                });
            }
        }
        object.extract::<PathBuf>().map(Source::File).map_err(|_| {
            PyTypeError::new_err(format!(
                "expected a path, TOML text or a dict, not {}",
                type_name(object)
            ))
        })
    }

    /// The origin used in messages.
    pub(crate) fn origin(&self) -> &Path {
        match self {
            Source::File(path) => path,
            Source::Text { origin, .. } => origin,
        }
    }
}

pub(crate) fn type_name(object: &Bound<'_, PyAny>) -> String {
    object
        .get_type()
        .name()
        .map_or_else(|_| "an unknown type".into(), |name| name.to_string())
}

/// A Python dict as a TOML table; `prefix` is the dotted key of the dict, for messages.
pub(crate) fn toml_table(dict: &Bound<'_, PyDict>, prefix: &str) -> PyResult<toml::Table> {
    let mut table = toml::Table::new();
    for (key, value) in dict.iter() {
        let key: String = key.extract().map_err(|_| {
            PyTypeError::new_err(format!("<dict>: key {key} of `{prefix}` is not a string"))
        })?;
        let path = if prefix.is_empty() {
            key.clone()
        } else {
            format!("{prefix}.{key}")
        };
        table.insert(key, toml_value(&value, &path)?);
    }
    Ok(table)
}

/// A Python value as a TOML value (bool, int, float, str, list or tuple, dict; numpy scalars
/// through float()).
fn toml_value(value: &Bound<'_, PyAny>, key: &str) -> PyResult<toml::Value> {
    Ok(if let Ok(dict) = value.cast::<PyDict>() {
        toml::Value::Table(toml_table(dict, key)?)
    } else if value.is_instance_of::<PyBool>() {
        toml::Value::Boolean(value.extract()?)
    } else if value.is_instance_of::<PyInt>() {
        toml::Value::Integer(value.extract()?)
    } else if let Ok(text) = value.cast::<PyString>() {
        toml::Value::String(text.extract()?)
    } else if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        let items = value
            .try_iter()?
            .enumerate()
            .map(|(index, item)| toml_value(&item?, &format!("{key}[{index}]")))
            .collect::<PyResult<Vec<_>>>()?;
        toml::Value::Array(items)
    } else if value.is_instance_of::<PyFloat>() || value.hasattr("__float__")? {
        toml::Value::Float(value.call_method0("__float__")?.extract()?)
    } else {
        return Err(PyTypeError::new_err(format!(
            "<dict>: `{key}`: {} is not a TOML value (bool, int, float, str, list, dict)",
            type_name(value)
        )));
    })
}

/// Reads and validates a scenario.
pub(crate) fn load_scenario(source: &Source) -> PyResult<Scenario> {
    match source {
        Source::File(path) => Scenario::load(path),
        Source::Text { text, origin } => Scenario::parse(text, origin),
    }
    .map_err(|error| ScenarioError::new_err(error.to_string()))
}

/// Column name -> numpy array, in column order.
pub(crate) fn columns_dict<'py>(
    py: Python<'py>,
    names: &[String],
    rows: impl Iterator<Item = Vec<f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    for row in rows {
        for (column, value) in columns.iter_mut().zip(row) {
            column.push(value);
        }
    }
    let dict = PyDict::new(py);
    for (name, column) in names.iter().zip(columns) {
        dict.set_item(name, PyArray1::from_vec(py, column))?;
    }
    Ok(dict)
}

/// The metrics as a dict by [`METRIC_COLUMNS`] name; `contact_lost_at` is None when contact
/// was never lost.
pub(crate) fn metrics_dict<'py>(
    py: Python<'py>,
    metrics: &Metrics,
) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for ((name, _), value) in METRIC_COLUMNS.iter().zip(metrics.values()) {
        dict.set_item(name, value)?;
    }
    Ok(dict)
}

/// The metrics as numbers in [`METRIC_COLUMNS`] order, NaN for a contact never lost.
pub(crate) fn metric_numbers(metrics: &Metrics) -> [f64; 9] {
    metrics.values().map(|value| value.unwrap_or(f64::NAN))
}

/// The parameters as a dict by name (their values in SI units).
pub(crate) fn named_values<'py>(
    py: Python<'py>,
    parameters: &softfinger::Parameters,
) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (name, value) in parameters.named_values() {
        dict.set_item(name, value)?;
    }
    Ok(dict)
}
