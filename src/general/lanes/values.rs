//! The lane scalar `Lanes<N>` and its mask `LaneMask<N>`: every operation element by element,
//! each lane the `f64` operation.

use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use nalgebra::SMatrix;

use crate::general::joint::JointKind;
use crate::general::scalar::{Arithmetic, FingerAngles, JointSines, Masked, MAX_FINGER_JOINTS};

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
        joints: impl Iterator<Item = JointKind>,
        q: &[Lanes<N>],
        bases: &mut [FingerAngles; N],
    ) -> JointSines<Lanes<N>> {
        let mut sines = [(Lanes::splat(0.0), Lanes::splat(1.0)); MAX_FINGER_JOINTS];
        for (j, kind) in joints.enumerate() {
            if kind == JointKind::Revolute {
                for (lane, base) in bases.iter_mut().enumerate() {
                    let (sin, cos) = base[j].sin_cos(q[j].0[lane]);
                    (sines[j].0 .0[lane], sines[j].1 .0[lane]) = (sin, cos);
                }
            }
        }
        sines
    }
}
