//! FMU states of an instance: the versioned snapshot of values, times, lifecycle state and
//! the unit's state (fmi2GetFMUstate and the functions after it), and every check a decoded
//! one passes before it is restored.

use serde::{Deserialize, Serialize};

use super::{with_environment, CallResult, Failure, Instance, SavedState};
use crate::declaration::{Causality, Kind};
use crate::lifecycle::Lifecycle;
use crate::snapshot;

/// What a serialized state holds (the payload of [`crate::snapshot`]'s framing).
#[derive(Serialize, Deserialize)]
struct Snapshot {
    lifecycle: Lifecycle,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    values: Vec<f64>,
    texts: Vec<String>,
    unit_state: Option<Vec<u8>>,
}

impl Instance {
    /// Refuses the FMU state functions for a unit without `canGetAndSetFMUstate`.
    fn check_fmu_state_capability(&self) -> CallResult {
        if self.declaration().capabilities.fmu_state {
            Ok(())
        } else {
            Err(format!(
                "not supported: {} declares canGetAndSetFMUstate=\"false\" (its state is outside \
                 the process)",
                self.declaration().model_identifier
            )
            .into())
        }
    }

    /// fmi2GetFMUstate: a versioned snapshot tagged with the unit's GUID.
    pub fn get_state(&self) -> CallResult<SavedState> {
        self.check_fmu_state_capability()?;
        let snapshot = Snapshot {
            lifecycle: self.lifecycle,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            values: self.values.clone(),
            texts: self.texts.clone(),
            unit_state: self.state.save().map_err(Failure)?,
        };
        let payload =
            postcard::to_stdvec(&snapshot).map_err(|e| format!("cannot encode the state: {e}"))?;
        Ok(SavedState(snapshot::seal(
            &self.declaration().guid,
            &payload,
        )))
    }

    /// Keeps `saved` as one of the instance's FMU states: in `target` when it is one of them
    /// (FMI 2.0: a non-NULL FMUstate is reused), in a new one when `target` is NULL. Returns
    /// where it is.
    pub fn keep_state(
        &mut self,
        target: *const SavedState,
        saved: SavedState,
    ) -> CallResult<*mut SavedState> {
        if target.is_null() {
            self.saved_states.push(Box::new(saved));
            let kept = self.saved_states.last_mut().expect("just pushed");
            return Ok(&mut **kept);
        }
        let kept = self.owned_state_mut(target)?;
        *kept = saved;
        Ok(kept)
    }

    fn owned_state_mut(&mut self, state: *const SavedState) -> CallResult<&mut SavedState> {
        self.saved_states
            .iter_mut()
            .map(|kept| &mut **kept)
            .find(|kept| std::ptr::eq(*kept, state))
            .ok_or_else(|| "the FMUstate is not one of this instance's (or was freed)".into())
    }

    /// One of the instance's FMU states, found by its address.
    pub fn owned_state(&self, state: *const SavedState) -> CallResult<&SavedState> {
        self.saved_states
            .iter()
            .map(|kept| &**kept)
            .find(|kept| std::ptr::eq(*kept, state))
            .ok_or_else(|| "the FMUstate is not one of this instance's (or was freed)".into())
    }

    /// fmi2FreeFMUstate: frees one of the instance's FMU states.
    pub fn free_state(&mut self, state: *const SavedState) -> CallResult {
        let index = self
            .saved_states
            .iter()
            .position(|kept| std::ptr::eq(&**kept, state))
            .ok_or("the FMUstate is not one of this instance's (or was freed)")?;
        self.saved_states.swap_remove(index);
        Ok(())
    }

    /// Checks a serialized state's framing (magic, format, CRC-32, GUID, lengths), decodes
    /// its snapshot and checks every field the instance keeps: lengths, finite and ordered
    /// times, legal parameter and input values, a unit state wherever the lifecycle state
    /// needs one.
    fn decode(&self, bytes: &[u8]) -> CallResult<Snapshot> {
        self.check_fmu_state_capability()?;
        let payload = snapshot::open(bytes, &self.declaration().guid)?;
        let snapshot: Snapshot =
            postcard::from_bytes(payload).map_err(|e| format!("corrupt serialized state: {e}"))?;
        self.check_snapshot(&snapshot)
            .map_err(|problem| format!("the serialized state does not fit the unit: {problem}"))?;
        Ok(snapshot)
    }

    /// A snapshot fits this instance: its sizes, clock, state and values.
    fn check_snapshot(&self, snapshot: &Snapshot) -> Result<(), String> {
        self.check_snapshot_sizes(snapshot)?;
        check_snapshot_times(snapshot)?;
        self.check_snapshot_lifecycle(snapshot)?;
        self.check_snapshot_values(snapshot)
    }

    /// As many values and texts as the unit has.
    fn check_snapshot_sizes(&self, snapshot: &Snapshot) -> Result<(), String> {
        if snapshot.values.len() != self.values.len() || snapshot.texts.len() != self.texts.len() {
            return Err(format!(
                "it has {} values and {} texts, the unit {} of each",
                snapshot.values.len(),
                snapshot.texts.len(),
                self.values.len()
            ));
        }
        Ok(())
    }

    /// A state of this instance's interface that carries the unit's state where it needs one.
    fn check_snapshot_lifecycle(&self, snapshot: &Snapshot) -> Result<(), String> {
        let state_name = self.standard().state_name(snapshot.lifecycle);
        let model_exchange_state = matches!(
            snapshot.lifecycle,
            Lifecycle::EventMode | Lifecycle::ContinuousTimeMode
        );
        let co_simulation_state = matches!(
            snapshot.lifecycle,
            Lifecycle::StepComplete | Lifecycle::StepFailed
        );
        if (model_exchange_state && !self.model_exchange)
            || (co_simulation_state && self.model_exchange)
        {
            return Err(format!(
                "it was taken in state {state_name} of the other interface (Model Exchange or \
                 Co-Simulation) than this instance's"
            ));
        }
        match snapshot.lifecycle {
            Lifecycle::Fatal => return Err("it was taken in state Fatal".into()),
            Lifecycle::StepComplete
            | Lifecycle::Terminated
            | Lifecycle::StepFailed
            | Lifecycle::EventMode
            | Lifecycle::ContinuousTimeMode
                if snapshot.unit_state.is_none() =>
            {
                return Err(format!(
                    "state {state_name} needs the unit's state, which it lacks"
                ));
            }
            _ => {}
        }
        Ok(())
    }

    /// Every value one its variable's setter accepts, and texts only in String variables.
    fn check_snapshot_values(&self, snapshot: &Snapshot) -> Result<(), String> {
        let declaration = self.declaration();
        for (variable, (&value, text)) in declaration
            .variables
            .iter()
            .zip(snapshot.values.iter().zip(&snapshot.texts))
        {
            if variable.kind != Kind::String && !text.is_empty() {
                return Err(format!("{} carries a text", variable.name));
            }
            // Outputs are computed again before they are read; the rest is what the setters
            // accept.
            let legal = match (variable.causality, variable.kind) {
                (Causality::Output, _) | (_, Kind::String) => true,
                (_, Kind::Real) => value.is_finite(),
                (_, Kind::Integer) => {
                    value.fract() == 0.0
                        && (f64::from(i32::MIN)..=f64::from(i32::MAX)).contains(&value)
                }
                (_, Kind::Boolean) => value == 0.0 || value == 1.0,
            };
            if !legal {
                return Err(format!(
                    "{} = {value} is not a legal {}",
                    variable.name,
                    variable.kind.name()
                ));
            }
        }
        Ok(())
    }

    /// fmi2DeSerializeFMUstate: accepts only a complete state of this unit whose every field
    /// fits it (the unit's state checked against a model built for the state's parameters).
    pub fn check_serialized_state(&self, bytes: &[u8]) -> CallResult<SavedState> {
        let snapshot = self.decode(bytes)?;
        if let Some(unit_state) = &snapshot.unit_state {
            let mut values = snapshot.values.clone();
            with_environment(
                &self.logger,
                &self.name,
                self.log_calls,
                self.resource_directory.as_deref(),
                |environment| {
                    self.state.check(
                        &mut values,
                        &snapshot.texts,
                        environment,
                        unit_state,
                        snapshot.time - snapshot.start_time,
                    )
                },
            )?;
        }
        Ok(SavedState(bytes.to_vec()))
    }

    /// fmi2SetFMUstate: restores values, unit state, times and the lifecycle state.
    pub fn set_state(&mut self, saved: *const SavedState) -> CallResult {
        let snapshot = self.decode(&self.owned_state(saved)?.0)?;
        let mut values = snapshot.values;
        with_environment(
            &self.logger,
            &self.name,
            self.log_calls,
            self.resource_directory.as_deref(),
            |environment| {
                self.state.restore(
                    &mut values,
                    &snapshot.texts,
                    environment,
                    snapshot.unit_state.as_deref(),
                    snapshot.time - snapshot.start_time,
                )
            },
        )
        .map_err(Failure)?;
        self.values = values;
        self.texts = snapshot.texts;
        self.texts_changed();
        self.lifecycle = snapshot.lifecycle;
        self.start_time = snapshot.start_time;
        self.stop_time = snapshot.stop_time;
        self.time = snapshot.time;
        self.outputs_current = false;
        Ok(())
    }
}

/// Finite start, stop and current times (s), the time and the stop time not before the start.
fn check_snapshot_times(snapshot: &Snapshot) -> Result<(), String> {
    let (start, time) = (snapshot.start_time, snapshot.time);
    if !(start.is_finite() && time.is_finite() && time >= start) {
        return Err(format!(
            "start time {start} and time {time} must be finite, time >= start time"
        ));
    }
    if let Some(stop) = snapshot.stop_time {
        if !(stop.is_finite() && stop >= start) {
            return Err(format!(
                "stop time {stop} must be finite and >= the start time {start}"
            ));
        }
    }
    Ok(())
}
