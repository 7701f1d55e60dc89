//! The plants of up to L runs advanced together over one control period: the interface the
//! laned closed loop and the sweeps call.

use crate::general::error::GeneralError;
use crate::general::hand::HandModel;
use crate::general::plant::HandData;

/// One run's plant, as the lanes advance it: its hand, its data and the joint torques held
/// (N m for revolute, N for prismatic joints).
pub struct LaneRun<'a> {
    /// The run's hand.
    pub hand: &'a HandModel,
    /// The run's plant, advanced in place.
    pub plant: &'a mut HandData,
    /// The joint torques held over the advance (N m or N).
    pub torques: &'a [f64],
}

/// Advances every run (1 to L of them) `duration` seconds with its torques held. Each run's
/// plant ends bit for bit where `run.plant.advance(run.hand, run.torques, duration)` would
/// have put it, with the same result (entry r of the array is run r's; entries past
/// `runs.len()` are Ok(())). Runs whose hands cannot share lanes are advanced one by one.
///
/// This body advances the runs one by one through `HandData::advance`, which meets the
/// contract exactly; the laned body replaces it without changing the signature. Runs past L
/// are not advanced (the array has no entry for them).
pub fn advance_in_lanes<const L: usize>(
    runs: &mut [LaneRun<'_>],
    duration: f64,
) -> [Result<(), GeneralError>; L] {
    let mut results = std::array::from_fn(|_| Ok(()));
    for (result, run) in results.iter_mut().zip(runs.iter_mut()) {
        *result = run.plant.advance(run.hand, run.torques, duration);
    }
    results
}
