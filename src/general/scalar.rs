//! The scalar the plant's equations are evaluated in: `f64` to simulate, or a dual number
//! (value and directional derivative, forward-mode automatic differentiation) for the exact
//! partial derivatives an FMU reports. The kinematics, contact forces and dynamics are written
//! once, generic over [`Masked`] (the field's arithmetic with comparisons that give one answer
//! per lane), which the sweep's lanes (`general::lanes`) have too; what needs an ordered field
//! (the generalised inverses, the object's rotation vector) over [`Real`].

use nalgebra::{ClosedAddAssign, ClosedDivAssign, ClosedMulAssign, ClosedSubAssign};
use nalgebra::{RealField, SMatrix, Scalar};
use num_dual::Dual64;

use super::joint::JointKind;

/// The arithmetic of a scalar: the four operations, constants, the square root and a sign
/// test, which the lanes do element by element.
pub(crate) trait Arithmetic:
    Scalar
    + Copy
    + From<f64>
    + num_traits::Zero
    + num_traits::One
    + ClosedAddAssign
    + ClosedSubAssign
    + ClosedMulAssign
    + ClosedDivAssign
    + std::ops::Neg<Output = Self>
{
    /// A matrix of constants (the hand's parameters) in this scalar; for `f64` the matrix
    /// itself, so that the simulation's arithmetic is what it would be without the generics.
    fn lift<const R: usize, const C: usize>(matrix: &SMatrix<f64, R, C>) -> SMatrix<Self, R, C>;

    /// The square root (of every lane).
    fn square_root(self) -> Self;

    /// Whether the value (every lane's) is above zero; NaN is not.
    fn is_positive(self) -> bool;
}

/// The plant's right-hand side needs, beyond the arithmetic, comparisons and a choice between
/// two values; in lanes each lane has its own answer (a mask), so that no lane's value depends
/// on another's. Every operation is, lane by lane, the `f64` one.
pub(crate) trait Masked: Arithmetic {
    /// One truth value per lane: `bool` for a single value.
    type Mask: Copy + std::fmt::Debug + Default + PartialEq;
    /// Where a finger's revolute joints take their sines from: [`FingerAngles`] for a single
    /// run, one set per lane for lanes.
    type Bases: Clone + std::fmt::Debug;

    /// Whether `self > other` (false for NaN), per lane.
    fn greater(self, other: Self) -> Self::Mask;
    /// Whether `self >= other` (false for NaN), per lane.
    fn greater_or_equal(self, other: Self) -> Self::Mask;
    /// Both masks, per lane.
    fn both(first: Self::Mask, second: Self::Mask) -> Self::Mask;
    /// `when_true` where the mask holds, `when_false` elsewhere, per lane.
    fn select(mask: Self::Mask, when_true: Self, when_false: Self) -> Self;
    /// (sin, cos) of each revolute joint's angle among `q` (the joints of the kinds `joints`),
    /// from the joints' bases (see [`AngleBase`]); prismatic joints' entries stay (0, 1).
    fn joint_sines(
        joints: impl Iterator<Item = JointKind>,
        q: &[Self],
        bases: &mut Self::Bases,
    ) -> JointSines<Self>;
}

/// A real scalar of the plant's equations.
pub(crate) trait Real: Masked<Mask = bool, Bases = FingerAngles> + RealField {}

impl<T: Masked<Mask = bool, Bases = FingerAngles> + RealField> Real for T {}

/// A single value's mask is its truth value, and its sines come from the joints' bases
/// (`f64`) or the library (dual numbers, see [`SineSource`]).
impl<T: Arithmetic + SineSource + PartialOrd> Masked for T {
    type Mask = bool;
    type Bases = FingerAngles;

    #[inline(always)]
    fn greater(self, other: T) -> bool {
        self > other
    }

    #[inline(always)]
    fn greater_or_equal(self, other: T) -> bool {
        self >= other
    }

    #[inline(always)]
    fn both(first: bool, second: bool) -> bool {
        first && second
    }

    #[inline(always)]
    fn select(mask: bool, when_true: T, when_false: T) -> T {
        if mask {
            when_true
        } else {
            when_false
        }
    }

    #[inline(always)]
    fn joint_sines(
        joints: impl Iterator<Item = JointKind>,
        q: &[T],
        bases: &mut FingerAngles,
    ) -> JointSines<T> {
        let mut sines = [(T::zero(), T::one()); MAX_FINGER_JOINTS];
        for (j, kind) in joints.enumerate() {
            if kind == JointKind::Revolute {
                sines[j] = q[j].joint_sin_cos(&mut bases[j]);
            }
        }
        sines
    }
}

/// Where a single value's joint sines come from.
pub(crate) trait SineSource: Sized {
    /// (sin, cos) of a joint angle, from the joint's base angle when near it (see
    /// [`AngleBase`]).
    fn joint_sin_cos(self, base: &mut AngleBase) -> (Self, Self);
}

impl Arithmetic for f64 {
    #[inline(always)]
    fn lift<const R: usize, const C: usize>(matrix: &SMatrix<f64, R, C>) -> SMatrix<f64, R, C> {
        *matrix
    }

    #[inline(always)]
    fn square_root(self) -> f64 {
        self.sqrt()
    }

    #[inline(always)]
    fn is_positive(self) -> bool {
        self > 0.0
    }
}

impl SineSource for f64 {
    #[inline(always)]
    fn joint_sin_cos(self, base: &mut AngleBase) -> (f64, f64) {
        base.sin_cos(self)
    }
}

impl Arithmetic for Dual64 {
    fn lift<const R: usize, const C: usize>(matrix: &SMatrix<f64, R, C>) -> SMatrix<Dual64, R, C> {
        matrix.map(Dual64::from)
    }

    fn square_root(self) -> Dual64 {
        nalgebra::ComplexField::sqrt(self)
    }

    /// By the value, as the comparison of dual numbers is.
    fn is_positive(self) -> bool {
        self.re > 0.0
    }
}

/// Dual numbers take the library's sine and cosine, whose derivatives are exact; the base
/// serves the simulation's `f64` stages only.
impl SineSource for Dual64 {
    fn joint_sin_cos(self, _base: &mut AngleBase) -> (Dual64, Dual64) {
        nalgebra::ComplexField::sin_cos(self)
    }
}

/// Most joints a finger has (the hand file's limit): the per-finger terms are sized for
/// it, so its matrices live inline and their loops run to the finger's own count.
pub(crate) const MAX_FINGER_JOINTS: usize = 4;

/// Per joint of a finger, where a revolute joint's sine and cosine come from: a memory of
/// the configurations so far, kept by whoever configures (the plant one set for its state and
/// its stages, so that their sines are those of one sequence).
pub(crate) type FingerAngles = [AngleBase; MAX_FINGER_JOINTS];

/// No angle yet, for every joint.
pub(crate) const UNSET_ANGLES: FingerAngles = [AngleBase::UNSET; MAX_FINGER_JOINTS];

/// (sin, cos) of every joint angle of a finger; a prismatic joint's entry is not read.
pub(crate) type JointSines<T> = [(T, T); MAX_FINGER_JOINTS];

/// Within this distance (rad) of its base, an angle's sine and cosine come from the base by
/// the angle-sum formula (within 2 ulp, the seventh- and eighth-order Taylor series of the
/// offset being exact to 1e-17 there); beyond it the library computes them and the angle
/// becomes the base.
const NEAR_BASE: f64 = 0.05;

/// An angle (rad) with its sine and cosine from the library. A joint moves little within a
/// control period, so the Runge-Kutta stages take their sines from the base, far cheaper than
/// libm's sincos (docs/performance.md has the measurements).
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct AngleBase {
    angle: f64,
    sin: f64,
    cos: f64,
}

impl AngleBase {
    /// No base yet: an angle no joint reaches, so that the first comes from the library (and
    /// finite, as FMU state snapshots require).
    pub(crate) const UNSET: AngleBase = AngleBase {
        angle: f64::MAX,
        sin: 0.0,
        cos: 1.0,
    };

    /// (sin, cos) of `angle`, from the base when near it; otherwise from the library, and a
    /// finite `angle` becomes the base.
    pub(crate) fn sin_cos(&mut self, angle: f64) -> (f64, f64) {
        let offset = angle - self.angle;
        if offset.abs() <= NEAR_BASE {
            return self.at_offset(offset);
        }
        let (sin, cos) = angle.sin_cos();
        if angle.is_finite() {
            *self = AngleBase { angle, sin, cos };
        }
        (sin, cos)
    }

    /// (sin, cos) of the base angle plus `offset` (|offset| <= NEAR_BASE).
    fn at_offset(&self, offset: f64) -> (f64, f64) {
        let square = offset * offset;
        let sin = offset
            * (1.0
                - square
                    * (1.0 / 6.0)
                    * (1.0 - square * (1.0 / 20.0) * (1.0 - square * (1.0 / 42.0))));
        let cos = 1.0
            - square
                * 0.5
                * (1.0
                    - square
                        * (1.0 / 12.0)
                        * (1.0 - square * (1.0 / 30.0) * (1.0 - square * (1.0 / 56.0))));
        (
            self.sin * cos + self.cos * sin,
            self.cos * cos - self.sin * sin,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::{AngleBase, NEAR_BASE};

    #[test]
    fn sines_from_a_base_are_within_two_ulp_of_the_library() {
        let mut worst: f64 = 0.0;
        for base in [-3.0, -1.2, -0.3, 0.0, 0.4, 1.5, 2.9] {
            let mut angle_base = AngleBase::UNSET;
            angle_base.sin_cos(base);
            for step in -1000..=1000 {
                let angle = base + 0.999 * NEAR_BASE * f64::from(step) / 1000.0;
                let (sin, cos) = angle_base.sin_cos(angle);
                assert_eq!(angle_base.angle, base, "stays the base near it");
                worst = worst
                    .max((sin - angle.sin()).abs())
                    .max((cos - angle.cos()).abs());
            }
        }
        assert!(worst <= 2.0 * f64::EPSILON, "{worst:e}");
        // The first angle and those beyond NEAR_BASE: the library's values, and a new base.
        let mut angle_base = AngleBase::UNSET;
        for angle in [0.01, 0.2] {
            assert_eq!(angle_base.sin_cos(angle), angle.sin_cos());
            assert_eq!(angle_base.angle, angle);
        }
        assert!(angle_base.sin_cos(f64::NAN).0.is_nan());
        assert_eq!(angle_base.angle, 0.2, "a NaN does not become the base");
    }
}
