//! The general plant's time stepping with the torques held (zero-order hold): Dormand-Prince
//! 5(4) steps under the hand's error tolerance, or classic RK4 in fixed substeps; the contact
//! set is frozen within a step, and a change that the end of a step implies is located by
//! bisection of the step length to 2^-20 of it, the rest of the period running with the new
//! set.

use super::data::{ContactSet, HandData, Layout, Stages, Stepper};
use super::equations::{dynamics, write_rate};
use super::stages::error_norm;
use crate::general::error::{ensure_length, GeneralError};
use crate::general::hand::HandModel;
use crate::general::integrator::{Integrator, Tableau, CLASSIC_RK4, DORMAND_PRINCE};
use crate::general::terms::HandTerms;

/// Bisection steps that locate a contact change inside a step (2^-20 of it).
const BISECTIONS: usize = 20;
/// Contact changes located in one call of [`HandData::advance`] before the rest runs with the
/// state's set (a chattering contact cannot stall the plant).
const MAX_EVENTS_PER_STEP: usize = 64;
/// The adaptive step never shrinks below this share of the control period, and a control
/// period takes at most this many steps: a solution that needs more is blowing up.
const SMALLEST_STEP: f64 = 1e-9;
const MAX_STEPS_PER_PERIOD: f64 = 4096.0;

impl Stepper {
    /// The integrator for `hand`'s plant, starting with the step length T_c.
    pub(super) fn new(hand: &HandModel) -> Stepper {
        Stepper {
            step_size: hand.control_period(),
            reuse_first_stage: false,
            first_stage_torques: vec![0.0; hand.joint_count()],
            stages: Stages::new(hand, HandTerms::new(hand)),
        }
    }

    /// The state changed from outside the integrator: the next step evaluates its first stage.
    pub(super) fn forget_first_stage(&mut self) {
        self.reuse_first_stage = false;
    }

    /// k[0] <- the rate at the state from its `terms`, with `torques` held and the terms'
    /// contact forces; it is the next step's first stage.
    pub(super) fn rate_at_state(
        &mut self,
        hand: &HandModel,
        (layout, values): (Layout, &[f64]),
        terms: &HandTerms,
        torques: &[f64],
    ) -> &[f64] {
        let stages = &mut self.stages;
        dynamics(
            hand,
            terms,
            torques,
            &mut stages.accelerations,
            &mut stages.object_acceleration,
        );
        write_rate(
            layout,
            terms,
            values,
            &stages.accelerations,
            &stages.object_acceleration,
            stages.k[0].as_mut_slice(),
        );
        self.reuse_first_stage = true;
        self.first_stage_torques.copy_from_slice(torques);
        stages.k[0].as_slice()
    }
}

/// Where an adaptive integration over a duration stands: what is left of it (s), the contact
/// changes located so far and the steps still allowed.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Progress {
    duration: f64,
    pub(crate) remaining: f64,
    events: usize,
    budget: u64,
    tolerance: f64,
}

impl Progress {
    /// Nothing done of `duration` (s) yet, each step's error within `tolerance`.
    pub(crate) fn new(hand: &HandModel, duration: f64, tolerance: f64) -> Progress {
        Progress {
            duration,
            remaining: duration,
            events: 0,
            budget: (MAX_STEPS_PER_PERIOD * (duration / hand.control_period()).max(1.0)) as u64,
            tolerance,
        }
    }

    /// The next step's length (s) from the step size `step_size` (s), and whether the end of
    /// the duration clipped it; an error once the steps' budget is spent. `time` (s) is the
    /// plant's at the start of the duration.
    pub(crate) fn next_step(
        &mut self,
        step_size: f64,
        time: f64,
    ) -> Result<(f64, bool), GeneralError> {
        self.budget = self.budget.saturating_sub(1);
        if self.budget == 0 {
            return Err(self.diverged(time));
        }
        let clipped = step_size >= self.remaining;
        Ok((if clipped { self.remaining } else { step_size }, clipped))
    }

    /// What the error estimate `error` (in units of the tolerance) of the step of length `h`
    /// (clipped or not, see [`Progress::next_step`]) that advanced `advanced` seconds decides:
    /// the next step size in `step_size` (s), and an error when a rejected step would shrink
    /// below the smallest.
    pub(crate) fn conclude(
        &mut self,
        hand: &HandModel,
        (h, clipped): (f64, bool),
        (error, advanced): (f64, f64),
        (step_size, time): (&mut f64, f64),
    ) -> Result<(), GeneralError> {
        let exponent = -1.0 / DORMAND_PRINCE.order;
        let factor = if error.is_finite() {
            (0.9 * error.max(1e-12).powf(exponent)).clamp(0.2, 5.0)
        } else {
            0.2
        };
        if error <= 1.0 {
            self.remaining -= advanced;
            let proposal = (h * factor).min(hand.control_period());
            // The last sliver of a period does not shrink the step of the next.
            *step_size = if clipped {
                proposal.max(step_size.min(hand.control_period()))
            } else {
                proposal
            };
        } else {
            // Rejected (or NaN): the state is unchanged; retry shorter.
            *step_size = h * factor;
            if *step_size < SMALLEST_STEP * hand.control_period() {
                return Err(self.diverged(time));
            }
        }
        Ok(())
    }

    /// Each step's error bound.
    pub(crate) fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// The error of a plant that diverged at this point, `time` (s) its time at the start.
    fn diverged(&self, time: f64) -> GeneralError {
        GeneralError::Diverged {
            time: time + self.duration - self.remaining,
        }
    }
}

impl HandData {
    /// Advances `duration` seconds (>= 0) with the joint torques held (N m for revolute, N for
    /// prismatic joints): adaptive steps under the hand's tolerance, or RK4 steps of at most
    /// T_c / substeps.
    pub fn advance(
        &mut self,
        hand: &HandModel,
        joint_torques: &[f64],
        duration: f64,
    ) -> Result<(), GeneralError> {
        self.hold(joint_torques, duration)?;
        match hand.integrator() {
            Integrator::Adaptive { tolerance } => {
                let mut progress = Progress::new(hand, duration, tolerance);
                while progress.remaining > 0.0 {
                    self.adaptive_step(hand, &mut progress)?;
                }
            }
            Integrator::FixedSteps { substeps } => self.fixed_steps(hand, duration, substeps),
        }
        self.conclude_advance(duration)
    }

    /// The start of [`HandData::advance`]: checks `duration` (s) and holds `joint_torques`.
    pub(crate) fn hold(
        &mut self,
        joint_torques: &[f64],
        duration: f64,
    ) -> Result<(), GeneralError> {
        if !(duration.is_finite() && duration >= 0.0) {
            return Err(GeneralError::InvalidDuration(duration));
        }
        ensure_length("joint torques", joint_torques, self.layout.joints)?;
        self.torques.copy_from_slice(joint_torques);
        Ok(())
    }

    /// The end of [`HandData::advance`] over `duration` (s): the time moves on, and a state
    /// that is not finite is an error.
    pub(crate) fn conclude_advance(&mut self, duration: f64) -> Result<(), GeneralError> {
        self.time += duration;
        if !self.state.iter().all(|v| v.is_finite()) {
            return Err(GeneralError::Diverged { time: self.time });
        }
        Ok(())
    }

    /// RK4 steps of at most T_c / `substeps` over `duration` (s).
    fn fixed_steps(&mut self, hand: &HandModel, duration: f64, substeps: usize) {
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
                let (_, advanced) = self.try_step(hand, left, &CLASSIC_RK4, None, &mut events);
                left -= advanced;
                remaining -= advanced;
            }
        }
    }

    /// One Dormand-Prince step of the adaptive integration `progress`: tried at the step
    /// size, then accepted or rejected.
    pub(crate) fn adaptive_step(
        &mut self,
        hand: &HandModel,
        progress: &mut Progress,
    ) -> Result<(), GeneralError> {
        let step = progress.next_step(self.stepper.step_size, self.time)?;
        self.adaptive_step_of(hand, progress, step)
    }

    /// [`HandData::adaptive_step`] once its length `h` (clipped or not) is chosen.
    pub(crate) fn adaptive_step_of(
        &mut self,
        hand: &HandModel,
        progress: &mut Progress,
        (h, clipped): (f64, bool),
    ) -> Result<(), GeneralError> {
        let tolerance = Some(progress.tolerance);
        let outcome = self.try_step(hand, h, &DORMAND_PRINCE, tolerance, &mut progress.events);
        progress.conclude(
            hand,
            (h, clipped),
            outcome,
            (&mut self.stepper.step_size, self.time),
        )
    }

    /// One step of `tableau` over at most `h` from the state with the contact set frozen.
    /// Returns the error estimate in units of the tolerance (0 without one; above 1: rejected,
    /// the state unchanged) and how far the state advanced: `h`, or less when the step's end
    /// implies another contact set, then the set changes where the bisection located it.
    fn try_step(
        &mut self,
        hand: &HandModel,
        h: f64,
        tableau: &Tableau,
        tolerance: Option<f64>,
        events: &mut usize,
    ) -> (f64, f64) {
        self.first_stage(hand);
        self.stages(hand, h, tableau);
        let error = tolerance.map_or(0.0, |tolerance| self.error_estimate(h, tableau, tolerance));
        if error > 1.0 {
            return (error, 0.0);
        }
        if self.stage_implies_the_set() || *events >= MAX_EVENTS_PER_STEP {
            self.accept(hand, tableau);
            return (error, h);
        }
        let advanced = self.locate_contact_change(hand, h, tableau);
        *events += 1;
        self.contact_events += 1;
        (error, advanced)
    }

    /// k_0 = f(state) with the torques now held: the previous step's last stage (shifted to
    /// these torques when they changed), or evaluated from the terms at the state.
    pub(crate) fn first_stage(&mut self, hand: &HandModel) {
        let torques_held = self.torques == self.stepper.first_stage_torques;
        if !self.stepper.reuse_first_stage {
            self.stepper.rate_at_state(
                hand,
                (self.layout, self.state.as_slice()),
                &self.terms,
                &self.torques,
            );
        } else if !torques_held {
            self.shift_first_stage(hand);
        }
    }

    /// The embedded pair's error of the step to `stage`, in units of `tolerance` (RMS over
    /// the state, each component scaled by 1 + its magnitude); 0 for a tableau without one.
    fn error_estimate(&mut self, h: f64, tableau: &Tableau, tolerance: f64) -> f64 {
        let stages = &mut self.stepper.stages;
        if !stages.error_vector(tableau) {
            return 0.0;
        }
        error_norm(
            (h, tolerance),
            stages.estimate.iter().copied(),
            self.state.iter().copied(),
            stages.stage.iter().copied(),
            self.layout.dimension(),
        )
    }

    /// The state moves to the step's end: with its terms and, first same as last, its rate as
    /// the next first stage when it implies the frozen set; else (a chattering contact past
    /// the events' limit) with the set it implies.
    fn accept(&mut self, hand: &HandModel, tableau: &Tableau) {
        std::mem::swap(&mut self.state, &mut self.stepper.stages.stage);
        if self.stage_implies_the_set() {
            std::mem::swap(&mut self.terms, &mut self.stepper.stages.terms);
            self.stepper.stages.k.swap(0, tableau.weights.len());
        } else {
            self.forward(hand, ContactSet::Implied);
        }
    }

    /// The step's end implies another contact set: bisects the largest share of `h` over
    /// which the set holds, moves the state there, takes the set it implies and returns that
    /// share.
    fn locate_contact_change(&mut self, hand: &HandModel, h: f64, tableau: &Tableau) -> f64 {
        let (mut low, mut high) = (0.0, h);
        for _ in 0..BISECTIONS {
            let middle = 0.5 * (low + high);
            self.stages(hand, middle, tableau);
            if self.stage_implies_the_set() {
                low = middle;
            } else {
                high = middle;
            }
        }
        self.stages(hand, high, tableau);
        std::mem::swap(&mut self.state, &mut self.stepper.stages.stage);
        self.forward(hand, ContactSet::Implied);
        high
    }

    /// k_0 <- f(state) with the torques now held, from k_0 at the torques it was evaluated
    /// with: torques enter only each finger's joint accelerations, through I*^-1 (the terms
    /// are at the state).
    fn shift_first_stage(&mut self, hand: &HandModel) {
        let velocity = self.layout.velocity();
        let stepper = &mut self.stepper;
        for (i, finger) in hand.fingers.iter().enumerate() {
            let (start, n) = (finger.first_joint, finger.joint_count());
            let change = &mut stepper.stages.accelerations[start..start + n];
            for (k, value) in change.iter_mut().enumerate() {
                *value = self.torques[start + k] - stepper.first_stage_torques[start + k];
            }
            self.terms.fingers[i].mass_solve(change);
            for (k, value) in change.iter().enumerate() {
                stepper.stages.k[0][velocity + start + k] += value;
            }
        }
        stepper.first_stage_torques.copy_from_slice(&self.torques);
    }

    /// The stages of `tableau` over h from the state (k_0 set): the new state in `stage`, and
    /// f of it, with the frozen set, in k[stages] (its terms in `stage_terms`).
    fn stages(&mut self, hand: &HandModel, h: f64, tableau: &Tableau) {
        self.stepper.stages.run(
            (hand, &mut self.angles),
            (self.layout, &self.state),
            (h, tableau),
            (&self.torques, &self.closed),
        );
    }

    /// Whether the state at the last stage implies the frozen contact set.
    fn stage_implies_the_set(&self) -> bool {
        let terms = &self.stepper.stages.terms;
        (0..self.layout.fingers).all(|i| terms.implied_closed(i) == self.closed[i])
    }
}
