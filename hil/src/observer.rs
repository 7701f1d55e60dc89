//! The contact forces and the object's motion of a hand without tactile pads, from a model
//! of the hand: a steady-state Kalman filter around the physics core's planar plant.
//!
//! Servos and drives measure finger positions and velocities (and the motor current or torque),
//! not the object. The observer carries the whole state of the hand and the object,
//! `z = [x_1, x_2, v_1, v_2, x_o, v_o]` (m, m/s), and each period
//!
//! 1. **predicts** it over the period the reading covers with the planar plant's own equations
//!    (`softfinger::plant::PlantModel`, eqs. 2, 3, 15, 16, 35, 38: the plant the emulated hand
//!    integrates, with its contact events), driven by the joint torque the drive applied (its
//!    measured torque, else the command the host sent, which the reading carries as the current)
//!    less the calibration's friction `b_i phi_i' + c_i sign(phi_i')`;
//! 2. **corrects** it with the measured finger positions (and velocities, when the drive
//!    reports them): `z += L_s (y - C z)`, with `L_s` the steady-state Kalman gain of the
//!    sampled linear model of the contact set `s` the prediction ends in.
//!
//! The gain comes from the discrete Riccati equation of `z_k+1 = A_s z_k + w_k`,
//! `y_k = C z_k + e_k`, `A_s = exp(M_s T_c)` (the plant's generator in set `s`), with a
//! white force disturbance held over each period on every body ([`FINGER_DISTURBANCE`] on each
//! finger, [`OBJECT_DISTURBANCE`] on the object: what the model does not know, the drive's
//! current loop, friction and the model's own error), and the readings' quantisation as their
//! noise (one count or one velocity unit over sqrt 12). With no finger on the object the object
//! is not observable and its gain rows are zero: it moves on as the model says.
//!
//! The outputs are the estimated state's: contact forces `K_i d_i + B_i d_i'` (eq. 2, unilateral),
//! the contact flags, the object's position and velocity and the finger velocities.
//! docs/hil-drives.md gives the derivation's numbers and the measured errors.

use nalgebra::{DMatrix, SMatrix, SVector};
use softfinger::plant::{PlantData, PlantModel};
use softfinger::{ContactLaw, ParameterError, Parameters};

use crate::calibration::Calibration;
use crate::driver::FingerMeasurement;

/// Fingers of the planar hand.
const FINGERS: usize = 2;
/// States the observer corrects: finger positions and velocities, object position and velocity.
const STATES: usize = 2 * FINGERS + 2;
/// Contact sets of two fingers.
const SETS: usize = 1 << FINGERS;
/// Standard deviation of the unknown force on each finger, held over a period (N): friction
/// the calibration does not give, the drive's current loop, a command acting late. Chosen from
/// case E's closed loops through the emulated drives against 0.05 N (docs/hil-drives.md, The
/// observer, gives both).
pub const FINGER_DISTURBANCE: f64 = 0.02;
/// Standard deviation of the unknown force on the object, held over a period (N): what a
/// fingertip stiffness or object mass off by a few per cent makes of case E's grasp.
pub const OBJECT_DISTURBANCE: f64 = 0.02;
/// Longest prediction of one reading (s): a clock that jumps further is not followed.
const LONGEST_PREDICTION: f64 = 1.0;

type StateVector = SVector<f64, STATES>;
/// The readings' variances or values: x_1, x_2, v_1, v_2.
type Readings = SVector<f64, { 2 * FINGERS }>;
/// A square matrix over the corrected states.
pub type Square = SMatrix<f64, STATES, STATES>;

/// The observer's model: the plant, its gains and the friction the prediction subtracts.
#[derive(Clone, Debug)]
pub struct Observer {
    plant: PlantModel,
    /// L_s with position and velocity readings: columns x_1, x_2, v_1, v_2.
    full_gain: [SMatrix<f64, STATES, { 2 * FINGERS }>; SETS],
    /// L_s with position readings only.
    position_gain: [SMatrix<f64, STATES, FINGERS>; SETS],
    /// b_i, viscous friction at the motor (N m s/rad).
    viscous_friction: [f64; FINGERS],
    /// c_i, Coulomb friction at the motor (N m).
    coulomb_friction: [f64; FINGERS],
    /// Joint torque per ampere of motor current, the axis sign included (N m/A).
    torque_per_ampere: [f64; FINGERS],
    /// d0_i, the initial deformations that place the object at the first reading (m).
    initial_deformation: [f64; FINGERS],
    /// The plant's state at rest in the initial grasp, which the first reading moves.
    initial: PlantData,
    /// The control period the gains are for (s).
    period: f64,
}

/// What the observer cannot use.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ObserverError {
    /// The hand's parameters do not make a plant.
    #[error("the observer's model: {0}")]
    Model(#[from] ParameterError),
    /// A reading or a torque is not a number.
    #[error("finger {finger}: {what} = {value} is not finite")]
    NotFinite {
        /// The finger (1-based).
        finger: usize,
        /// Which reading.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// The Riccati iteration did not settle (a model with an unobservable unstable mode).
    #[error("no steady-state gain for contact set {0:#04b}")]
    NoGain(u32),
}

impl Observer {
    /// The observer of the hand in `parameters` sampled every `period` (s), with the
    /// calibration's motor inertia (when given), friction, encoder and velocity units.
    pub fn new(
        parameters: &Parameters,
        calibration: &Calibration,
        period: f64,
    ) -> Result<Observer, ObserverError> {
        let mut parameters = parameters.clone();
        if calibration.motor_inertia.is_some() {
            for (i, finger) in parameters.fingers.iter_mut().enumerate() {
                finger.motor_inertia = calibration.motor_inertia(i);
            }
        }
        let plant = PlantModel::new(&parameters, ContactLaw::Unilateral, period)?;
        let position_noise: [f64; FINGERS] =
            std::array::from_fn(|i| calibration.metres_per_count(i) / 12f64.sqrt());
        let velocity_noise: [f64; FINGERS] = std::array::from_fn(|i| {
            calibration
                .velocity_resolution(i)
                .unwrap_or(calibration.metres_per_count(i) / period)
                / 12f64.sqrt()
        });
        let disturbance = disturbance_covariance(&plant, period);
        let variances = Readings::from([
            position_noise[0].powi(2),
            position_noise[1].powi(2),
            velocity_noise[0].powi(2),
            velocity_noise[1].powi(2),
        ]);
        let mut full_gain = [SMatrix::zeros(); SETS];
        let mut position_gain = [SMatrix::zeros(); SETS];
        for set in 0..SETS {
            let transition = transition(&plant, set as u32, period);
            let no_gain = ObserverError::NoGain(set as u32);
            full_gain[set] =
                kalman_gain(&transition, &disturbance, &variances).ok_or(no_gain.clone())?;
            position_gain[set] =
                kalman_gain(&transition, &disturbance, &variances).ok_or(no_gain)?;
        }
        Ok(Observer {
            full_gain,
            position_gain,
            viscous_friction: std::array::from_fn(|i| calibration.viscous_friction(i)),
            coulomb_friction: std::array::from_fn(|i| calibration.coulomb_friction(i)),
            torque_per_ampere: std::array::from_fn(|i| calibration.torque_for_current(i, 1.0)),
            initial_deformation: std::array::from_fn(|i| {
                parameters.fingertips[i].initial_deformation[0]
            }),
            initial: plant.initial_state(&parameters),
            plant,
            period,
        })
    }

    /// The state at the first reading: the fingers where they are measured, at rest, the object
    /// where the model's initial deformations `d0_i` place it from them (eq. 3), at rest.
    pub fn first(&self, fingers: &[FingerMeasurement]) -> Result<PlantData, ObserverError> {
        let mut state = self.initial.clone();
        let mut values = [0.0; STATES];
        let mut object = 0.0;
        for (i, finger) in fingers.iter().enumerate().take(FINGERS) {
            let position = finite(i, "position", finger.position)?;
            values[i] = position;
            object += position - self.plant.offset(i) - self.initial_deformation[i];
        }
        values[2 * FINGERS] = object / FINGERS as f64;
        self.plant.set_continuous_states(&mut state, &values);
        self.plant.update_contact_set(&mut state);
        Ok(state)
    }

    /// One reading `elapsed` (s) after the previous one: predicts over `elapsed` with the torque
    /// each finger's motor applied, then corrects with the readings. Allocates nothing.
    pub fn update(
        &self,
        state: &mut PlantData,
        elapsed: f64,
        fingers: &[FingerMeasurement],
    ) -> Result<(), ObserverError> {
        let mut measured = [0.0; 2 * FINGERS];
        let mut velocities = true;
        for (i, finger) in fingers.iter().enumerate().take(FINGERS) {
            measured[i] = finite(i, "position", finger.position)?;
            match finger.velocity {
                Some(velocity) => measured[FINGERS + i] = finite(i, "velocity", velocity)?,
                None => velocities = false,
            }
            let torque = match finger.motor_torque {
                Some(torque) => finite(i, "motor torque", torque)?,
                None => self.torque_per_ampere[i] * finite(i, "current", finger.current)?,
            };
            let (_, velocity) = self.plant.finger_motion(state, i);
            let joint_velocity = velocity / self.plant.transmission(i);
            let friction = self.viscous_friction[i] * joint_velocity
                + self.coulomb_friction[i]
                    * joint_velocity.signum()
                    * f64::from(joint_velocity != 0.0);
            self.plant.set_torque(state, i, torque - friction);
        }
        if elapsed > 0.0 {
            // Finite and positive: the advance cannot fail.
            let _ = self.plant.advance(state, elapsed.min(LONGEST_PREDICTION));
        }
        let set = (0..FINGERS).fold(0, |set, i| {
            set | (usize::from(self.plant.in_contact(state, i)) << i)
        });
        let values = state.values();
        let mut z = StateVector::from_column_slice(&values[..STATES]);
        let correction = if velocities {
            let innovation = Readings::from_fn(|row, _| measured[row] - z[row]);
            self.full_gain[set] * innovation
        } else {
            let innovation = SVector::<f64, FINGERS>::from_fn(|row, _| measured[row] - z[row]);
            self.position_gain[set] * innovation
        };
        z += correction;
        self.plant.set_continuous_states(state, z.as_slice());
        self.plant.update_contact_set(state);
        Ok(())
    }

    /// The plant the observer predicts with.
    pub fn plant(&self) -> &PlantModel {
        &self.plant
    }

    /// The gain with position and velocity readings in contact set `set` (bit i: finger i
    /// touches): rows x_1, x_2, v_1, v_2, x_o, v_o; columns the readings x_1, x_2, v_1, v_2.
    pub fn gain(&self, set: u32) -> &SMatrix<f64, STATES, { 2 * FINGERS }> {
        &self.full_gain[set as usize % SETS]
    }

    /// The estimation error's map over one period in contact set `set` with position and
    /// velocity readings, `e+ = (I - L_s C) A_s e`: its eigenvalues are the observer's poles.
    pub fn error_transition(&self, set: u32) -> Square {
        let output = SMatrix::<f64, { 2 * FINGERS }, STATES>::identity();
        let transition = transition(&self.plant, set % SETS as u32, self.period);
        (Square::identity() - self.gain(set) * output) * transition
    }
}

fn finite(finger: usize, what: &'static str, value: f64) -> Result<f64, ObserverError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ObserverError::NotFinite {
            finger: finger + 1,
            what,
            value,
        })
    }
}

/// A_s = exp(M_s T), the corrected states' block of the plant's propagator in contact set `set`
/// (the held torques and the constant do not enter the error's dynamics).
fn transition(plant: &PlantModel, set: u32, period: f64) -> Square {
    let propagator: DMatrix<f64> = (plant.generator_of(set) * period).exp();
    Square::from_fn(|row, column| propagator[(row, column)])
}

/// The covariance of one period's state change from a white force held over the period on each
/// finger and on the object: G G^T sigma^2 with G = [T^2 / 2m, T / m] on the body's position and
/// velocity.
fn disturbance_covariance(plant: &PlantModel, period: f64) -> Square {
    let mut covariance = Square::zeros();
    let mut add = |position: usize, velocity: usize, mass: f64, deviation: f64| {
        let mut column = StateVector::zeros();
        column[position] = period * period / (2.0 * mass);
        column[velocity] = period / mass;
        covariance += column * column.transpose() * deviation.powi(2);
    };
    for i in 0..FINGERS {
        add(i, FINGERS + i, plant.effective_mass(i), FINGER_DISTURBANCE);
    }
    add(
        2 * FINGERS,
        2 * FINGERS + 1,
        plant.object_mass(),
        OBJECT_DISTURBANCE,
    );
    covariance
}

/// The steady-state gain of the filter `z+ = z- + L (y - C z-)` for `z_k+1 = A z_k + w`,
/// `y = C z + e`, with `y` the first `M` readings of `[x_1, x_2, v_1, v_2]` (so `C = [I 0]`),
/// `Q` the covariance of w and `variances` the readings' noise: the discrete Riccati equation
/// iterated until the gain settles; none when it does not.
fn kalman_gain<const M: usize>(
    transition: &Square,
    disturbance: &Square,
    variances: &Readings,
) -> Option<SMatrix<f64, STATES, M>> {
    const ITERATIONS: usize = 100_000;
    let output = SMatrix::<f64, M, STATES>::identity();
    let noise = SMatrix::<f64, M, M>::from_diagonal(&variances.fixed_rows::<M>(0).into_owned());
    let mut covariance = *disturbance;
    let mut gain = SMatrix::<f64, STATES, M>::zeros();
    for _ in 0..ITERATIONS {
        let predicted = transition * covariance * transition.transpose() + disturbance;
        let innovation = output * predicted * output.transpose() + noise;
        let next = predicted * output.transpose() * innovation.try_inverse()?;
        covariance = (Square::identity() - next * output) * predicted;
        let change = (next - gain).abs().max();
        gain = next;
        if change <= 1e-13 * gain.abs().max() {
            return Some(gain);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::calibration::CIA402_CALIBRATION;

    fn observer() -> (Parameters, Observer) {
        let parameters = Parameters::paper_case_a();
        let calibration = Calibration::parse(CIA402_CALIBRATION, "cia402-pair.toml").unwrap();
        let observer = Observer::new(&parameters, &calibration, 0.002).unwrap();
        (parameters, observer)
    }

    fn at(position: [f64; FINGERS], velocity: Option<f64>, torque: f64) -> [FingerMeasurement; 2] {
        std::array::from_fn(|i| FingerMeasurement {
            position: position[i],
            velocity,
            motor_torque: Some(if i == 0 { torque } else { -torque }),
            ..FingerMeasurement::default()
        })
    }

    #[test]
    fn the_first_reading_places_the_object_by_the_initial_grasp() {
        let (parameters, observer) = observer();
        let plant = observer.plant();
        let rest = plant.initial_state(&parameters);
        let positions = std::array::from_fn(|i| plant.finger_motion(&rest, i).0 + 1e-6);
        let state = observer.first(&at(positions, None, 0.0)).unwrap();
        // Both fingers 1 um to the right: the object too, at rest, in the initial grasp.
        let (object, velocity) = plant.object_motion(&state);
        assert!((object - 1e-6).abs() < 1e-15 && velocity == 0.0);
        for i in 0..FINGERS {
            assert!(plant.in_contact(&state, i));
            let expected = parameters.fingertips[i].normal_stiffness()
                * parameters.fingertips[i].initial_deformation[0];
            assert!((plant.contact_force(&state, i) - expected).abs() < 1e-9);
        }
    }

    #[test]
    fn with_no_finger_on_the_object_it_stays_where_it_was_and_nothing_diverges() {
        let (parameters, observer) = observer();
        let plant = observer.plant();
        let rest = plant.initial_state(&parameters);
        let positions: [f64; FINGERS] = std::array::from_fn(|i| plant.finger_motion(&rest, i).0);
        let mut state = observer.first(&at(positions, Some(0.0), 0.0)).unwrap();
        let (object, _) = plant.object_motion(&state);
        // The fingers are measured 5 mm away from the object, moving off, for a second.
        let away = [positions[0] - 0.005, positions[1] + 0.005];
        for _ in 0..500 {
            let readings = at(away, Some(0.0), 0.0);
            observer.update(&mut state, 0.002, &readings).unwrap();
        }
        assert!(state.values().iter().all(|value| value.is_finite()));
        for (i, away) in away.iter().enumerate() {
            assert!(!plant.in_contact(&state, i));
            assert_eq!(plant.contact_force(&state, i), 0.0);
            assert!((plant.finger_motion(&state, i).0 - away).abs() < 1e-6);
        }
        // The grasp let go at once: the object keeps the little it was pushed, then coasts.
        let (moved, velocity) = plant.object_motion(&state);
        assert!(
            (moved - object).abs() < 1e-4 && velocity.abs() < 1e-3,
            "{moved} {velocity}"
        );
        assert_eq!(observer.gain(0).fixed_rows::<2>(4).abs().max(), 0.0);
    }

    #[test]
    fn a_reading_that_is_not_a_number_is_an_error_that_names_it() {
        let (parameters, observer) = observer();
        let plant = observer.plant();
        let rest = plant.initial_state(&parameters);
        let positions = std::array::from_fn(|i| plant.finger_motion(&rest, i).0);
        let mut state = observer.first(&at(positions, Some(0.0), 0.0)).unwrap();
        let before = state.clone();
        let mut readings = at(positions, Some(0.0), 0.0);
        readings[1].velocity = Some(f64::NAN);
        let error = observer.update(&mut state, 0.002, &readings).unwrap_err();
        assert_eq!(error.to_string(), "finger 2: velocity = NaN is not finite");
        assert_eq!(plant.object_motion(&state), plant.object_motion(&before));
        readings[1].velocity = Some(0.0);
        readings[0].motor_torque = Some(f64::INFINITY);
        let error = observer.update(&mut state, 0.002, &readings).unwrap_err();
        assert_eq!(
            error.to_string(),
            "finger 1: motor torque = inf is not finite"
        );
        let mut first = at(positions, None, 0.0);
        first[0].position = f64::NAN;
        assert!(observer.first(&first).is_err());
    }
}
