//! Figures of merit of a run: tracking error, deformation swing, contact loss, peaks.

use crate::simulation::Sample;
use crate::trajectory::TrapezoidalTrajectory;

/// Length of the windows at the start and at the end of the move over which the deformation
/// swing is measured (s).
pub const SWING_WINDOW: f64 = 0.4;

/// Metrics over the move [t_start, t_start + t_move].
#[derive(Clone, Debug, PartialEq)]
pub struct Metrics {
    /// max |e_o| over the move (m).
    pub max_tracking_error: f64,
    /// RMS of e_o over the move (m).
    pub rms_tracking_error: f64,
    /// Largest max(d) - min(d) of any fingertip over the first 0.4 s of the move (m).
    pub swing_first: f64,
    /// The same over the last 0.4 s of the move (m).
    pub swing_last: f64,
    /// swing_last / swing_first: above 1 the deformation oscillation grows.
    pub growth_ratio: f64,
    /// First sample time in the move at which some fingertip had lost contact (s).
    pub contact_lost_at: Option<f64>,
    /// max |tau_i| over the move (N m).
    pub peak_torque: f64,
    /// max |gamma_i| (fundamental) over the move (N m).
    pub peak_gamma: f64,
}

fn swing(samples: &[&Sample]) -> f64 {
    let fingers = samples.first().map_or(0, |s| s.d.len());
    (0..fingers)
        .map(|i| {
            let values = samples.iter().map(|s| s.d[i]);
            let high = values.clone().fold(f64::NEG_INFINITY, f64::max);
            let low = values.fold(f64::INFINITY, f64::min);
            high - low
        })
        .fold(0.0, f64::max)
}

impl Metrics {
    /// Computes the metrics of `samples` over the move of `trajectory`.
    pub fn of(samples: &[Sample], trajectory: &TrapezoidalTrajectory) -> Metrics {
        let start = trajectory.t_start;
        let end = trajectory.t_start + trajectory.t_move;
        let tolerance = 1e-9 * trajectory.t_move;
        let within = |s: &&Sample, from: f64, to: f64| {
            s.time >= from - tolerance && s.time <= to + tolerance
        };
        let in_move: Vec<&Sample> = samples.iter().filter(|s| within(s, start, end)).collect();
        let first: Vec<&Sample> = samples
            .iter()
            .filter(|s| within(s, start, start + SWING_WINDOW))
            .collect();
        let last: Vec<&Sample> = samples
            .iter()
            .filter(|s| within(s, end - SWING_WINDOW, end))
            .collect();
        let count = in_move.len().max(1) as f64;
        let peak = |field: fn(&Sample) -> &Vec<f64>| {
            in_move
                .iter()
                .flat_map(|s| field(s).iter().map(|v| v.abs()))
                .fold(0.0, f64::max)
        };
        let swing_first = swing(&first);
        let swing_last = swing(&last);
        Metrics {
            max_tracking_error: in_move.iter().map(|s| s.e_o.abs()).fold(0.0, f64::max),
            rms_tracking_error: (in_move.iter().map(|s| s.e_o * s.e_o).sum::<f64>() / count).sqrt(),
            swing_first,
            swing_last,
            growth_ratio: swing_last / swing_first,
            contact_lost_at: in_move
                .iter()
                .find(|s| s.contact.iter().any(|c| !c))
                .map(|s| s.time),
            peak_torque: peak(|s| &s.tau),
            peak_gamma: peak(|s| &s.gamma),
        }
    }
}
