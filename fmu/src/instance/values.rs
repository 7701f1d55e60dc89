//! Values of an instance: reading variables (outputs computed for the current state and inputs
//! first) and writing them after checking causality, state and finiteness.

use std::ffi::CString;

use super::{CallResult, Instance};
use crate::declaration::{Causality, Kind, Variable};
use crate::lifecycle::Lifecycle;

impl Instance {
    fn variable(&self, value_reference: u32, kind: Kind) -> CallResult<&'static Variable> {
        let variable = self
            .declaration()
            .variable(value_reference)
            .ok_or_else(|| format!("unknown value reference {value_reference}"))?;
        if variable.kind != kind {
            let type_name = |kind| self.standard().kind_name(kind);
            return Err(format!(
                "value reference {value_reference} ({}) is {}, not {}",
                variable.name,
                type_name(variable.kind),
                type_name(kind)
            )
            .into());
        }
        Ok(variable)
    }

    fn refresh_outputs(&mut self) -> CallResult {
        if self.outputs_current {
            return Ok(());
        }
        self.with_hooks("outputs", self.time, |hooks| hooks.evaluate())?;
        self.outputs_current = true;
        Ok(())
    }

    /// Reads values of `kind`; outputs are computed for the current state and inputs, and an
    /// output that is not finite is an error naming it.
    pub fn get(
        &mut self,
        kind: Kind,
        value_references: &[u32],
        mut write: impl FnMut(usize, f64),
    ) -> CallResult {
        let mut needs_outputs = false;
        for &value_reference in value_references {
            needs_outputs |= self.variable(value_reference, kind)?.causality == Causality::Output;
        }
        if needs_outputs {
            self.refresh_outputs()?;
        }
        for (index, &value_reference) in value_references.iter().enumerate() {
            let value = self.values[value_reference as usize];
            if !value.is_finite() {
                let name = &self.declaration().variables[value_reference as usize].name;
                return Err(format!("{name} is {value}: the unit cannot compute it").into());
            }
            write(index, value);
        }
        Ok(())
    }

    /// Checks that `variable` may be set now.
    fn settable(&self, variable: &Variable) -> CallResult {
        match variable.causality {
            Causality::Output => {
                Err(format!("{} is an output and cannot be set", variable.name).into())
            }
            Causality::Parameter
                if !matches!(
                    self.lifecycle,
                    Lifecycle::Instantiated | Lifecycle::InitializationMode
                ) =>
            {
                Err(format!(
                    "{} is a fixed parameter and cannot be set in state {}",
                    variable.name,
                    self.standard().state_name(self.lifecycle)
                )
                .into())
            }
            // FMI 2.0 §3.2.3: only continuous-time inputs change between events.
            Causality::Input
                if self.lifecycle == Lifecycle::ContinuousTimeMode
                    && variable.kind != Kind::Real =>
            {
                Err(format!(
                    "{} is a discrete input and can be set in Event Mode only",
                    variable.name
                )
                .into())
            }
            _ => Ok(()),
        }
    }

    /// Refreshes the NUL-terminated copies after the texts changed.
    pub(super) fn texts_changed(&mut self) {
        // A text set through the C API cannot hold a NUL; a start text never does.
        self.c_texts = self
            .texts
            .iter()
            .map(|text| CString::new(text.as_str()).unwrap_or_default())
            .collect();
    }

    /// fmi2GetString: the texts of String variables, NUL-terminated and valid until the texts
    /// change.
    pub fn get_texts(
        &self,
        value_references: &[u32],
        mut write: impl FnMut(usize, &std::ffi::CStr),
    ) -> CallResult {
        for &value_reference in value_references {
            self.variable(value_reference, Kind::String)?;
        }
        for (index, &value_reference) in value_references.iter().enumerate() {
            write(index, &self.c_texts[value_reference as usize]);
        }
        Ok(())
    }

    /// fmi2SetString: checks every value reference, then writes the texts.
    pub fn set_texts(&mut self, value_references: &[u32], texts: &[&str]) -> CallResult {
        for &value_reference in value_references {
            let variable = self.variable(value_reference, Kind::String)?;
            self.settable(variable)?;
        }
        for (&value_reference, &text) in value_references.iter().zip(texts) {
            self.texts[value_reference as usize] = text.to_owned();
        }
        self.texts_changed();
        self.outputs_current = false;
        Ok(())
    }

    /// Writes values of `kind` after checking every one (causality, state, finiteness).
    pub fn set(&mut self, kind: Kind, value_references: &[u32], values: &[f64]) -> CallResult {
        for (&value_reference, &value) in value_references.iter().zip(values) {
            let variable = self.variable(value_reference, kind)?;
            self.settable(variable)?;
            if !value.is_finite() {
                return Err(
                    format!("{} = {value}: the value must be finite", variable.name).into(),
                );
            }
        }
        for (&value_reference, &value) in value_references.iter().zip(values) {
            self.values[value_reference as usize] = value;
        }
        self.outputs_current = false;
        Ok(())
    }
}
