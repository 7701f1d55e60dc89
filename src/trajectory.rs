//! The task planner of Fig. 2: a trapezoidal velocity profile for the desired object motion
//! (Sec. 4.1).

use crate::validation::{ensure_finite, ensure_positive, ParameterError};

/// Desired object motion at one instant: position x_d (m), velocity v_d (m/s) and
/// acceleration a_d (m/s^2).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Reference {
    /// Desired object position x_d (m).
    pub position: f64,
    /// Desired object velocity v_d (m/s).
    pub velocity: f64,
    /// Desired object acceleration a_d (m/s^2).
    pub acceleration: f64,
}

/// A rest-to-rest move along x with a trapezoidal velocity profile: accelerate for
/// `accel_fraction * t_move`, cruise, brake for the same time as the acceleration.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TrapezoidalTrajectory {
    /// Position where the move starts, x_d before `t_start` (m).
    pub x_start: f64,
    /// Distance travelled, x_travel (m); negative moves towards -x.
    pub x_travel: f64,
    /// Duration of the move, t_move (s).
    pub t_move: f64,
    /// Share of the move spent accelerating (and the same share braking), accel_fraction,
    /// in (0, 0.5]; 0.5 gives a triangular profile.
    pub accel_fraction: f64,
    /// Time at which the move starts, t_start (s).
    pub t_start: f64,
}

/// Relative width of the band around a corner time inside which a sample counts as being at the
/// corner: sample times built as `k * T_c` miss the corner by a few ulps.
const CORNER_TOLERANCE: f64 = 1e-9;

impl TrapezoidalTrajectory {
    /// Checks every field; errors name the variable and the bound.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ensure_finite("x_start", self.x_start)?;
        ensure_finite("x_travel", self.x_travel)?;
        ensure_positive("t_move", self.t_move, "s")?;
        ensure_finite("t_start", self.t_start)?;
        if !(self.accel_fraction > 0.0 && self.accel_fraction <= 0.5) {
            return Err(ParameterError::OutOfRange {
                name: "accel_fraction".into(),
                value: self.accel_fraction,
                bound: "must lie in (0, 0.5]".into(),
            });
        }
        Ok(())
    }

    /// Cruise velocity (m/s).
    pub fn cruise_velocity(&self) -> f64 {
        self.x_travel / (self.t_move * (1.0 - self.accel_fraction))
    }

    /// Magnitude-signed acceleration of the first phase (m/s^2).
    pub fn peak_acceleration(&self) -> f64 {
        self.cruise_velocity() / (self.accel_fraction * self.t_move)
    }

    /// Desired motion at time `t` (s). Position and velocity are continuous; the acceleration
    /// is right-continuous, so a sample at a corner takes the value of the phase that starts
    /// there.
    pub fn evaluate(&self, t: f64) -> Reference {
        let accel_time = self.accel_fraction * self.t_move;
        let v = self.cruise_velocity();
        let a = self.peak_acceleration();
        let tolerance = CORNER_TOLERANCE * self.t_move;
        // Time since the start of the move, snapped onto a corner when within the tolerance.
        let mut tau = t - self.t_start;
        for corner in [0.0, accel_time, self.t_move - accel_time, self.t_move] {
            if (tau - corner).abs() <= tolerance {
                tau = corner;
            }
        }
        let x0 = self.x_start;
        if tau < 0.0 {
            Reference {
                position: x0,
                velocity: 0.0,
                acceleration: 0.0,
            }
        } else if tau < accel_time {
            Reference {
                position: x0 + 0.5 * a * tau * tau,
                velocity: a * tau,
                acceleration: a,
            }
        } else if tau < self.t_move - accel_time {
            Reference {
                position: x0 + 0.5 * a * accel_time * accel_time + v * (tau - accel_time),
                velocity: v,
                acceleration: 0.0,
            }
        } else if tau < self.t_move {
            let remaining = self.t_move - tau;
            Reference {
                position: x0 + self.x_travel - 0.5 * a * remaining * remaining,
                velocity: a * remaining,
                acceleration: -a,
            }
        } else {
            Reference {
                position: x0 + self.x_travel,
                velocity: 0.0,
                acceleration: 0.0,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> TrapezoidalTrajectory {
        TrapezoidalTrajectory {
            x_start: 0.0,
            x_travel: 0.032,
            t_move: 1.6,
            accel_fraction: 0.25,
            t_start: 0.0,
        }
    }

    #[test]
    fn corners_are_exact() {
        let trajectory = paper();
        let v = trajectory.cruise_velocity();
        let a = trajectory.peak_acceleration();
        assert!((v - 0.032 / 1.2).abs() < 1e-17 && (a - v / 0.4).abs() < 1e-16);
        let at_accel_end = trajectory.evaluate(0.4);
        assert!((at_accel_end.position - 0.5 * a * 0.16).abs() < 1e-15);
        assert_eq!(at_accel_end.velocity, v);
        assert_eq!(at_accel_end.acceleration, 0.0);
        // 600 * 0.002 is 1.2000000000000002: still the braking corner.
        let braking = trajectory.evaluate(600.0 * 0.002);
        assert_eq!(braking.acceleration, -a);
        assert!((braking.position - (0.032 - 0.5 * a * 0.16)).abs() < 1e-15);
        let end = trajectory.evaluate(1.6);
        assert_eq!(end.position, 0.032);
        assert_eq!(end.velocity, 0.0);
        assert_eq!(end.acceleration, 0.0);
        assert_eq!(trajectory.evaluate(0.0).acceleration, a);
        assert_eq!(trajectory.evaluate(-1.0).position, 0.0);
    }

    #[test]
    fn mean_velocity_is_the_papers() {
        let trajectory = paper();
        assert!((trajectory.evaluate(1.6).position / 1.6 - 0.02).abs() < 1e-15);
    }

    #[test]
    fn velocity_is_the_derivative_of_position() {
        let trajectory = paper();
        let h = 1e-7;
        for k in 1..160 {
            let t = k as f64 * 0.01 + 0.003;
            let numeric = (trajectory.evaluate(t + h).position
                - trajectory.evaluate(t - h).position)
                / (2.0 * h);
            assert!(
                (numeric - trajectory.evaluate(t).velocity).abs() < 1e-8,
                "t = {t}"
            );
        }
    }

    #[test]
    fn rejects_bad_acceleration_share() {
        for bad in [0.0, 0.51, f64::NAN] {
            let trajectory = TrapezoidalTrajectory {
                accel_fraction: bad,
                ..paper()
            };
            let error = trajectory.validate().unwrap_err().to_string();
            assert!(error.contains("accel_fraction"), "{error}");
        }
    }
}
