//! Several runs' plants advanced together: their Dormand-Prince stages evaluated in lanes
//! (lockstep stages, one lane per run), each run keeping its own step size, its own error
//! estimate and its own accept/reject decision exactly as `HandData::advance` takes them (the
//! same functions, `Progress` and `error_norm`), so that every run ends bit for bit where its
//! scalar `advance` would. A lane whose step end implies another contact set goes on in
//! scalar on its own plant from that step; runs whose hands cannot share the lanes, or that
//! integrate in fixed RK4 steps, are advanced one by one.

use nalgebra::DVector;

use super::values::{LaneMask, Lanes};
use crate::general::error::GeneralError;
use crate::general::hand::HandModel;
use crate::general::integrator::{Integrator, DORMAND_PRINCE};
use crate::general::kinematics::{FingerAngles, VelocityTerms, UNSET_ANGLES};
use crate::general::plant::{configure, error_norm, HandData, Layout, Progress, Stages};
use crate::general::terms::{ContactTerms, HandTerms, PlantConstants};

/// One run's plant, as the lanes advance it: its hand, its data and the joint torques held
/// (N m for revolute, N for prismatic joints).
pub struct LaneRun<'a> {
    /// The run's hand.
    pub hand: &'a HandModel,
    /// The run's plant, advanced in place.
    pub plant: &'a mut HandData,
    /// The joint torques held over the duration (N m or N).
    pub torques: &'a [f64],
}

/// Advances every run (1 to L of them) `duration` seconds with its torques held. Each run's
/// plant ends bit for bit where `run.plant.advance(run.hand, run.torques, duration)` would
/// have put it, with the same result (entry r of the array is run r's; entries past
/// `runs.len()` are Ok(())). Runs whose hands cannot share lanes are advanced one by one.
/// More than L runs are refused (every entry the error, no plant touched).
#[inline(always)]
pub fn advance_in_lanes<const L: usize>(
    runs: &mut [LaneRun<'_>],
    duration: f64,
) -> [Result<(), GeneralError>; L] {
    let mut results: [Result<(), GeneralError>; L] = std::array::from_fn(|_| Ok(()));
    if runs.len() > L {
        let error = GeneralError::WrongLength {
            what: "lane runs",
            expected: L,
            got: runs.len(),
        };
        return results.map(|_| Err(error.clone()));
    }
    // The runs that share the lanes: the adaptive ones whose hands match the first's.
    let adaptive = |run: &LaneRun| matches!(run.hand.integrator(), Integrator::Adaptive { .. });
    let first = runs.iter().position(adaptive);
    let (mut members, mut count) = ([0; L], 0);
    for index in 0..runs.len() {
        let shares = first.is_some_and(|first| {
            adaptive(&runs[index]) && runs[first].hand.can_share_lanes(runs[index].hand)
        });
        let run = &mut runs[index];
        match run.plant.hold(run.torques, duration) {
            Ok(()) if shares => (members[count], count) = (index, count + 1),
            Ok(()) => results[index] = run.plant.advance(run.hand, run.torques, duration),
            Err(error) => results[index] = Err(error),
        }
    }
    let members = &members[..count];
    if count == 1 {
        let run = &mut runs[members[0]];
        results[members[0]] = run.plant.advance(run.hand, run.torques, duration);
    } else if let Some(Integrator::Adaptive { tolerance }) =
        members.first().map(|&first| runs[first].hand.integrator())
    {
        let mut work = LaneWork::<L>::take(runs[members[0]].hand);
        work.gather(runs, members, (duration, tolerance));
        let outcomes = work.integrate(runs, members, duration);
        for (lane, &index) in members.iter().enumerate() {
            results[index] = outcomes[lane].clone();
        }
        WORK.with(|pool| pool.borrow_mut().push(work));
    }
    results
}

/// Workspaces kept per thread between calls, so that a call allocates nothing.
const KEPT_WORKSPACES: usize = 4;

thread_local! {
    /// This thread's lane workspaces, of any width and hand.
    static WORK: std::cell::RefCell<Vec<Box<dyn std::any::Any>>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

thread_local! {
    /// Lane-stages evaluated on this thread: every slot's, and the idle slots'.
    static LANE_STAGES: std::cell::Cell<(u64, u64)> = const { std::cell::Cell::new((0, 0)) };
}

/// The lane-stages [`advance_in_lanes`] has evaluated on this thread so far (one per SIMD slot
/// per Runge-Kutta stage), and how many of them were idle: the slot of a run that had finished
/// its duration, left for scalar, diverged, or of no run (fewer runs than lanes), whose
/// values are computed and thrown away.
pub fn lane_stage_counts() -> (u64, u64) {
    LANE_STAGES.with(std::cell::Cell::get)
}

/// Where one lane's run stands within the call.
#[derive(Clone, Copy, Debug)]
enum Lane {
    /// Stepping in the lanes; the step now tried (its length, s, and whether clipped),
    /// whether its first stage has been taken from its plant and whether it has accepted a
    /// step in this call.
    Stepping {
        step: (f64, bool),
        started: bool,
        accepted: bool,
    },
    /// Finished (its plant is the master again); its SIMD slot idles.
    Done,
}

/// The lanes' state, stages and per-lane data, gathered from the runs' plants.
struct LaneWork<const L: usize> {
    layout: Layout,
    /// Each finger's joint count, which the terms are sized for.
    finger_joints: Vec<usize>,
    state: DVector<Lanes<L>>,
    stages: Stages<Lanes<L>>,
    torques: Vec<Lanes<L>>,
    closed: Vec<LaneMask<L>>,
    /// Per finger, each lane's angle bases, and their copy before the step now tried.
    bases: Vec<[FingerAngles; L]>,
    bases_before: Vec<[FingerAngles; L]>,
    /// Each lane's integration over the duration and its step size (s).
    progress: [Progress; L],
    step_size: [f64; L],
    lanes: [Lane; L],
}

impl<const L: usize> LaneWork<L> {
    /// A workspace for runs of `hand`'s chains: one this thread kept, or a new one.
    fn take(hand: &HandModel) -> Box<LaneWork<L>> {
        let kept = WORK.with(|pool| {
            let mut pool = pool.borrow_mut();
            let position = pool.iter().position(|work| {
                work.downcast_ref::<LaneWork<L>>()
                    .is_some_and(|work| work.fits(hand))
            })?;
            pool.swap_remove(position).downcast::<LaneWork<L>>().ok()
        });
        kept.unwrap_or_else(|| {
            WORK.with(|pool| {
                let mut pool = pool.borrow_mut();
                if pool.len() >= KEPT_WORKSPACES {
                    pool.remove(0);
                }
            });
            Box::new(LaneWork::new(hand))
        })
    }

    /// A workspace for runs of `hand`'s chains.
    fn new(hand: &HandModel) -> LaneWork<L> {
        let layout = Layout::of(hand);
        let fingers = layout.fingers;
        LaneWork {
            layout,
            finger_joints: hand.fingers.iter().map(|f| f.joint_count()).collect(),
            state: DVector::zeros(layout.dimension()),
            stages: Stages::new(hand, HandTerms::new(hand)),
            torques: vec![Lanes::splat(0.0); layout.joints],
            closed: vec![LaneMask::default(); fingers],
            bases: vec![[UNSET_ANGLES; L]; fingers],
            bases_before: vec![[UNSET_ANGLES; L]; fingers],
            progress: [Progress::new(hand, 0.0, 0.0); L],
            step_size: [0.0; L],
            lanes: [Lane::Done; L],
        }
    }

    /// Whether the workspace serves runs of `hand` (its layout, fingers and object DOFs).
    fn fits(&self, hand: &HandModel) -> bool {
        let active = hand.object_degrees_of_freedom().iter();
        let joints = hand.fingers.iter().map(|f| f.joint_count());
        self.layout == Layout::of(hand)
            && self.finger_joints.iter().copied().eq(joints)
            && self
                .stages
                .terms
                .active
                .iter()
                .copied()
                .eq(active.map(|d| d.twist_index()))
    }

    /// The lanes gathered from the runs `members` (at least one), every step within
    /// `tolerance`, over `duration` (s); unused lanes copy the first run.
    fn gather(&mut self, runs: &[LaneRun], members: &[usize], (duration, tolerance): (f64, f64)) {
        // Lane `lane`'s run.
        let run = |lane: usize| &runs[members[lane.min(members.len() - 1)]];
        gather_constants(&mut self.stages.terms.constants, &|lane| run(lane).hand);
        for lane in 0..L {
            let plant = &run(lane).plant;
            for (value, &own) in self.state.iter_mut().zip(plant.state.iter()) {
                value.0[lane] = own;
            }
            for (value, &own) in self.torques.iter_mut().zip(&plant.torques) {
                value.0[lane] = own;
            }
            for (i, (closed, bases)) in self.closed.iter_mut().zip(&mut self.bases).enumerate() {
                closed.0[lane] = plant.closed[i];
                bases[lane] = plant.angles[i];
            }
            self.progress[lane] = Progress::new(run(lane).hand, duration, tolerance);
            self.step_size[lane] = plant.stepper.step_size;
            self.lanes[lane] = if lane < members.len() {
                Lane::Stepping {
                    step: (0.0, false),
                    started: false,
                    accepted: false,
                }
            } else {
                Lane::Done
            };
        }
    }

    /// Steps every lane to the end of `duration` (s); each member's result.
    #[inline(always)]
    fn integrate(
        &mut self,
        runs: &mut [LaneRun],
        members: &[usize],
        duration: f64,
    ) -> [Result<(), GeneralError>; L] {
        let mut outcomes = std::array::from_fn(|_| Ok(()));
        let hand = runs[members[0]].hand;
        loop {
            let mut h = [0.0; L];
            for (lane, &index) in members.iter().enumerate() {
                if let Some(outcome) = self.next_step(lane, &mut runs[index], (&mut h, duration)) {
                    outcomes[lane] = outcome;
                }
            }
            if self.lanes.iter().all(|lane| matches!(lane, Lane::Done)) {
                return outcomes;
            }
            let idle = self
                .lanes
                .iter()
                .filter(|lane| matches!(lane, Lane::Done))
                .count();
            let stages = DORMAND_PRINCE.weights.len() as u64;
            LANE_STAGES.with(|counts| {
                let (all, idle_before) = counts.get();
                counts.set((all + stages * L as u64, idle_before + stages * idle as u64));
            });
            self.bases_before.clone_from(&self.bases);
            self.stages.run(
                (hand, &mut self.bases),
                (self.layout, &self.state),
                (Lanes(h), &DORMAND_PRINCE),
                (&self.torques, &self.closed),
            );
            self.stages.error_vector(&DORMAND_PRINCE);
            let implied = self.implied_sets();
            for (lane, &index) in members.iter().enumerate() {
                let run = &mut runs[index];
                if let Some(outcome) = self.conclude_step(lane, run, implied[lane], duration) {
                    outcomes[lane] = outcome;
                }
            }
        }
    }

    /// Lane `lane`'s next step, its length into `h` (s); its result once it is done (the end
    /// of `duration` reached, or the steps' budget spent).
    fn next_step(
        &mut self,
        lane: usize,
        run: &mut LaneRun,
        (h, duration): (&mut [f64; L], f64),
    ) -> Option<Result<(), GeneralError>> {
        let Lane::Stepping {
            started, accepted, ..
        } = self.lanes[lane]
        else {
            return None;
        };
        let progress = &mut self.progress[lane];
        if progress.remaining <= 0.0 {
            if started {
                self.scatter(lane, run.plant, Bases::Now);
                lane_terms(&self.stages.terms, lane, &mut run.plant.terms);
            }
            self.lanes[lane] = Lane::Done;
            return Some(run.plant.conclude_advance(duration));
        }
        match progress.next_step(self.step_size[lane], run.plant.time) {
            Err(error) => Some(self.fail(lane, run, accepted, error)),
            Ok(step) => {
                if !started {
                    run.plant.first_stage(run.hand);
                    for (value, &first) in self.stages.k[0]
                        .iter_mut()
                        .zip(&run.plant.stepper.stages.k[0])
                    {
                        value.0[lane] = first;
                    }
                }
                h[lane] = step.0;
                self.lanes[lane] = Lane::Stepping {
                    step,
                    started: true,
                    accepted,
                };
                None
            }
        }
    }

    /// Each lane's decision on the step just tried, as the scalar integrator takes it; the
    /// lane's result when it ends (diverged, or finished in scalar).
    fn conclude_step(
        &mut self,
        lane: usize,
        run: &mut LaneRun,
        implies_the_set: bool,
        duration: f64,
    ) -> Option<Result<(), GeneralError>> {
        let Lane::Stepping { step, .. } = self.lanes[lane] else {
            return None;
        };
        let error = error_norm(
            (step.0, self.progress[lane].tolerance()),
            self.stages.estimate.iter().map(|v| v.0[lane]),
            self.state.iter().map(|v| v.0[lane]),
            self.stages.stage.iter().map(|v| v.0[lane]),
            self.layout.dimension(),
        );
        let advanced = if error > 1.0 {
            0.0
        } else if implies_the_set {
            self.accept(lane);
            step.0
        } else {
            return Some(self.finish_in_scalar(lane, run, step, duration));
        };
        let time = run.plant.time;
        let decided = self.progress[lane].conclude(
            run.hand,
            step,
            (error, advanced),
            (&mut self.step_size[lane], time),
        );
        let accepted = self.accepted(lane);
        decided
            .err()
            .map(|error| self.fail(lane, run, accepted, error))
    }

    /// Whether lane `lane` has accepted a step in this call.
    fn accepted(&self, lane: usize) -> bool {
        matches!(self.lanes[lane], Lane::Stepping { accepted: true, .. })
    }

    /// Lane `lane` moves to its step's end, and its last stage (first same as last) becomes
    /// its next first stage.
    fn accept(&mut self, lane: usize) {
        let last = DORMAND_PRINCE.weights.len();
        let (first, rest) = self.stages.k.split_at_mut(1);
        for (value, &end) in first[0].iter_mut().zip(rest[last - 1].iter()) {
            value.0[lane] = end.0[lane];
        }
        for (value, &end) in self.state.iter_mut().zip(self.stages.stage.iter()) {
            value.0[lane] = end.0[lane];
        }
        if let Lane::Stepping { accepted, .. } = &mut self.lanes[lane] {
            *accepted = true;
        }
    }

    /// Lane `lane` diverged with `error`: its plant gets what the scalar integrator leaves
    /// (the last accepted state, with its terms evaluated there again when a step was
    /// `accepted`), and the lane idles.
    fn fail(
        &mut self,
        lane: usize,
        run: &mut LaneRun,
        accepted: bool,
        error: GeneralError,
    ) -> Result<(), GeneralError> {
        self.scatter(lane, run.plant, Bases::Now);
        if accepted {
            let plant = &mut *run.plant;
            // On a copy of the bases, which the scalar run did not move here.
            let mut bases = plant.angles.clone();
            configure(
                (&mut plant.terms, &mut bases),
                run.hand,
                plant.layout,
                plant.state.as_slice(),
            );
            plant.terms.set_forces(run.hand, Some(&plant.closed));
        }
        self.lanes[lane] = Lane::Done;
        Err(error)
    }

    /// Lane `lane`'s step `step` ended in another contact set: its plant takes the state
    /// before the step and the rest of `duration` goes on in scalar from that step (the same
    /// arithmetic, then the change located); the lane idles.
    fn finish_in_scalar(
        &mut self,
        lane: usize,
        run: &mut LaneRun,
        step: (f64, bool),
        duration: f64,
    ) -> Result<(), GeneralError> {
        self.scatter(lane, run.plant, Bases::BeforeTheStep);
        self.lanes[lane] = Lane::Done;
        let progress = &mut self.progress[lane];
        run.plant.adaptive_step_of(run.hand, progress, step)?;
        while progress.remaining > 0.0 {
            run.plant.adaptive_step(run.hand, progress)?;
        }
        run.plant.conclude_advance(duration)
    }

    /// Lane `lane`'s state, first stage, step size and angle bases into its plant.
    fn scatter(&self, lane: usize, plant: &mut HandData, bases: Bases) {
        for (value, lanes) in plant.state.iter_mut().zip(self.state.iter()) {
            *value = lanes.0[lane];
        }
        let first = plant.stepper.stages.k[0].iter_mut();
        for (value, lanes) in first.zip(self.stages.k[0].iter()) {
            *value = lanes.0[lane];
        }
        plant.stepper.step_size = self.step_size[lane];
        let bases = match bases {
            Bases::Now => &self.bases,
            Bases::BeforeTheStep => &self.bases_before,
        };
        for (angles, lanes) in plant.angles.iter_mut().zip(bases) {
            *angles = lanes[lane];
        }
    }

    /// Per lane, whether the state at the last stage implies the lane's frozen contact set.
    fn implied_sets(&self) -> [bool; L] {
        let mut implies = [true; L];
        for (i, closed) in self.closed.iter().enumerate() {
            let implied = self.stages.terms.implied_closed(i);
            for (lane, holds) in implies.iter_mut().enumerate() {
                *holds &= implied.0[lane] == closed.0[lane];
            }
        }
        implies
    }
}

/// Which of the lanes' angle bases a plant takes.
#[derive(Clone, Copy)]
enum Bases {
    /// As they are.
    Now,
    /// As they were before the step now tried.
    BeforeTheStep,
}

/// Lane `lane` of laned terms into a plant's terms `out` (whose constants and active DOFs
/// are its hand's already).
fn lane_terms<const L: usize>(terms: &HandTerms<Lanes<L>>, lane: usize, out: &mut HandTerms) {
    let value = move |lanes: Lanes<L>| lanes.0[lane];
    for (out, finger) in out.fingers.iter_mut().zip(&terms.fingers) {
        *out = finger.map_values(value);
    }
    for (out, contact) in out.contacts.iter_mut().zip(&terms.contacts) {
        *out = ContactTerms {
            frame: contact.frame.map(value),
            map: contact.map.map(value),
            arm: contact.arm.map(value),
            velocity: VelocityTerms {
                tip_velocity: contact.velocity.tip_velocity.map(value),
                tip_bias: contact.velocity.tip_bias.map(value),
            },
            rate_world: contact.rate_world.map(value),
            deformation: contact.deformation.map(value),
            rate: contact.rate.map(value),
            force: contact.force.map(value),
            force_world: contact.force_world.map(value),
            closed: contact.closed.0[lane],
        };
    }
    for (out, &coriolis) in out.coriolis.iter_mut().zip(&terms.coriolis) {
        *out = value(coriolis);
    }
    out.object_position = terms.object_position.map(value);
    out.object_rotation = terms.object_rotation.map(value);
    out.twist = terms.twist.map(value);
    out.object_mass = terms.object_mass.map(value);
    out.object_mass_factor = terms.object_mass_factor.map(value);
    out.bias_wrench = terms.bias_wrench.map(value);
}

/// The plant constants of the lanes' hands into `constants`, `hand(lane)` lane `lane`'s: each
/// value as `PlantConstants::of` computes it for its hand.
pub(super) fn gather_constants<'a, const L: usize>(
    constants: &mut PlantConstants<Lanes<L>>,
    hand: &dyn Fn(usize) -> &'a HandModel,
) {
    for lane in 0..L {
        let hand = hand(lane);
        for (i, finger) in hand.fingers.iter().enumerate() {
            for (value, &own) in constants.stiffness[i]
                .iter_mut()
                .zip(finger.stiffness.iter())
            {
                value.0[lane] = own;
            }
            for (value, &own) in constants.damping[i].iter_mut().zip(finger.damping.iter()) {
                value.0[lane] = own;
            }
        }
        constants.object_mass.0[lane] = hand.object.mass;
        let weight = hand.gravity * hand.object.mass;
        for (value, &own) in constants.weight.iter_mut().zip(weight.iter()) {
            value.0[lane] = own;
        }
        let inertia = constants.object_inertia.iter_mut();
        for (value, &own) in inertia.zip(hand.object.inertia.iter()) {
            value.0[lane] = own;
        }
    }
}
