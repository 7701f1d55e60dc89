//! The scalar the plant's equations are evaluated in: `f64` to simulate, or a dual number
//! (value and directional derivative, forward-mode automatic differentiation) for the exact
//! partial derivatives an FMU reports. The kinematics, contact forces and dynamics are written
//! once, generic over [`Real`]; the parts that need only the field's arithmetic (the finger's
//! frames, Jacobians and inertia) over [`Arithmetic`], which the sweep's lanes
//! (`general::lanes`) have too.

use nalgebra::{ClosedAddAssign, ClosedDivAssign, ClosedMulAssign, ClosedSubAssign};
use nalgebra::{RealField, SMatrix, Scalar};
use num_dual::Dual64;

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

/// A real scalar of the plant's equations.
pub(crate) trait Real: Arithmetic + RealField {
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

impl Real for f64 {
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
impl Real for Dual64 {
    fn joint_sin_cos(self, _base: &mut AngleBase) -> (Dual64, Dual64) {
        nalgebra::ComplexField::sin_cos(self)
    }
}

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
