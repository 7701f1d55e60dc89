//! The Runge-Kutta stages of the general plant in any scalar with masks: one run's in `f64`,
//! or several runs' at once in lanes (`general::lanes`), each lane the `f64` arithmetic of its
//! run. The contact set is frozen within a step (one per lane).

use nalgebra::DVector;

use super::data::{Layout, Stages};
use super::equations::{configure, dynamics, normalise, write_rate};
use crate::general::hand::HandModel;
use crate::general::integrator::Tableau;
use crate::general::scalar::Masked;
use crate::general::terms::HandTerms;

/// What a stage evaluation holds fixed: the joint torques (N m or N) and the contact set.
pub(crate) type Held<'a, T> = (&'a [T], &'a [<T as Masked>::Mask]);

impl<T: Masked> Stages<T> {
    /// The scratch for `hand`'s plant, its terms `terms` (the hand's, or the lanes' constants).
    pub(crate) fn new(hand: &HandModel, terms: HandTerms<T>) -> Stages<T> {
        let dimension = Layout::of(hand).dimension();
        Stages {
            stage: DVector::zeros(dimension),
            terms,
            estimate: DVector::zeros(dimension),
            k: std::array::from_fn(|_| DVector::zeros(dimension)),
            accelerations: vec![T::zero(); hand.joint_count()],
            object_acceleration: vec![T::zero(); hand.object_degrees_of_freedom().len()],
        }
    }

    /// k[index] <- the rate at `stage` with `held` fixed; its terms stay in `terms`.
    #[inline(always)]
    pub(crate) fn rate_at_stage(
        &mut self,
        (hand, bases): (&HandModel, &mut [T::Bases]),
        layout: Layout,
        (torques, closed): Held<T>,
        index: usize,
    ) {
        configure(
            (&mut self.terms, bases),
            hand,
            layout,
            self.stage.as_slice(),
        );
        self.terms.set_forces(hand, Some(closed));
        dynamics(
            hand,
            &self.terms,
            torques,
            &mut self.accelerations,
            &mut self.object_acceleration,
        );
        write_rate(
            layout,
            &self.terms,
            self.stage.as_slice(),
            &self.accelerations,
            &self.object_acceleration,
            self.k[index].as_mut_slice(),
        );
    }

    /// The stages of `tableau` over `h` (s, per lane) from `state` (k_0 set): the new state in
    /// `stage`, and f of it, with `held` fixed, in k[stages] (its terms in `terms`).
    #[inline(always)]
    pub(crate) fn run(
        &mut self,
        (hand, bases): (&HandModel, &mut [T::Bases]),
        (layout, state): (Layout, &DVector<T>),
        (h, tableau): (T, &Tableau),
        held: Held<T>,
    ) {
        let count = tableau.weights.len();
        for stage in 1..=count {
            let coefficients = if stage < count {
                tableau.nodes[stage]
            } else {
                tableau.weights
            };
            self.stage.copy_from(state);
            for (r, &coefficient) in coefficients.iter().enumerate() {
                if coefficient != 0.0 {
                    self.stage
                        .axpy(h * T::from(coefficient), &self.k[r], T::one());
                }
            }
            normalise(self.stage.as_mut_slice(), layout);
            self.rate_at_stage((hand, bases), layout, held, stage);
        }
    }

    /// `estimate` <- the embedded pair's sum e_r k_r of the stages; false for a tableau
    /// without one.
    pub(crate) fn error_vector(&mut self, tableau: &Tableau) -> bool {
        let Some((weights, last)) = tableau.error else {
            return false;
        };
        self.estimate.copy_from(&self.k[tableau.weights.len()]);
        // As nalgebra's scale_mut of an f64 vector: each entry times `last`.
        for value in self.estimate.iter_mut() {
            *value *= T::from(last);
        }
        for (r, &weight) in weights.iter().enumerate() {
            if weight != 0.0 {
                self.estimate.axpy(T::from(weight), &self.k[r], T::one());
            }
        }
        true
    }
}

/// The error of a step of length `h` (s) in units of `tolerance`: the RMS over the state of
/// the error estimate `estimate` times h, each component scaled by 1 + the larger magnitude
/// of its `old` (step start) and `new` (step end) values.
#[inline]
pub(crate) fn error_norm(
    (h, tolerance): (f64, f64),
    estimate: impl Iterator<Item = f64>,
    old: impl Iterator<Item = f64>,
    new: impl Iterator<Item = f64>,
    dimension: usize,
) -> f64 {
    let sum: f64 = estimate
        .zip(old.zip(new))
        .map(|(estimate, (old, new))| {
            let scale = tolerance * (1.0 + old.abs().max(new.abs()));
            (h * estimate / scale).powi(2)
        })
        .sum();
    (sum / dimension as f64).sqrt()
}
