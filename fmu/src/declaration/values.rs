//! Reads and writes a unit's values by typed handle.

use super::variable::{Boolean, Integer, Real, Text};

/// Reads and writes a unit's values by handle; the storage is the instance's value vector and
/// its texts (String values, by value reference).
#[derive(Debug)]
pub struct Values<'a> {
    numbers: &'a mut [f64],
    texts: &'a [String],
}

impl<'a> Values<'a> {
    /// Values over the instance's storage.
    pub fn new(numbers: &'a mut [f64], texts: &'a [String]) -> Values<'a> {
        Values { numbers, texts }
    }

    /// Value of a String variable.
    pub fn text(&self, handle: Text) -> &str {
        &self.texts[handle.0 as usize]
    }

    /// Value of a Real variable.
    pub fn real(&self, handle: Real) -> f64 {
        self.numbers[handle.0 as usize]
    }

    /// Value of an Integer variable.
    pub fn integer(&self, handle: Integer) -> i32 {
        self.numbers[handle.0 as usize] as i32
    }

    /// Value of a Boolean variable.
    pub fn boolean(&self, handle: Boolean) -> bool {
        self.numbers[handle.0 as usize] != 0.0
    }

    /// Writes a Real output.
    pub fn set_real(&mut self, handle: Real, value: f64) {
        self.numbers[handle.0 as usize] = value;
    }

    /// Writes an Integer output.
    pub fn set_integer(&mut self, handle: Integer, value: i32) {
        self.numbers[handle.0 as usize] = value.into();
    }

    /// Writes a Boolean output.
    pub fn set_boolean(&mut self, handle: Boolean, value: bool) {
        self.numbers[handle.0 as usize] = if value { 1.0 } else { 0.0 };
    }
}
