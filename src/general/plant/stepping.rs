//! The general plant's time stepping with the torques held (zero-order hold): Dormand-Prince
//! 5(4) steps under the hand's error tolerance, or classic RK4 in fixed substeps; the contact
//! set is frozen within a step, and a change that the end of a step implies is located by
//! bisection of the step length to 2^-20 of it, the rest of the period running with the new
//! set.

use nalgebra::DVector;

use super::{normalise, GeneralPlant, Source};
use crate::general::error::{ensure_length, GeneralError};
use crate::general::hand::Hand;
use crate::general::integrator::{Integrator, Tableau, CLASSIC_RK4, DORMAND_PRINCE};

/// Bisection steps that locate a contact change inside a step (2^-20 of it).
const BISECTIONS: usize = 20;
/// Contact changes located in one call of [`GeneralPlant::advance`] before the rest runs with the
/// state's set (a chattering contact cannot stall the plant).
const MAX_EVENTS_PER_STEP: usize = 64;
/// The adaptive step never shrinks below this share of the control period, and a control
/// period takes at most this many steps: a solution that needs more is blowing up.
const SMALLEST_STEP: f64 = 1e-9;
const MAX_STEPS_PER_PERIOD: f64 = 4096.0;

impl GeneralPlant {
    /// Advances `duration` seconds (>= 0) with the joint torques held (N m for revolute, N for
    /// prismatic joints): adaptive steps under the hand's tolerance, or RK4 steps of at most
    /// T_c / substeps.
    pub fn advance(
        &mut self,
        hand: &Hand,
        joint_torques: &[f64],
        duration: f64,
    ) -> Result<(), GeneralError> {
        if !(duration.is_finite() && duration >= 0.0) {
            return Err(GeneralError::InvalidDuration(duration));
        }
        ensure_length("joint torques", joint_torques, self.layout.joints)?;
        self.torques.copy_from_slice(joint_torques);
        match hand.integrator() {
            Integrator::Adaptive { tolerance } => {
                self.integrate_adaptive(hand, duration, tolerance)?
            }
            Integrator::FixedSteps { substeps } => {
                let largest = hand.control_period() / substeps as f64;
                // A duration within 1e-9 of a whole number of substeps is that number.
                let count = ((duration / largest) * (1.0 - 1e-9)).ceil().max(0.0) as usize;
                let mut events = 0;
                let mut remaining = duration;
                for index in 0..count {
                    let h = duration / count as f64;
                    let mut left = if index + 1 == count { remaining } else { h };
                    // A step cut short by a contact change continues in the new set.
                    while left > 0.0 {
                        let (_, advanced) =
                            self.try_step(hand, left, &CLASSIC_RK4, None, &mut events);
                        left -= advanced;
                        remaining -= advanced;
                    }
                }
            }
        }
        self.time += duration;
        if !self.state.iter().all(|v| v.is_finite()) {
            return Err(GeneralError::Diverged { time: self.time });
        }
        if !self.work_at_state {
            self.refresh(hand);
        }
        for (i, contact) in self.work.contacts.iter().enumerate() {
            self.forces[i] = contact.force;
        }
        Ok(())
    }

    /// Dormand-Prince steps over `duration`, each step's error estimate within `tolerance`.
    fn integrate_adaptive(
        &mut self,
        hand: &Hand,
        duration: f64,
        tolerance: f64,
    ) -> Result<(), GeneralError> {
        let smallest = SMALLEST_STEP * hand.control_period();
        let exponent = -1.0 / DORMAND_PRINCE.order;
        let mut remaining = duration;
        let mut events = 0;
        let mut budget =
            (MAX_STEPS_PER_PERIOD * (duration / hand.control_period()).max(1.0)) as u64;
        while remaining > 0.0 {
            budget = budget.saturating_sub(1);
            if budget == 0 {
                return Err(GeneralError::Diverged {
                    time: self.time + duration - remaining,
                });
            }
            let clipped = self.step_size >= remaining;
            let h = if clipped { remaining } else { self.step_size };
            let (error, advanced) =
                self.try_step(hand, h, &DORMAND_PRINCE, Some(tolerance), &mut events);
            let factor = if error.is_finite() {
                (0.9 * error.max(1e-12).powf(exponent)).clamp(0.2, 5.0)
            } else {
                0.2
            };
            if error <= 1.0 {
                remaining -= advanced;
                let proposal = (h * factor).min(hand.control_period());
                // The last sliver of a period does not shrink the step of the next.
                self.step_size = if clipped {
                    proposal.max(self.step_size.min(hand.control_period()))
                } else {
                    proposal
                };
            } else {
                // Rejected (or NaN): the state is unchanged; retry shorter.
                self.step_size = h * factor;
                if self.step_size < smallest {
                    return Err(GeneralError::Diverged {
                        time: self.time + duration - remaining,
                    });
                }
            }
        }
        Ok(())
    }
    /// One step of `tableau` over at most `h` from the state with the contact set frozen.
    /// Returns the error estimate in units of the tolerance (0 without one; above 1: rejected,
    /// the state unchanged) and how far the state advanced: `h`, or less when the step's end
    /// implies another contact set, then the set changes where the bisection located it.
    fn try_step(
        &mut self,
        hand: &Hand,
        h: f64,
        tableau: &Tableau,
        tolerance: Option<f64>,
        events: &mut usize,
    ) -> (f64, f64) {
        // k_0 = f(state): the previous step's last stage (shifted to the torques now held), or
        // the kinematics of the previous step's end, when they are at hand.
        let torques_held = self.torques == self.rate_torques;
        if self.rate_at_state && (torques_held || self.work_at_state) {
            if !torques_held {
                self.shift_first_rate(hand);
            }
        } else {
            let mut first = std::mem::replace(&mut self.k[0], DVector::zeros(0));
            if self.work_at_state {
                self.rate_from_work(hand, Source::State, &mut first);
            } else {
                self.stage.copy_from(&self.state);
                self.derivative(hand, &mut first);
                self.work_at_state = true;
            }
            self.k[0] = first;
            self.rate_at_state = true;
            self.rate_torques.copy_from_slice(&self.torques);
        }
        self.stages(hand, h, tableau);
        let error = match (tolerance, tableau.error) {
            (Some(tolerance), Some((weights, last))) => {
                let stages = tableau.weights.len();
                self.estimate.copy_from(&self.k[stages]);
                self.estimate.scale_mut(last);
                for (r, &weight) in weights.iter().enumerate() {
                    if weight != 0.0 {
                        self.estimate.axpy(weight, &self.k[r], 1.0);
                    }
                }
                let sum: f64 = self
                    .estimate
                    .iter()
                    .zip(self.state.iter().zip(self.stage.iter()))
                    .map(|(estimate, (old, new))| {
                        let scale = tolerance * (1.0 + old.abs().max(new.abs()));
                        (h * estimate / scale).powi(2)
                    })
                    .sum();
                (sum / self.layout.dimension() as f64).sqrt()
            }
            _ => 0.0,
        };
        self.work_at_state = false;
        let accepted = error <= 1.0;
        if !accepted {
            return (error, 0.0);
        }
        if self.implied_set_matches(hand) || *events >= MAX_EVENTS_PER_STEP {
            std::mem::swap(&mut self.state, &mut self.stage);
            if self.implied_set_matches(hand) {
                self.work_at_state = true;
                // First same as last: f(new state) is the next step's k_0.
                self.k.swap(0, tableau.weights.len());
            } else {
                self.refresh(hand);
            }
            return (error, h);
        }
        // Largest share of h over which the set is unchanged.
        let (mut low, mut high) = (0.0, h);
        for _ in 0..BISECTIONS {
            let middle = 0.5 * (low + high);
            self.stages(hand, middle, tableau);
            if self.implied_set_matches(hand) {
                low = middle;
            } else {
                high = middle;
            }
        }
        self.stages(hand, high, tableau);
        std::mem::swap(&mut self.state, &mut self.stage);
        self.refresh(hand);
        *events += 1;
        self.contact_events += 1;
        (error, high)
    }

    /// k_0 <- f(state) with the torques now held, from k_0 at `rate_torques`: torques enter
    /// only each finger's joint accelerations, through I*^-1 (the workspace is at the state).
    fn shift_first_rate(&mut self, hand: &Hand) {
        let velocity = self.layout.velocity();
        for (i, finger) in hand.fingers.iter().enumerate() {
            let (start, n) = (finger.first_joint, finger.joint_count());
            let change = &mut self.accelerations[start..start + n];
            for (k, value) in change.iter_mut().enumerate() {
                *value = self.torques[start + k] - self.rate_torques[start + k];
            }
            self.work.fingers[i].mass_solve(change);
            for (k, value) in change.iter().enumerate() {
                self.k[0][velocity + start + k] += value;
            }
        }
        self.rate_torques.copy_from_slice(&self.torques);
    }

    /// The stages of `tableau` over h from the state (k_0 set): the new state in `stage`, and
    /// f of it, with the frozen set, in k[stages] (its kinematics stay in `work`).
    fn stages(&mut self, hand: &Hand, h: f64, tableau: &Tableau) {
        let count = tableau.weights.len();
        for stage in 1..=count {
            let coefficients = if stage < count {
                tableau.nodes[stage]
            } else {
                tableau.weights
            };
            self.stage.copy_from(&self.state);
            for (r, &coefficient) in coefficients.iter().enumerate() {
                if coefficient != 0.0 {
                    self.stage.axpy(h * coefficient, &self.k[r], 1.0);
                }
            }
            normalise(self.stage.as_mut_slice(), self.layout);
            let mut derivative = std::mem::replace(&mut self.k[stage], DVector::zeros(0));
            self.derivative(hand, &mut derivative);
            self.k[stage] = derivative;
        }
    }

    /// Whether the state whose kinematics `work` holds implies the frozen contact set.
    fn implied_set_matches(&self, hand: &Hand) -> bool {
        (0..self.layout.fingers).all(|i| self.work.implied_closed(hand, i) == self.closed[i])
    }
}
