//! The widest lanes the CPU has, chosen at run time in the shipped x86-64 baseline build.
//!
//! A lane kernel ([`LaneKernel`]) is generic over its lane count `L`; [`run_widest`] runs it
//! with the `L` and the instructions of the widest instruction set this CPU has: the baseline
//! (SSE2, two doubles a register) at 2 lanes, AVX2 + FMA at 4, AVX-512 at 8. The AVX2 and
//! AVX-512 paths are the kernel compiled inside a `#[target_feature]` function of the `pulp`
//! crate, which checks the CPU's features once and holds the proof of them in a token, so the
//! core stays free of `unsafe`. Only code inlined into that function is compiled with the
//! features: a kernel's `run` and everything it calls in its hot loop must be
//! `#[inline(always)]` (or small enough for LLVM to inline), or it runs as baseline code.
//!
//! The lanes give the same bits on every path: Rust never contracts `a * b + c` into a fused
//! multiply-add, so FMA is enabled but unused by the lane arithmetic, and each lane's
//! operations are the IEEE ones in the same order whatever the register width.
//!
//! The environment variable `SOFTFINGER_LANES_ISA` (`baseline`, `avx2` or `avx512`) caps the
//! instruction set, e.g. to compare the paths or to test the baseline on a newer CPU; unset
//! or empty, the widest detected is used. It is read once per process.

use std::sync::OnceLock;

use super::error::{ensure_count, GeneralError};
use super::hand::HandModel;
use super::kinematics::MAX_FINGER_JOINTS;
use super::lanes::{FingerLanes, Lanes};

/// The environment variable that caps the instruction set of the lanes.
pub const INSTRUCTION_SET_VARIABLE: &str = "SOFTFINGER_LANES_ISA";

/// An instruction set the lanes can run on, narrowest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum InstructionSet {
    /// The target's baseline (SSE2 on x86-64): 2 lanes.
    Baseline,
    /// x86-64-v3, `pulp`'s token of AVX2 and FMA (with BMI1/2 and LZCNT): 4 lanes.
    Avx2Fma,
    /// x86-64-v4: AVX-512 F/BW/CD/DQ/VL on top of v3: 8 lanes.
    Avx512,
}

impl InstructionSet {
    /// Every set, narrowest first.
    pub const ALL: [InstructionSet; 3] = [
        InstructionSet::Baseline,
        InstructionSet::Avx2Fma,
        InstructionSet::Avx512,
    ];

    /// The lane count that fills this set's registers with `f64` values (one register per
    /// lane value: 128, 256 and 512 bits).
    pub fn lanes(self) -> usize {
        match self {
            InstructionSet::Baseline => 2,
            InstructionSet::Avx2Fma => 4,
            InstructionSet::Avx512 => 8,
        }
    }

    /// The name `SOFTFINGER_LANES_ISA` takes for this set.
    pub fn name(self) -> &'static str {
        match self {
            InstructionSet::Baseline => "baseline",
            InstructionSet::Avx2Fma => "avx2",
            InstructionSet::Avx512 => "avx512",
        }
    }

    /// Whether this CPU can run the set (and this build has its path).
    pub fn is_available(self) -> bool {
        self <= InstructionSet::detected()
    }

    /// The widest set this CPU has, whatever `SOFTFINGER_LANES_ISA` says.
    pub fn detected() -> InstructionSet {
        #[cfg(target_arch = "x86_64")]
        {
            if pulp::x86::V4::try_new().is_some() {
                return InstructionSet::Avx512;
            }
            if pulp::x86::V3::try_new().is_some() {
                return InstructionSet::Avx2Fma;
            }
        }
        InstructionSet::Baseline
    }

    /// The set `request` names (a value of `SOFTFINGER_LANES_ISA`), which must be available;
    /// `None` or an empty value is the widest detected.
    pub fn requested(request: Option<&str>) -> Result<InstructionSet, GeneralError> {
        let detected = InstructionSet::detected();
        let request = match request.map(str::trim) {
            None | Some("") => return Ok(detected),
            Some(request) => request,
        };
        let unusable = |reason: String| GeneralError::InstructionSet {
            value: request.to_string(),
            reason,
        };
        let set = InstructionSet::ALL
            .into_iter()
            .find(|set| set.name().eq_ignore_ascii_case(request))
            .ok_or_else(|| unusable("use baseline, avx2 or avx512".to_string()))?;
        if set > detected {
            return Err(unusable(format!(
                "this CPU has {} at most",
                detected.name()
            )));
        }
        Ok(set)
    }
}

/// The instruction set the lanes run on in this process: the widest detected, capped by
/// `SOFTFINGER_LANES_ISA` (an unknown or unavailable value is the error, every call).
pub fn instruction_set() -> Result<InstructionSet, GeneralError> {
    static CHOSEN: OnceLock<Result<InstructionSet, GeneralError>> = OnceLock::new();
    CHOSEN
        .get_or_init(|| {
            let request = std::env::var(INSTRUCTION_SET_VARIABLE).ok();
            InstructionSet::requested(request.as_deref())
        })
        .clone()
}

/// A computation over `L` lanes that can run at any width. `run` must be
/// `#[inline(always)]`, and so must what it calls in its hot loop, so that the dispatched
/// paths compile it with their instructions.
pub trait LaneKernel {
    /// What the kernel returns (the same at every width).
    type Output;

    /// Runs the kernel in `L` lanes.
    fn run<const L: usize>(self) -> Self::Output;
}

/// Runs `kernel` on the instruction set of [`instruction_set`] at that set's lane count.
pub fn run_widest<K: LaneKernel>(kernel: K) -> Result<K::Output, GeneralError> {
    run_on(instruction_set()?, kernel)
}

/// Runs `kernel` on instruction set `set` at its lane count; the error when this CPU does not
/// have the set.
pub fn run_on<K: LaneKernel>(set: InstructionSet, kernel: K) -> Result<K::Output, GeneralError> {
    let unavailable = || GeneralError::InstructionSet {
        value: set.name().to_string(),
        reason: format!("this CPU has {} at most", InstructionSet::detected().name()),
    };
    match set {
        InstructionSet::Baseline => Ok(kernel.run::<2>()),
        #[cfg(target_arch = "x86_64")]
        InstructionSet::Avx2Fma => {
            let simd = pulp::x86::V3::try_new().ok_or_else(unavailable)?;
            Ok(pulp::Simd::vectorize(simd, InLanes::<K, 4>(kernel)))
        }
        #[cfg(target_arch = "x86_64")]
        InstructionSet::Avx512 => {
            let simd = pulp::x86::V4::try_new().ok_or_else(unavailable)?;
            Ok(pulp::Simd::vectorize(simd, InLanes::<K, 8>(kernel)))
        }
        #[cfg(not(target_arch = "x86_64"))]
        InstructionSet::Avx2Fma | InstructionSet::Avx512 => Err(unavailable()),
    }
}

/// A kernel at `L` lanes as `pulp` runs it: inside the instruction set's `#[target_feature]`
/// function, where this inlined call compiles the kernel with the set's instructions.
#[cfg(target_arch = "x86_64")]
struct InLanes<K, const L: usize>(K);

#[cfg(target_arch = "x86_64")]
impl<K: LaneKernel, const L: usize> pulp::WithSimd for InLanes<K, L> {
    type Output = K::Output;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) -> K::Output {
        self.0.run::<L>()
    }
}

/// One finger's configuration and velocity pass ([`FingerLanes::configure`] and
/// [`FingerLanes::velocity_pass`]) through the joint states of several runs, one run a lane:
/// the kernel that shows the dispatch (`benches/dispatch.rs`). A lane's sines depend on the
/// angles its run had before (each lane keeps its angle bases), so a run's states go through
/// one lane in order, and every run starts from fresh bases: the results are the same bits at
/// every width and on every instruction set.
pub struct FingerPasses<'a> {
    /// The hand.
    pub hand: &'a HandModel,
    /// The finger (0-based).
    pub finger: usize,
    /// How many joint states each run goes through.
    pub steps: usize,
    /// Joint positions (rad for revolute, m for prismatic joints): run after run, each run's
    /// states in order, one value per joint of the finger.
    pub positions: &'a [f64],
    /// Joint velocities (rad/s or m/s), laid out as `positions`.
    pub velocities: &'a [f64],
    /// Filled with each state's fingertip velocity G phi_dot (m/s in x, y, z; rad/s about
    /// the tip axis), in the states' order; its length is the number of states.
    pub tip_velocities: &'a mut [[f64; 4]],
    /// Filled with each state's phi_dot^T P* phi_dot (N m or N), laid out as `positions`.
    pub coriolis: &'a mut [f64],
}

impl LaneKernel for FingerPasses<'_> {
    type Output = Result<(), GeneralError>;

    #[inline(always)]
    fn run<const L: usize>(self) -> Result<(), GeneralError> {
        let (finger, count) = (self.finger, self.hand.finger_count());
        let joints = self
            .hand
            .fingers
            .get(finger)
            .ok_or(GeneralError::FingerIndex { finger, count })?
            .joint_count();
        let states = self.tip_velocities.len();
        let runs = states.checked_div(self.steps).unwrap_or(0);
        ensure_count("fingertip velocities", states, runs * self.steps)?;
        ensure_count("joint positions", self.positions.len(), states * joints)?;
        ensure_count("joint velocities", self.velocities.len(), states * joints)?;
        ensure_count("Coriolis forces", self.coriolis.len(), states * joints)?;
        let mut positions = [Lanes::<L>::splat(0.0); MAX_FINGER_JOINTS];
        let mut velocities = positions;
        let (mut tip, mut coriolis) = ([Lanes::splat(0.0); 4], positions);
        for first in (0..runs).step_by(L) {
            let mut lanes = FingerLanes::<L>::new(self.hand, self.finger)?;
            // The last group repeats its last run in the lanes past the runs' end.
            let run = |lane: usize| (first + lane).min(runs - 1);
            for step in 0..self.steps {
                let value = |values: &[f64], lane: usize, j: usize| {
                    values[(run(lane) * self.steps + step) * joints + j]
                };
                for j in 0..joints {
                    positions[j] = Lanes::from_fn(|lane| value(self.positions, lane, j));
                    velocities[j] = Lanes::from_fn(|lane| value(self.velocities, lane, j));
                }
                lanes.configure(self.hand, &positions[..joints])?;
                lanes.velocity_pass(
                    self.hand,
                    &velocities[..joints],
                    (&mut tip, &mut coriolis[..joints]),
                )?;
                for lane in 0..L.min(runs - first) {
                    let state = (first + lane) * self.steps + step;
                    self.tip_velocities[state] = tip.map(|value| value.0[lane]);
                    for j in 0..joints {
                        self.coriolis[state * joints + j] = coriolis[j].0[lane];
                    }
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
