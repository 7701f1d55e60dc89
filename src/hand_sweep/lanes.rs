//! A hand sweep's runs, L at a time on every thread: each thread takes the next run of the
//! sweep as soon as one of its lanes is free (a run ended or diverged), so that neither a
//! thread nor a lane waits for a slow or short run.

use std::ops::Range;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use super::{GraspAccumulator, HandRunResult, HandSweep, HandSweepError};
use crate::general::{
    run_all, run_alone, GeneralClosedLoop, GeneralError, HandModel, LaneCount, LanedRun,
};

/// One run under way: its closed loop, its metrics so far and the periods it has left.
struct HandRun {
    run: usize,
    closed_loop: GeneralClosedLoop,
    accumulator: GraspAccumulator,
    periods_left: u64,
    /// Why a period failed, other than a divergence (which is a result).
    failure: Option<GeneralError>,
}

impl LanedRun for HandRun {
    fn closed_loop(&mut self) -> &mut GeneralClosedLoop {
        &mut self.closed_loop
    }

    fn is_running(&self) -> bool {
        self.periods_left > 0
    }

    fn period_ended(&mut self, outcome: Result<(), GeneralError>) {
        self.periods_left -= 1;
        match outcome {
            Ok(()) => self.accumulator.add(&self.closed_loop),
            Err(GeneralError::Diverged { time }) => {
                self.accumulator.metrics.diverged_at = Some(time);
            }
            Err(error) => self.failure = Some(error),
        }
    }
}

/// The error of the lowest-numbered run that failed, shared by the threads of a sweep.
#[derive(Default)]
struct FirstError(Mutex<Option<(usize, HandSweepError)>>);

impl FirstError {
    fn keep(&self, run: usize, error: HandSweepError) {
        let mut first = self
            .0
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        if first.as_ref().is_none_or(|(kept, _)| run < *kept) {
            *first = Some((run, error));
        }
    }

    fn is_set(&self) -> bool {
        self.0
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
            .is_some()
    }

    /// `results` in run order, or the first error.
    fn or_results(
        self,
        mut results: Vec<HandRunResult>,
    ) -> Result<Vec<HandRunResult>, HandSweepError> {
        match self
            .0
            .into_inner()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
        {
            Some((_, error)) => Err(error),
            None => {
                results.sort_by_key(|result| result.run);
                Ok(results)
            }
        }
    }
}

impl HandSweep {
    /// One run's loop at t = 0 with its first sample taken.
    fn start(&self, run: usize) -> Result<HandRun, HandSweepError> {
        let description = self.description(run)?;
        let failure = |error: &dyn std::fmt::Display| self.run_error(run, error.to_string());
        let hand = HandModel::new(&description).map_err(|error| failure(&error))?;
        let closed_loop = GeneralClosedLoop::new(&hand).map_err(|error| failure(&error))?;
        let mut accumulator = GraspAccumulator::new(&hand);
        accumulator.add(&closed_loop);
        Ok(HandRun {
            run,
            periods_left: (self.t_stop / hand.control_period()).round() as u64,
            closed_loop,
            accumulator,
            failure: None,
        })
    }

    /// The result of a run that has ended.
    fn end(&self, hand_run: HandRun) -> Result<HandRunResult, HandSweepError> {
        if let Some(error) = hand_run.failure {
            return Err(self.run_error(hand_run.run, error.to_string()));
        }
        Ok(HandRunResult {
            run: hand_run.run,
            values: self.plan.runs[hand_run.run].clone(),
            metrics: hand_run.accumulator.metrics,
        })
    }

    /// Runs one run's task to `t_stop` alone (the scalar path). A diverged integration is a
    /// result (its time is in the metrics), not an error.
    pub fn simulate(&self, run: usize) -> Result<HandRunResult, HandSweepError> {
        let mut hand_run = self.start(run)?;
        run_alone(&mut hand_run);
        self.end(hand_run)
    }

    /// The lanes this sweep takes unless told ([`LaneCount::for_hand`] of its base hand).
    pub fn default_lanes(&self) -> LaneCount {
        LaneCount::for_hand(self.base.fingers.iter().map(|finger| finger.joints.len()))
    }

    /// Simulates every run on all cores (rayon), `lanes` runs at a time on each thread;
    /// `progress` is called once per finished run. The results come back in run order.
    pub fn simulate_all(
        &self,
        lanes: LaneCount,
        progress: impl Fn() + Sync,
    ) -> Result<Vec<HandRunResult>, HandSweepError> {
        let count = self.plan.runs.len();
        let next = AtomicUsize::new(0);
        let errors = FirstError::default();
        let per_thread = rayon::broadcast(|_| {
            let runs = std::iter::from_fn(|| Some(next.fetch_add(1, Ordering::Relaxed)));
            self.run_queue(
                lanes,
                runs.take_while(|&run| run < count),
                &errors,
                &progress,
            )
        });
        errors.or_results(per_thread.concat())
    }

    /// Simulates the runs `runs` in this thread, `lanes` at a time (a Dask worker's chunk);
    /// `progress` is called once per finished run. The results come back in run order.
    pub fn simulate_in_lanes(
        &self,
        lanes: LaneCount,
        runs: Range<usize>,
        progress: impl Fn(),
    ) -> Result<Vec<HandRunResult>, HandSweepError> {
        let errors = FirstError::default();
        let results = self.run_queue(lanes, runs, &errors, &progress);
        errors.or_results(results)
    }

    /// Runs the runs `runs` yields in lanes in this thread, until they end or one fails.
    fn run_queue(
        &self,
        lanes: LaneCount,
        runs: impl Iterator<Item = usize>,
        errors: &FirstError,
        progress: &impl Fn(),
    ) -> Vec<HandRunResult> {
        let queue = runs
            .take_while(|_| !errors.is_set())
            .filter_map(|run| match self.start(run) {
                Ok(hand_run) => Some(hand_run),
                Err(error) => {
                    errors.keep(run, error);
                    progress();
                    None
                }
            });
        let mut results = Vec::new();
        let finish = |hand_run: HandRun| {
            let run = hand_run.run;
            match self.end(hand_run) {
                Ok(result) => results.push(result),
                Err(error) => errors.keep(run, error),
            }
            progress();
        };
        run_all(lanes, queue, finish);
        results
    }
}
