//! A lane scalar: `N` independent `f64` values (one per run of a sweep) that every arithmetic
//! operation treats element by element, so that one pass through the equations evaluates `N`
//! runs. Each lane's value is what the same operations in `f64` give, bit for bit: the
//! operations are the IEEE ones, lane by lane, in the same order. The loops over `[f64; N]`
//! are left to LLVM's vectoriser (4 x f64 per AVX2 instruction, 2 per SSE2 one); no crate is
//! needed for that, and the lane type stays a plain array that serde and tests can read.

use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use nalgebra::{Matrix4, SMatrix};

use super::error::{ensure_count, GeneralError};
use super::hand::{Finger, HandModel, Joint};
use super::joint::JointKind;
use super::kinematics::{FingerAngles, FingerTerms, JointSines, MAX_FINGER_JOINTS, UNSET_ANGLES};
use super::scalar::{Arithmetic, Masked};

mod advance;
pub use advance::{advance_in_lanes, lane_stage_counts, LaneRun};
#[cfg(test)]
mod tests;

/// `N` values in lockstep, one per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lanes<const N: usize>(pub [f64; N]);

impl<const N: usize> Lanes<N> {
    /// Every lane `value`.
    #[inline(always)]
    pub fn splat(value: f64) -> Lanes<N> {
        Lanes([value; N])
    }

    /// The lanes from a function of the lane index.
    #[inline(always)]
    pub fn from_fn(value: impl FnMut(usize) -> f64) -> Lanes<N> {
        Lanes(std::array::from_fn(value))
    }

    /// Each lane's square root.
    #[inline(always)]
    pub fn sqrt(self) -> Lanes<N> {
        Lanes(self.0.map(f64::sqrt))
    }

    /// Whether every lane is above zero (a NaN lane is not).
    #[inline(always)]
    pub fn all_positive(self) -> bool {
        self.0.iter().all(|&value| value > 0.0)
    }
}

impl<const N: usize> Default for Lanes<N> {
    fn default() -> Lanes<N> {
        Lanes::splat(0.0)
    }
}

impl<const N: usize> From<f64> for Lanes<N> {
    #[inline(always)]
    fn from(value: f64) -> Lanes<N> {
        Lanes::splat(value)
    }
}

/// The element-wise binary operators and their assigning forms.
macro_rules! lane_operator {
    ($trait:ident, $method:ident, $assign_trait:ident, $assign_method:ident, $op:tt) => {
        impl<const N: usize> $trait for Lanes<N> {
            type Output = Lanes<N>;
            #[inline(always)]
            fn $method(mut self, other: Lanes<N>) -> Lanes<N> {
                self.$assign_method(other);
                self
            }
        }
        impl<const N: usize> $assign_trait for Lanes<N> {
            // A plain loop over the lanes, which LLVM turns into vector instructions.
            #[inline(always)]
            fn $assign_method(&mut self, other: Lanes<N>) {
                for lane in 0..N {
                    self.0[lane] = self.0[lane] $op other.0[lane];
                }
            }
        }
    };
}

lane_operator!(Add, add, AddAssign, add_assign, +);
lane_operator!(Sub, sub, SubAssign, sub_assign, -);
lane_operator!(Mul, mul, MulAssign, mul_assign, *);
lane_operator!(Div, div, DivAssign, div_assign, /);

impl<const N: usize> Neg for Lanes<N> {
    type Output = Lanes<N>;
    #[inline(always)]
    fn neg(self) -> Lanes<N> {
        Lanes(self.0.map(|value| -value))
    }
}

impl<const N: usize> num_traits::Zero for Lanes<N> {
    #[inline(always)]
    fn zero() -> Lanes<N> {
        Lanes::splat(0.0)
    }

    fn is_zero(&self) -> bool {
        self.0.iter().all(|&value| value == 0.0)
    }
}

impl<const N: usize> num_traits::One for Lanes<N> {
    #[inline(always)]
    fn one() -> Lanes<N> {
        Lanes::splat(1.0)
    }
}

impl<const N: usize> Arithmetic for Lanes<N> {
    #[inline(always)]
    fn lift<const R: usize, const C: usize>(matrix: &SMatrix<f64, R, C>) -> SMatrix<Self, R, C> {
        matrix.map(Lanes::splat)
    }

    #[inline(always)]
    fn square_root(self) -> Lanes<N> {
        self.sqrt()
    }

    #[inline(always)]
    fn is_positive(self) -> bool {
        self.all_positive()
    }
}

/// One truth value per lane.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LaneMask<const N: usize>(pub [bool; N]);

impl<const N: usize> Default for LaneMask<N> {
    fn default() -> LaneMask<N> {
        LaneMask([false; N])
    }
}

impl<const N: usize> Masked for Lanes<N> {
    type Mask = LaneMask<N>;
    type Bases = [FingerAngles; N];

    #[inline(always)]
    fn greater(self, other: Lanes<N>) -> LaneMask<N> {
        LaneMask(std::array::from_fn(|lane| self.0[lane] > other.0[lane]))
    }

    #[inline(always)]
    fn greater_or_equal(self, other: Lanes<N>) -> LaneMask<N> {
        LaneMask(std::array::from_fn(|lane| self.0[lane] >= other.0[lane]))
    }

    #[inline(always)]
    fn both(first: LaneMask<N>, second: LaneMask<N>) -> LaneMask<N> {
        LaneMask(std::array::from_fn(|lane| first.0[lane] && second.0[lane]))
    }

    #[inline(always)]
    fn select(mask: LaneMask<N>, when_true: Lanes<N>, when_false: Lanes<N>) -> Lanes<N> {
        Lanes(std::array::from_fn(|lane| {
            if mask.0[lane] {
                when_true.0[lane]
            } else {
                when_false.0[lane]
            }
        }))
    }

    /// Each lane's sines from its own run's bases, so that they evolve as in its scalar run.
    #[inline(always)]
    fn joint_sines(
        joints: &[Joint],
        q: &[Lanes<N>],
        bases: &mut [FingerAngles; N],
    ) -> JointSines<Lanes<N>> {
        let mut sines = [(Lanes::splat(0.0), Lanes::splat(1.0)); MAX_FINGER_JOINTS];
        for (j, joint) in joints.iter().enumerate() {
            if joint.kind == JointKind::Revolute {
                for (lane, base) in bases.iter_mut().enumerate() {
                    let (sin, cos) = base[j].sin_cos(q[j].0[lane]);
                    (sines[j].0 .0[lane], sines[j].1 .0[lane]) = (sin, cos);
                }
            }
        }
        sines
    }
}

/// One finger's configuration terms (frames, fingertip Jacobian G, joint-space inertia I*
/// with its Cholesky factor, gravity forces; eqs. 1, 13, 15) at `L` joint configurations at
/// once, one per lane: the first piece of the plant evaluated in lanes. Every lane's terms
/// equal the scalar plant's at that configuration bit for bit (the sines come from each
/// lane's own angle bases, the rest is the same arithmetic lane by lane).
#[derive(Clone, Debug)]
pub struct FingerLanes<const L: usize> {
    finger: usize,
    terms: FingerTerms<Lanes<L>>,
    angles: [FingerAngles; L],
}

impl<const L: usize> FingerLanes<L> {
    /// The terms of finger `finger` (0-based) of `hand`, not configured yet.
    pub fn new(hand: &HandModel, finger: usize) -> Result<FingerLanes<L>, GeneralError> {
        let count = hand.finger_count();
        let model = hand
            .fingers
            .get(finger)
            .ok_or(GeneralError::FingerIndex { finger, count })?;
        Ok(FingerLanes {
            finger,
            terms: FingerTerms::new(model),
            angles: [UNSET_ANGLES; L],
        })
    }

    /// Configures every lane at its joint positions (rad for revolute, m for prismatic
    /// joints): `joint_positions[j]` holds joint j's position in every lane.
    #[inline(always)]
    pub fn configure(
        &mut self,
        hand: &HandModel,
        joint_positions: &[Lanes<L>],
    ) -> Result<(), GeneralError> {
        let finger = self.finger_of(hand, "finger joint positions", joint_positions.len())?;
        let sines = Lanes::joint_sines(&finger.joints, joint_positions, &mut self.angles);
        self.terms
            .configure_with_sines(finger, joint_positions, &sines, &hand.gravity);
        Ok(())
    }

    /// The finger in `hand`, once `what` has its `count` values, one per joint.
    #[inline(always)]
    fn finger_of<'a>(
        &self,
        hand: &'a HandModel,
        what: &'static str,
        count: usize,
    ) -> Result<&'a Finger, GeneralError> {
        let finger = &hand.fingers[self.finger];
        ensure_count(what, count, finger.joint_count())?;
        Ok(finger)
    }

    /// G (4 x n in the leading columns) of lane `lane`.
    pub fn jacobian(&self, lane: usize) -> Matrix4<f64> {
        self.terms.jacobian.map(|value| value.0[lane])
    }

    /// I* (n x n in the leading block) of lane `lane`.
    pub fn mass_matrix(&self, lane: usize) -> Matrix4<f64> {
        self.terms.mass.map(|value| value.0[lane])
    }

    /// Whether I* is positive definite in every lane (its factor exists).
    pub fn mass_factored(&self) -> bool {
        self.terms.mass_ok
    }

    /// The velocity pass at the configured positions and joint velocities
    /// `joint_velocities` (rad/s or m/s, one per joint, every lane's): the fingertip's G
    /// phi_dot, written into `tip_velocity`, and phi_dot^T P* phi_dot (N m or N) into
    /// `coriolis`, one entry per joint.
    #[inline(always)]
    pub fn velocity_pass(
        &self,
        hand: &HandModel,
        joint_velocities: &[Lanes<L>],
        (tip_velocity, coriolis): (&mut [Lanes<L>; 4], &mut [Lanes<L>]),
    ) -> Result<(), GeneralError> {
        let finger = self.finger_of(hand, "finger joint velocities", joint_velocities.len())?;
        ensure_count("Coriolis forces", coriolis.len(), finger.joint_count())?;
        let terms = self.terms.velocity_pass(finger, joint_velocities, coriolis);
        tip_velocity.copy_from_slice(terms.tip_velocity.as_slice());
        Ok(())
    }
}
