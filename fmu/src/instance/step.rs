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

/// A step as fmi2DoStep asks for it, with the scale its continuity is judged at.
#[derive(Clone, Copy)]
struct Request {
    /// currentCommunicationPoint (s).
    from: f64,
    /// communicationStepSize (s).
    step: f64,
    /// The tolerance of the continuity and stop-time checks (s).
    tolerance: f64,
}

/// communicationStepSize is finite and positive.
fn check_positive(step: f64) -> CallResult {
    if !(step.is_finite() && step > 0.0) {
        return Err(format!("communicationStepSize {step} must be finite and > 0").into());
    }
    Ok(())
}

/// The step's end, which must differ from its start (the time's resolution).
fn check_advances(request: Request) -> CallResult<f64> {
    let end = request.from + request.step;
    if end == request.from {
        return Err(format!(
            "communicationStepSize {} s does not advance the time {end} s (below its \
             resolution)",
            request.step
        )
        .into());
    }
    Ok(end)
}

impl Instance {
    /// fmi2DoStep: the step must be positive, continue the last one, lie within the unit's
    /// step limits, advance the time and not pass the stop time (docs/fmi.md, "Steps"); then
    /// the unit advances.
    pub fn do_step(&mut self, current_communication_point: f64, step: f64) -> CallResult {
        check_positive(step)?;
        let limits = self.state.step_limits();
        let request = self.request(current_communication_point, step, limits);
        self.check_continuity(request)?;
        if let Some(limits) = limits {
            self.check_limits(request, limits)?;
        }
        let end = check_advances(request)?;
        self.check_stop_time(request, end)?;
        self.advance(request, end)
    }

    /// The request with its tolerance: a unit without limits takes one period per step, so
    /// the step is its scale.
    fn request(&self, from: f64, step: f64, limits: Option<StepLimits>) -> Request {
        let scale = limits.map_or(step, |limits| limits.period);
        Request {
            from,
            step,
            tolerance: CONTINUITY_TOLERANCE * scale + 2.0 * unit_in_last_place(self.time),
        }
    }

    /// The step starts where the last one ended.
    fn check_continuity(&self, request: Request) -> CallResult {
        let Request {
            from, tolerance, ..
        } = request;
        let gap = (from - self.time).abs();
        if gap.is_nan() || gap > tolerance {
            return Err(format!(
                "currentCommunicationPoint {from} does not continue the last step, which ended \
                 at {} (tolerance {tolerance:e} s)",
                self.time
            )
            .into());
        }
        Ok(())
    }

    /// The step is no shorter than the unit's shortest and no longer than its longest, and
    /// ends within 2^52 periods of the start.
    fn check_limits(&self, request: Request, limits: StepLimits) -> CallResult {
        let Request { from, step, .. } = request;
        let StepLimits {
            period,
            max_periods,
        } = limits;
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
        let since_start = from + step - self.start_time;
        if since_start > LATEST_TIME_IN_PERIODS * period {
            return Err(format!(
                "the step ends {since_start:e} s after the start time, beyond 2^52 control \
                 periods of {period} s"
            )
            .into());
        }
        Ok(())
    }

    /// The step ends no later than the stop time, if one was set.
    fn check_stop_time(&self, request: Request, end: f64) -> CallResult {
        match self.stop_time {
            Some(stop) if end > stop + request.tolerance => {
                Err(format!("the step to {end} passes the stop time {stop}").into())
            }
            _ => Ok(()),
        }
    }

    /// The unit's step to `end`; the outputs change even when it fails (a unit reports why in
    /// them).
    fn advance(&mut self, request: Request, end: f64) -> CallResult {
        let outcome = self.with_hooks("steps", request.from, |hooks| hooks.step(request.step))?;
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
