//! The closed loop's whole state as one vector, for linearising its one-period map
//! (`crate::hand_analysis`): the plant's state followed by the controller's memory, with a
//! name per value, and the period in the order of a state map (sample first, then the plant).
//!
//! The controller's memory is private to `controller.rs`; it is read and written through the
//! controller's serde form (an in-memory `serde_json::Value`, so every f64 round-trips
//! exactly) rather than by new accessors in that file.

use serde_json::Value;

use super::GeneralClosedLoop;
use crate::general::error::GeneralError;
use crate::general::hand::HandModel;

/// The controller's memory fields, in the order of the state vector: model gamma's commanded
/// object velocity (m/s or rad/s), delayed gamma's previous deformation rates (m/s, m/s, m/s,
/// rad/s per finger), planned gamma's y-model (wrench in N or N m, then its rate in N/s or
/// N m/s) and the torsional deformation estimate (rad per finger).
const MEMORY_FIELDS: [(&str, MemoryShape); 4] = [
    ("commanded_velocity", MemoryShape::PerDof),
    ("previous_rate", MemoryShape::PerFinger(4)),
    ("planned", MemoryShape::PlannedModel),
    ("torsion", MemoryShape::PerFinger(1)),
];

/// The record of the controller's serde form that holds its memory fields.
const LAW: &str = "law";

/// How many values a memory field holds and how serde writes them.
#[derive(Clone, Copy)]
enum MemoryShape {
    /// One number per active object DOF (`Vec<f64>`).
    PerDof,
    /// `n` numbers per finger (`Vec<f64>` for 1, `Vec<Vector4<f64>>` for 4).
    PerFinger(usize),
    /// Two numbers per active object DOF in a `DVector` (serde: `[data, rows, columns]`).
    PlannedModel,
}

/// Name and unit of one value of the loop's state vector.
#[derive(Clone, Debug, PartialEq)]
pub struct LoopStateLabel {
    /// e.g. `finger[2].joint[1].phi`, `object.velocity.z`, `controller.planned.wrench.x`.
    pub name: String,
    /// SI unit: "m", "rad", "1", "m/s", "rad/s", "N", "N.m", "N/s" or "N.m/s".
    pub unit: &'static str,
}

/// The closed loop's state vector cannot be read or written.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LoopStateError {
    /// The plant refused the state or a period failed.
    #[error(transparent)]
    General(#[from] GeneralError),
    /// The vector has the wrong length for this loop.
    #[error("the loop state has {got} values, this loop needs {expected}")]
    WrongLength {
        /// Values the loop needs.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// The controller's serde form is not the one this file reads (a field was renamed or
    /// retyped in `controller.rs`).
    #[error("the controller's serialized memory field `{0}` is missing or has another shape")]
    MemoryLayout(&'static str),
}

impl GeneralClosedLoop {
    /// The state the loop carries from one period to the next: the plant's state
    /// ([`crate::general::HandData::state_values`]) followed by the controller's memory
    /// (see [`GeneralClosedLoop::loop_state_labels`]).
    pub fn loop_state(&self) -> Result<Vec<f64>, LoopStateError> {
        let mut values = self.plant.state_values().to_vec();
        let controller = self.controller_value()?;
        for (field, shape) in MEMORY_FIELDS {
            let expected = self.memory_count(shape);
            let numbers = memory_numbers(&controller, field, shape)?;
            if numbers.len() != expected {
                return Err(LoopStateError::MemoryLayout(field));
            }
            for number in numbers {
                values.push(number.as_f64().ok_or(LoopStateError::MemoryLayout(field))?);
            }
        }
        Ok(values)
    }

    /// Restores a state written by [`GeneralClosedLoop::loop_state`] (the plant's contact set
    /// and forces follow from it; time and the held torques are left as they are).
    pub fn set_loop_state(&mut self, values: &[f64]) -> Result<(), LoopStateError> {
        let plant_count = self.plant.state_values().len();
        let expected = plant_count + self.memory_length();
        if values.len() != expected {
            return Err(LoopStateError::WrongLength {
                expected,
                got: values.len(),
            });
        }
        // serde_json has no NaN: a non-finite value is refused here, by name.
        let labels = self.loop_state_labels();
        if let Some((label, &value)) = labels.iter().zip(values).find(|(_, v)| !v.is_finite()) {
            return Err(LoopStateError::General(GeneralError::NotFinite {
                what: format!("loop state value {}", label.name),
                value,
            }));
        }
        self.plant
            .set_state_values(&self.hand, &values[..plant_count])?;
        let mut controller = self.controller_value()?;
        let mut rest = &values[plant_count..];
        for (field, shape) in MEMORY_FIELDS {
            let count = self.memory_count(shape);
            let numbers = memory_numbers_mut(&mut controller, field, shape)?;
            if numbers.len() != count {
                return Err(LoopStateError::MemoryLayout(field));
            }
            for (number, &value) in numbers.into_iter().zip(&rest[..count]) {
                *number = Value::from(value);
            }
            rest = &rest[count..];
        }
        self.controller = serde_json::from_value(controller)
            .map_err(|_| LoopStateError::MemoryLayout("the controller"))?;
        Ok(())
    }

    /// Name and unit of every value of [`GeneralClosedLoop::loop_state`]: the plant's state by
    /// its coordinate names, then the memory fields.
    pub fn loop_state_labels(&self) -> Vec<LoopStateLabel> {
        let mut labels = Vec::new();
        let mut push =
            |name: String, unit: &'static str| labels.push(LoopStateLabel { name, unit });
        plant_state_labels(&self.hand, &mut push);
        for (field, shape) in MEMORY_FIELDS {
            memory_labels(&self.hand, field, shape, &mut push);
        }
        labels
    }

    /// One period of the loop's state map: the sample at the current state (torques and
    /// memory updated), then the plant over T_c under those torques. Unlike
    /// [`GeneralClosedLoop::step`] (plant, then the next sample), the loop is left before its
    /// next sample, where [`GeneralClosedLoop::loop_state`] is the whole state.
    pub fn sample_then_integrate(&mut self) -> Result<(), GeneralError> {
        self.take_sample()?;
        let period = self.hand.control_period();
        self.plant
            .advance(&self.hand, self.controller.torques(), period)?;
        self.sample_index += 1;
        Ok(())
    }

    fn controller_value(&self) -> Result<Value, LoopStateError> {
        serde_json::to_value(&self.controller)
            .map_err(|_| LoopStateError::MemoryLayout("the controller"))
    }

    fn memory_count(&self, shape: MemoryShape) -> usize {
        let dofs = self.hand.object_degrees_of_freedom().len();
        match shape {
            MemoryShape::PerDof => dofs,
            MemoryShape::PerFinger(count) => count * self.hand.finger_count(),
            MemoryShape::PlannedModel => 2 * dofs,
        }
    }

    fn memory_length(&self) -> usize {
        MEMORY_FIELDS
            .iter()
            .map(|(_, shape)| self.memory_count(*shape))
            .sum()
    }
}

/// The unit of the rate of a coordinate in `unit` ("m" or "rad").
fn rate_unit(unit: &str) -> &'static str {
    if unit == "rad" {
        "rad/s"
    } else {
        "m/s"
    }
}

/// The numbers of one memory field in the controller's serde form, in order.
fn memory_numbers<'a>(
    controller: &'a Value,
    field: &'static str,
    shape: MemoryShape,
) -> Result<Vec<&'a Value>, LoopStateError> {
    let value = controller
        .get(LAW)
        .and_then(|law| law.get(field))
        .ok_or(LoopStateError::MemoryLayout(field))?;
    let data = match shape {
        MemoryShape::PlannedModel => value.get(0).ok_or(LoopStateError::MemoryLayout(field))?,
        MemoryShape::PerDof | MemoryShape::PerFinger(_) => value,
    };
    let mut numbers = Vec::new();
    flatten(data, &mut numbers);
    Ok(numbers)
}

/// [`memory_numbers`], writable.
fn memory_numbers_mut<'a>(
    controller: &'a mut Value,
    field: &'static str,
    shape: MemoryShape,
) -> Result<Vec<&'a mut Value>, LoopStateError> {
    let value = controller
        .get_mut(LAW)
        .and_then(|law| law.get_mut(field))
        .ok_or(LoopStateError::MemoryLayout(field))?;
    let data = match shape {
        MemoryShape::PlannedModel => value
            .get_mut(0)
            .ok_or(LoopStateError::MemoryLayout(field))?,
        MemoryShape::PerDof | MemoryShape::PerFinger(_) => value,
    };
    let mut numbers = Vec::new();
    flatten_mut(data, &mut numbers);
    Ok(numbers)
}

fn flatten<'a>(value: &'a Value, out: &mut Vec<&'a Value>) {
    match value {
        Value::Array(items) => items.iter().for_each(|item| flatten(item, out)),
        other => out.push(other),
    }
}

fn flatten_mut<'a>(value: &'a mut Value, out: &mut Vec<&'a mut Value>) {
    match value {
        Value::Array(items) => items.iter_mut().for_each(|item| flatten_mut(item, out)),
        other => out.push(other),
    }
}

/// Names and units of the plant's state [phi, phi_dot, p_o, q_o, v_o, omega_o, psi] (fingers
/// and joints one-based, as the names want).
fn plant_state_labels(hand: &HandModel, push: &mut impl FnMut(String, &'static str)) {
    for joint in hand.joints() {
        let name = format!("finger[{}].joint[{}].phi", joint.finger, joint.index);
        push(name, joint.unit());
    }
    for joint in hand.joints() {
        let name = format!("finger[{}].joint[{}].phi_dot", joint.finger, joint.index);
        push(name, rate_unit(joint.unit()));
    }
    let vectors: [(&str, &[&str], &'static str); 4] = [
        ("position", &["x", "y", "z"], "m"),
        ("orientation", &["w", "x", "y", "z"], "1"),
        ("velocity", &["x", "y", "z"], "m/s"),
        ("angular_velocity", &["x", "y", "z"], "rad/s"),
    ];
    for (name, axes, unit) in vectors {
        for axis in axes {
            push(format!("object.{name}.{axis}"), unit);
        }
    }
    for finger in 1..=hand.finger_count() {
        push(format!("finger[{finger}].torsion"), "rad");
    }
}

/// Names and units of the controller's memory field `field` of shape `shape` (fingers and
/// components one-based, as the names want).
fn memory_labels(
    hand: &HandModel,
    field: &str,
    shape: MemoryShape,
    push: &mut impl FnMut(String, &'static str),
) {
    let prefix = format!("controller.{field}");
    let dofs = hand.object_degrees_of_freedom();
    match shape {
        MemoryShape::PerDof => {
            for dof in dofs {
                push(format!("{prefix}.{}", dof.name()), rate_unit(dof.unit()));
            }
        }
        MemoryShape::PerFinger(1) => {
            for i in 1..=hand.finger_count() {
                push(format!("{prefix}[{i}]"), "rad");
            }
        }
        MemoryShape::PerFinger(count) => {
            for i in 1..=hand.finger_count() {
                for k in 1..=count {
                    let unit = if k == 4 { "rad/s" } else { "m/s" };
                    push(format!("{prefix}[{i}][{k}]"), unit);
                }
            }
        }
        MemoryShape::PlannedModel => {
            for dof in dofs {
                let unit = if dof.is_rotation() { "N.m" } else { "N" };
                push(format!("{prefix}.wrench.{}", dof.name()), unit);
            }
            for dof in dofs {
                let unit = if dof.is_rotation() { "N.m/s" } else { "N/s" };
                push(format!("{prefix}.rate.{}", dof.name()), unit);
            }
        }
    }
}
