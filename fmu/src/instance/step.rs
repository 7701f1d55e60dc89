//! Co-Simulation steps of an instance: the rules a step must follow (docs/fmi.md, "Steps")
//! before the unit advances.

use super::{CallResult, Failure, Instance};
use crate::unit::{
    StepLimits, StepOutcome, CONTINUITY_TOLERANCE, LATEST_TIME_IN_PERIODS, SHORTEST_STEP,
};

/// The distance from `time` to the next larger floating-point number (s).
fn unit_in_last_place(time: f64) -> f64 {
    let magnitude = time.abs();
    f64::from_bits(magnitude.to_bits() + 1) - magnitude
}

impl Instance {
    /// fmi2DoStep: the step must continue the last one, be positive, lie within the unit's
    /// step limits and not pass the stop time (docs/fmi.md, "Steps").
    pub fn do_step(&mut self, current_communication_point: f64, step: f64) -> CallResult {
        if !(step.is_finite() && step > 0.0) {
            return Err(format!("communicationStepSize {step} must be finite and > 0").into());
        }
        let limits = self.state.step_limits();
        // A unit without limits takes one period per step: the step is its scale.
        let scale = limits.map_or(step, |limits| limits.period);
        let tolerance = CONTINUITY_TOLERANCE * scale + 2.0 * unit_in_last_place(self.time);
        let gap = (current_communication_point - self.time).abs();
        if gap.is_nan() || gap > tolerance {
            return Err(format!(
                "currentCommunicationPoint {current_communication_point} does not continue the \
                 last step, which ended at {} (tolerance {tolerance:e} s)",
                self.time
            )
            .into());
        }
        if let Some(StepLimits {
            period,
            max_periods,
        }) = limits
        {
            let shortest = SHORTEST_STEP * period;
            if step < shortest {
                return Err(format!(
                    "communicationStepSize {step} s is below the shortest step, {SHORTEST_STEP:e} \
                     control periods ({shortest:e} s)"
                )
                .into());
            }
            if let Some(max_periods) = max_periods {
                let longest = max_periods as f64 * period;
                if step > longest + CONTINUITY_TOLERANCE * period {
                    return Err(format!(
                        "communicationStepSize {step} s exceeds the longest step, {max_periods} \
                         control periods of {period} s ({longest} s); split it into several steps"
                    )
                    .into());
                }
            }
            let since_start = current_communication_point + step - self.start_time;
            if since_start > LATEST_TIME_IN_PERIODS * period {
                return Err(format!(
                    "the step ends {since_start:e} s after the start time, beyond 2^52 control \
                     periods of {period} s"
                )
                .into());
            }
        }
        let end = current_communication_point + step;
        if end == current_communication_point {
            return Err(format!(
                "communicationStepSize {step} s does not advance the time {end} s (below its \
                 resolution)"
            )
            .into());
        }
        if let Some(stop) = self.stop_time {
            if end > stop + tolerance {
                return Err(format!("the step to {end} passes the stop time {stop}").into());
            }
        }
        let outcome = self.state.step(
            &mut self.values,
            &self.texts,
            current_communication_point - self.start_time,
            step,
        );
        // The outputs change even when the step fails (a unit reports why in them).
        self.outputs_current = false;
        match outcome.map_err(Failure)? {
            StepOutcome::Completed => self.time = end,
            StepOutcome::Terminate(reason) => {
                self.terminated = true;
                self.discarded = Some(reason);
            }
        }
        Ok(())
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the end of the last step (s).
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }
}
