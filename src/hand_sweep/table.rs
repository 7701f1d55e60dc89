//! A hand sweep's `runs.csv`: the run index, the axis values and the grasp metrics of every
//! run, as `softfinger sweep` writes it and the Python `softfinger.sweep` reads it; the metrics
//! as one row of numbers for arrays (the Python extension's).

use super::{GraspMetrics, HandRunResult, HandSweep};

/// The metric columns before the per-DOF errors.
const LEADING_COLUMNS: [&str; 5] = [
    "min_friction_margin",
    "slip_risk_samples",
    "min_normal_force",
    "max_position_error",
    "max_rotation_error",
];

/// The metric columns after the per-DOF errors.
const TRAILING_COLUMNS: [&str; 3] = ["samples", "diverged", "diverged_at"];

impl HandSweep {
    /// The metric columns of runs.csv after the axes, in order (`max_error_<dof>` per active
    /// object DOF).
    pub fn metric_columns(&self) -> Vec<String> {
        let dofs = self.base.object.degrees_of_freedom.iter();
        LEADING_COLUMNS
            .iter()
            .map(|name| name.to_string())
            .chain(dofs.map(|dof| format!("max_error_{}", dof.name())))
            .chain(TRAILING_COLUMNS.iter().map(|name| name.to_string()))
            .collect()
    }

    /// runs.csv: a header (`run`, the axes, [`Self::metric_columns`]), then one row per result;
    /// numbers in full precision, so that they read back exactly.
    pub fn runs_csv(&self, results: &[HandRunResult]) -> Result<Vec<u8>, csv::Error> {
        let mut writer = csv::Writer::from_writer(Vec::new());
        let header = std::iter::once("run".to_string())
            .chain(self.plan.axes.iter().cloned())
            .chain(self.metric_columns());
        writer.write_record(header)?;
        for result in results {
            let row = std::iter::once(result.run.to_string())
                .chain(result.values.iter().map(|value| format!("{value:?}")))
                .chain(result.metrics.texts());
            writer.write_record(row)?;
        }
        writer
            .into_inner()
            .map_err(|error| error.into_error().into())
    }
}

impl GraspMetrics {
    /// The metrics as numbers in the order of [`HandSweep::metric_columns`]: counts as
    /// integers, `diverged` 1 or 0, `diverged_at` NaN for a run that did not diverge.
    pub fn numbers(&self) -> Vec<f64> {
        let mut numbers = vec![
            self.min_friction_margin,
            self.slip_risk_samples as f64,
            self.min_normal_force,
            self.max_position_error,
            self.max_rotation_error,
        ];
        numbers.extend(&self.max_error);
        numbers.extend([
            self.samples as f64,
            f64::from(u8::from(self.diverged_at.is_some())),
            self.diverged_at.unwrap_or(f64::NAN),
        ]);
        numbers
    }

    /// The metrics from [`Self::numbers`], or a message naming what does not fit (a count
    /// that is not a whole number, a `diverged` other than 0 or 1 or not matching
    /// `diverged_at`, a row of the wrong length).
    pub fn from_numbers(numbers: &[f64]) -> Result<GraspMetrics, String> {
        let fixed = LEADING_COLUMNS.len() + TRAILING_COLUMNS.len();
        let Some(dofs) = numbers.len().checked_sub(fixed) else {
            return Err(format!(
                "{} metrics: at least {fixed} needed",
                numbers.len()
            ));
        };
        let count = |index: usize| -> Result<u64, String> {
            let value = numbers[index];
            if value.fract() == 0.0 && (0.0..=u64::MAX as f64).contains(&value) {
                Ok(value as u64)
            } else {
                Err(format!("metric {index} = {value}: not a count"))
            }
        };
        let trailing = LEADING_COLUMNS.len() + dofs;
        let diverged_at = numbers[trailing + 2];
        let diverged_at = match count(trailing + 1)? {
            0 if diverged_at.is_nan() => None,
            1 if !diverged_at.is_nan() => Some(diverged_at),
            flag => {
                return Err(format!(
                    "diverged = {flag} with diverged_at = {diverged_at}: use 0 and NaN or 1 and \
                     the time"
                ))
            }
        };
        Ok(GraspMetrics {
            min_friction_margin: numbers[0],
            slip_risk_samples: count(1)?,
            min_normal_force: numbers[2],
            max_position_error: numbers[3],
            max_rotation_error: numbers[4],
            max_error: numbers[LEADING_COLUMNS.len()..trailing].to_vec(),
            samples: count(trailing)?,
            diverged_at,
        })
    }

    /// The metrics as runs.csv writes them (an empty `diverged_at` for a run that did not
    /// diverge).
    fn texts(&self) -> Vec<String> {
        let mut texts = vec![
            format!("{:?}", self.min_friction_margin),
            self.slip_risk_samples.to_string(),
            format!("{:?}", self.min_normal_force),
            format!("{:?}", self.max_position_error),
            format!("{:?}", self.max_rotation_error),
        ];
        texts.extend(self.max_error.iter().map(|error| format!("{error:?}")));
        texts.extend([
            self.samples.to_string(),
            u8::from(self.diverged_at.is_some()).to_string(),
            self.diverged_at
                .map_or(String::new(), |time| format!("{time:?}")),
        ]);
        texts
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn metrics(diverged_at: Option<f64>) -> GraspMetrics {
        GraspMetrics {
            min_friction_margin: -0.125,
            slip_risk_samples: 7,
            min_normal_force: 0.1 + 0.2,
            max_position_error: 1e-7,
            max_rotation_error: 3e-9,
            max_error: vec![1e-7, 2e-8, 3e-9],
            samples: 751,
            diverged_at,
        }
    }

    #[test]
    fn numbers_read_back_exactly() {
        for diverged_at in [None, Some(0.734)] {
            let metrics = metrics(diverged_at);
            assert_eq!(GraspMetrics::from_numbers(&metrics.numbers()), Ok(metrics));
        }
    }

    #[test]
    fn inconsistent_numbers_are_refused() {
        let mut numbers = metrics(None).numbers();
        numbers[1] = 2.5;
        let error = GraspMetrics::from_numbers(&numbers).unwrap_err();
        assert!(error.contains("not a count"), "{error}");
        let mut numbers = metrics(None).numbers();
        let last = numbers.len() - 1;
        numbers[last] = 0.5;
        let error = GraspMetrics::from_numbers(&numbers).unwrap_err();
        assert!(error.contains("diverged = 0"), "{error}");
        let error = GraspMetrics::from_numbers(&[0.0; 3]).unwrap_err();
        assert!(error.contains("at least 8"), "{error}");
    }
}
