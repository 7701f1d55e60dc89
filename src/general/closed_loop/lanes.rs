//! Closed loops run L at a time: their plants advance together through
//! [`advance_in_lanes`], then each loop takes its own sample (its controller and task per
//! lane). A lane whose run ends (its last period, or an error such as a divergence) takes the
//! next run of the queue at once, so that no run waits for another.

use super::GeneralClosedLoop;
use crate::general::dispatch::instruction_set;
use crate::general::dispatch::run_widest;
use crate::general::dispatch::InstructionSet;
use crate::general::dispatch::LaneKernel;
use crate::general::error::GeneralError;
// One path per item: the module graph (scripts/check-module-graph) reads the item's file.
use crate::general::lanes::advance_in_lanes;
use crate::general::lanes::LaneRun;

/// How many runs a thread advances together (`softfinger sweep --lanes`) in [`run_all`]. Every
/// run's results are bit for bit those of the scalar path ([`LaneCount::One`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LaneCount {
    /// One run at a time: the scalar closed loop.
    One,
    /// Two runs.
    Two,
    /// Four runs (four doubles make one AVX2 register).
    Four,
    /// Eight runs.
    Eight,
}

/// The fewest joints on a finger for which lanes pay: the spatial hand's three-joint fingers
/// swept 1.07-1.1x faster in four dispatched AVX2 lanes, the planar hand's two-joint fingers
/// alike, the paper's one-joint fingers 0.75x (docs/performance.md).
const JOINTS_FOR_LANES: usize = 3;

impl LaneCount {
    /// The lane count a sweep of hands like `hand` takes unless told: four where the CPU has
    /// AVX2 (the lanes then use its instructions) and every finger has at least
    /// `JOINTS_FOR_LANES` joints, else one (on SSE2, four lanes measured about 10 % slower).
    pub fn for_hand(finger_joint_counts: impl IntoIterator<Item = usize>) -> LaneCount {
        let wide = matches!(instruction_set(), Ok(set) if set >= InstructionSet::Avx2Fma);
        let mut joints = finger_joint_counts.into_iter().peekable();
        let long_fingers = joints.peek().is_some() && joints.all(|count| count >= JOINTS_FOR_LANES);
        if wide && long_fingers {
            LaneCount::Four
        } else {
            LaneCount::One
        }
    }

    /// The lane counts there are, as numbers.
    pub const ALLOWED: [usize; 4] = [1, 2, 4, 8];

    /// The lane count `count`, or an error naming the allowed ones.
    pub fn new(count: usize) -> Result<LaneCount, String> {
        match count {
            1 => Ok(LaneCount::One),
            2 => Ok(LaneCount::Two),
            4 => Ok(LaneCount::Four),
            8 => Ok(LaneCount::Eight),
            _ => Err(format!("{count} lanes: use 1, 2, 4 or 8")),
        }
    }

    /// The number of lanes.
    pub fn count(self) -> usize {
        match self {
            LaneCount::One => 1,
            LaneCount::Two => 2,
            LaneCount::Four => 4,
            LaneCount::Eight => 8,
        }
    }
}

/// A run that the lanes carry: its closed loop and what it makes of every period.
pub trait LanedRun {
    /// The run's closed loop.
    fn closed_loop(&mut self) -> &mut GeneralClosedLoop;

    /// Whether the run needs another control period.
    fn is_running(&self) -> bool;

    /// One period's outcome: `Ok` once the loop has taken its next sample, else why the
    /// period failed (the run then ends: it is not advanced again).
    fn period_ended(&mut self, outcome: Result<(), GeneralError>);
}

/// Runs `run` to its end alone, one [`GeneralClosedLoop::step`] per period: the scalar path.
pub fn run_alone<Run: LanedRun>(run: &mut Run) {
    while run.is_running() {
        let outcome = run.closed_loop().step();
        let failed = outcome.is_err();
        run.period_ended(outcome);
        if failed {
            break;
        }
    }
}

/// Runs every run of `queue` to its end, `lanes` at a time ([`run_in_lanes`]; one lane:
/// [`run_alone`], the scalar path), and hands each to `finish` as it ends.
pub fn run_all<Run: LanedRun>(
    lanes: LaneCount,
    queue: impl IntoIterator<Item = Run>,
    mut finish: impl FnMut(Run),
) {
    match lanes {
        LaneCount::One => queue.into_iter().for_each(|mut run| {
            run_alone(&mut run);
            finish(run);
        }),
        LaneCount::Two => run_in_lanes::<2, _>(queue, finish),
        LaneCount::Four => run_in_lanes::<4, _>(queue, finish),
        LaneCount::Eight => run_in_lanes::<8, _>(queue, finish),
    }
}

/// Runs every run of `queue` to its end, up to `L` at a time, and hands each to `finish` as
/// it ends (not in queue order). Each run's periods are bit for bit those of [`run_alone`]: the
/// lanes only advance the plants together. The runs of one call advance by their first lane's
/// control period; a lane whose hand has another period waits a turn (the lanes rotate), so
/// runs of different periods are correct, only slower.
pub fn run_in_lanes<const L: usize, Run: LanedRun>(
    queue: impl IntoIterator<Item = Run>,
    mut finish: impl FnMut(Run),
) {
    let mut queue = queue.into_iter();
    let mut lanes: Vec<Run> = Vec::with_capacity(L);
    let mut buffer: Vec<LaneRun<'static>> = Vec::with_capacity(L);
    loop {
        refill(&mut lanes, L, &mut queue, &mut finish);
        if lanes.is_empty() {
            return;
        }
        let (ended, waited) = one_period::<L, Run>(&mut lanes, &mut buffer);
        // From the back, so that swap_remove only moves lanes already visited.
        for lane in (0..lanes.len()).rev() {
            if ended[lane] {
                finish(lanes.swap_remove(lane));
            }
        }
        if waited {
            lanes.rotate_left(1);
        }
    }
}

/// One control period of the lanes (at least one): the plants of the first lane's control
/// period advance together, then each of those loops takes its sample. Returns which lanes'
/// runs have ended, and whether a lane waited (its hand has another period).
fn one_period<const L: usize, Run: LanedRun>(
    lanes: &mut [Run],
    buffer: &mut Vec<LaneRun<'static>>,
) -> ([bool; L], bool) {
    let period = lanes[0].closed_loop().hand().control_period();
    let occupied = lanes.len();
    let mut advanced = [false; L];
    let mut runs = recycle(std::mem::take(buffer));
    for (lane, run) in lanes.iter_mut().enumerate() {
        let closed_loop = run.closed_loop();
        advanced[lane] = closed_loop.hand().control_period() == period;
        if advanced[lane] {
            runs.push(closed_loop.lane_run());
        }
    }
    let waited = runs.len() < occupied;
    let results = advance_dispatched::<L>(&mut runs, period);
    *buffer = recycle(runs);
    let mut ended = [false; L];
    let advanced_lanes = lanes
        .iter_mut()
        .enumerate()
        .filter(|(lane, _)| advanced[*lane]);
    for ((lane, run), result) in advanced_lanes.zip(results) {
        let outcome = result.and_then(|()| run.closed_loop().sample_after_advance());
        ended[lane] = outcome.is_err();
        run.period_ended(outcome);
        ended[lane] |= !run.is_running();
    }
    (ended, waited)
}

/// [`advance_in_lanes`] at `L` lanes, compiled with the widest instruction set this CPU has
/// ([`run_widest`]); when `SOFTFINGER_LANES_ISA` names an unusable set, every run's result
/// is that error (no plant touched).
fn advance_dispatched<const L: usize>(
    runs: &mut [LaneRun<'_>],
    duration: f64,
) -> [Result<(), GeneralError>; L] {
    run_widest(AdvanceKept::<L> { runs, duration })
        .unwrap_or_else(|error| std::array::from_fn(|_| Err(error.clone())))
}

/// A [`LaneKernel`] that keeps the user's lane count `L` at every instruction set: its
/// `run::<W>` ignores the set's width `W`, so only the instructions change, never the lanes.
struct AdvanceKept<'r, 'a, const L: usize> {
    /// The runs to advance (1 to L).
    runs: &'r mut [LaneRun<'a>],
    /// How long they advance (s).
    duration: f64,
}

impl<const L: usize> LaneKernel for AdvanceKept<'_, '_, L> {
    type Output = [Result<(), GeneralError>; L];

    #[inline(always)]
    fn run<const W: usize>(self) -> Self::Output {
        advance_in_lanes::<L>(self.runs, self.duration)
    }
}

/// Fills `lanes` up to `width` runs from `queue`; a run that needs no period is finished at once.
fn refill<Run: LanedRun>(
    lanes: &mut Vec<Run>,
    width: usize,
    queue: &mut impl Iterator<Item = Run>,
    finish: &mut impl FnMut(Run),
) {
    while lanes.len() < width {
        let Some(run) = queue.next() else {
            return;
        };
        if run.is_running() {
            lanes.push(run);
        } else {
            finish(run);
        }
    }
}

/// An empty vector in `buffer`'s allocation, for lane runs of another borrow: std's in-place
/// collect keeps the allocation (same element type), so a period allocates nothing.
// filter_map, not filter: the element type changes (its borrow), which is the point.
#[allow(clippy::unnecessary_filter_map)]
fn recycle<'to>(mut buffer: Vec<LaneRun<'_>>) -> Vec<LaneRun<'to>> {
    buffer.clear();
    buffer.into_iter().filter_map(|_| None).collect()
}

#[cfg(test)]
mod tests {
    use super::LaneCount;
    use crate::general::dispatch::{instruction_set, InstructionSet};

    #[test]
    fn lanes_are_the_default_only_for_long_fingers_on_a_wide_instruction_set() {
        let wide = matches!(instruction_set(), Ok(set) if set >= InstructionSet::Avx2Fma);
        let spatial = if wide {
            LaneCount::Four
        } else {
            LaneCount::One
        };
        assert_eq!(LaneCount::for_hand([3, 3, 3]), spatial);
        assert_eq!(LaneCount::for_hand([4, 4, 4, 4]), spatial);
        assert_eq!(
            LaneCount::for_hand([2, 2, 2]),
            LaneCount::One,
            "planar fingers"
        );
        assert_eq!(
            LaneCount::for_hand([1, 1]),
            LaneCount::One,
            "the paper's hand"
        );
        assert_eq!(
            LaneCount::for_hand([3, 1]),
            LaneCount::One,
            "one short finger"
        );
        assert_eq!(LaneCount::for_hand([]), LaneCount::One, "no finger");
    }
}
