//! Figures of merit of a run: tracking error, deformation swing, contact loss, peaks. They are
//! accumulated sample by sample, so a run need not be stored to be measured.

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

/// Names of the metrics in the order of [`Metrics::values`], with their units.
pub const METRIC_COLUMNS: [(&str, &str); 9] = [
    ("max_tracking_error", "m"),
    ("rms_tracking_error", "m"),
    ("swing_first", "m"),
    ("swing_last", "m"),
    ("growth_ratio", "1"),
    ("contact_lost", "1"),
    ("contact_lost_at", "s"),
    ("peak_torque", "N m"),
    ("peak_gamma", "N m"),
];

/// Running extremes of each fingertip's deformation over a time window.
#[derive(Clone, Debug)]
struct SwingWindow {
    from: f64,
    to: f64,
    low: Vec<f64>,
    high: Vec<f64>,
}

impl SwingWindow {
    fn new(from: f64, to: f64) -> Self {
        SwingWindow {
            from,
            to,
            low: Vec::new(),
            high: Vec::new(),
        }
    }

    fn add(&mut self, sample: &Sample, tolerance: f64) {
        if sample.time < self.from - tolerance || sample.time > self.to + tolerance {
            return;
        }
        if self.low.is_empty() {
            self.low = vec![f64::INFINITY; sample.d.len()];
            self.high = vec![f64::NEG_INFINITY; sample.d.len()];
        }
        for (i, &d) in sample.d.iter().enumerate() {
            self.low[i] = self.low[i].min(d);
            self.high[i] = self.high[i].max(d);
        }
    }

    fn swing(&self) -> f64 {
        self.high
            .iter()
            .zip(&self.low)
            .map(|(high, low)| high - low)
            .fold(0.0, f64::max)
    }
}

/// Accumulates [`Metrics`] one sample at a time (allocates once, at the first sample).
#[derive(Clone, Debug)]
pub struct MetricsAccumulator {
    start: f64,
    end: f64,
    tolerance: f64,
    count: usize,
    squared_error_sum: f64,
    max_tracking_error: f64,
    first: SwingWindow,
    last: SwingWindow,
    contact_lost_at: Option<f64>,
    peak_torque: f64,
    peak_gamma: f64,
}

fn peak(values: &[f64]) -> f64 {
    values.iter().map(|v| v.abs()).fold(0.0, f64::max)
}

impl MetricsAccumulator {
    /// An empty accumulator for the move of `trajectory`.
    pub fn new(trajectory: &TrapezoidalTrajectory) -> Self {
        let start = trajectory.t_start;
        let end = trajectory.t_start + trajectory.t_move;
        MetricsAccumulator {
            start,
            end,
            tolerance: 1e-9 * trajectory.t_move,
            count: 0,
            squared_error_sum: 0.0,
            max_tracking_error: 0.0,
            first: SwingWindow::new(start, start + SWING_WINDOW),
            last: SwingWindow::new(end - SWING_WINDOW, end),
            contact_lost_at: None,
            peak_torque: 0.0,
            peak_gamma: 0.0,
        }
    }

    /// Takes one sample into account (samples outside the move are ignored).
    pub fn add(&mut self, sample: &Sample) {
        if sample.time < self.start - self.tolerance || sample.time > self.end + self.tolerance {
            return;
        }
        self.count += 1;
        self.squared_error_sum += sample.e_o * sample.e_o;
        self.max_tracking_error = self.max_tracking_error.max(sample.e_o.abs());
        self.first.add(sample, self.tolerance);
        self.last.add(sample, self.tolerance);
        if self.contact_lost_at.is_none() && sample.contact.iter().any(|c| !c) {
            self.contact_lost_at = Some(sample.time);
        }
        self.peak_torque = self.peak_torque.max(peak(&sample.tau));
        self.peak_gamma = self.peak_gamma.max(peak(&sample.gamma));
    }

    /// The metrics of the samples added so far.
    pub fn finish(&self) -> Metrics {
        let swing_first = self.first.swing();
        let swing_last = self.last.swing();
        Metrics {
            max_tracking_error: self.max_tracking_error,
            rms_tracking_error: (self.squared_error_sum / self.count.max(1) as f64).sqrt(),
            swing_first,
            swing_last,
            growth_ratio: swing_last / swing_first,
            contact_lost_at: self.contact_lost_at,
            peak_torque: self.peak_torque,
            peak_gamma: self.peak_gamma,
        }
    }
}

impl Metrics {
    /// Computes the metrics of `samples` over the move of `trajectory`.
    pub fn of(samples: &[Sample], trajectory: &TrapezoidalTrajectory) -> Metrics {
        let mut accumulator = MetricsAccumulator::new(trajectory);
        samples.iter().for_each(|sample| accumulator.add(sample));
        accumulator.finish()
    }

    /// The metrics written by [`Metrics::values`] (`contact_lost` follows from
    /// `contact_lost_at`); None for a missing value other than `contact_lost_at`.
    pub fn from_values(values: &[Option<f64>; 9]) -> Option<Metrics> {
        Some(Metrics {
            max_tracking_error: values[0]?,
            rms_tracking_error: values[1]?,
            swing_first: values[2]?,
            swing_last: values[3]?,
            growth_ratio: values[4]?,
            contact_lost_at: values[6],
            peak_torque: values[7]?,
            peak_gamma: values[8]?,
        })
    }

    /// The values in the order of [`METRIC_COLUMNS`]; `contact_lost_at` is None when contact
    /// was never lost.
    pub fn values(&self) -> [Option<f64>; 9] {
        [
            Some(self.max_tracking_error),
            Some(self.rms_tracking_error),
            Some(self.swing_first),
            Some(self.swing_last),
            Some(self.growth_ratio),
            Some(if self.contact_lost_at.is_some() {
                1.0
            } else {
                0.0
            }),
            self.contact_lost_at,
            Some(self.peak_torque),
            Some(self.peak_gamma),
        ]
    }
}

/// How far a fingertip's deformation overshoots the change the first corner of the
/// trapezoid asks for (issue 10, item 5): at t_start the desired acceleration jumps, and the
/// deformation must move from its value before the corner to the one that carries the new
/// contact force. The needed change is the mean deformation over the second half of the first
/// acceleration phase minus the value before the corner; the overshoot is the largest excursion
/// beyond it within the first half, as a share of the needed change (0: none; 0.5: 50 % past
/// it). Per fingertip, in the order of `Sample::d`.
pub fn corner_overshoot(samples: &[Sample], trajectory: &TrapezoidalTrajectory) -> Vec<f64> {
    let corner = trajectory.t_start;
    let half = 0.5 * trajectory.accel_fraction * trajectory.t_move;
    let fingers = samples.first().map_or(0, |s| s.d.len());
    (0..fingers)
        .map(|i| {
            let before = samples
                .iter()
                .take_while(|s| s.time <= corner)
                .last()
                .map_or(f64::NAN, |s| s.d[i]);
            let settled: Vec<f64> = samples
                .iter()
                .filter(|s| s.time > corner + half && s.time <= corner + 2.0 * half)
                .map(|s| s.d[i])
                .collect();
            let needed = settled.iter().sum::<f64>() / settled.len() as f64 - before;
            let furthest = samples
                .iter()
                .filter(|s| s.time > corner && s.time <= corner + half)
                .map(|s| (s.d[i] - before) / needed)
                .fold(f64::NEG_INFINITY, f64::max);
            (furthest - 1.0).max(0.0)
        })
        .collect()
}
