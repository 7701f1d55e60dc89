//! Immutable, validated parameters of the hand, its soft fingertips, the object, the controller
//! and the task. Variable names in errors are the project vocabulary (DESIGN §1), with 1-based
//! indices as in FMI structured naming: `K[1]`, `d0[2]`.

use nalgebra::{Isometry3, Matrix4, Vector4};
use serde::{Deserialize, Serialize};

use crate::trajectory::TrapezoidalTrajectory;
// The checks live in their own module so that the trajectory, which the parameters hold, can use
// them without importing this one; re-exported here, where callers look for them.
pub use crate::validation::ParameterError;
pub(crate) use crate::validation::{ensure_finite, ensure_non_negative, ensure_positive};

/// How the controller treats the deformation effect gamma (DESIGN §2, `gamma_mode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GammaMode {
    /// 0: no compensation (cases B, D).
    None,
    /// 1: model-based index reduction of the contact constraint (cases A, C with gamma).
    Model,
    /// 2: feed-forward of the deformation acceleration along the desired motion.
    Planned,
    /// 3: the previous sample's measured deformation acceleration; unstable, kept to show why.
    Delayed,
}

impl GammaMode {
    /// Every mode, in the order of their FMI Integer codes.
    pub const ALL: [GammaMode; 4] = [
        GammaMode::None,
        GammaMode::Model,
        GammaMode::Planned,
        GammaMode::Delayed,
    ];

    /// The Integer code used by the FMUs (0-3).
    pub fn code(self) -> i32 {
        match self {
            GammaMode::None => 0,
            GammaMode::Model => 1,
            GammaMode::Planned => 2,
            GammaMode::Delayed => 3,
        }
    }

    /// The mode for an Integer code, or an error naming `gamma_mode`.
    pub fn from_code(code: i32) -> Result<GammaMode, ParameterError> {
        GammaMode::ALL
            .into_iter()
            .find(|mode| mode.code() == code)
            .ok_or(ParameterError::OutOfRange {
                name: "gamma_mode".into(),
                value: code as f64,
                bound: "must be 0 (none), 1 (model), 2 (planned) or 3 (delayed)".into(),
            })
    }

    /// The lowercase name used in scenario files and plots.
    pub fn name(self) -> &'static str {
        match self {
            GammaMode::None => "none",
            GammaMode::Model => "model",
            GammaMode::Planned => "planned",
            GammaMode::Delayed => "delayed",
        }
    }
}

/// Which side of the object a fingertip presses on, along x.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ContactSide {
    /// Left of the object: pushes towards +x, deformation d > 0 in contact.
    Left,
    /// Right of the object: pushes towards -x, deformation d < 0 in contact.
    Right,
}

impl ContactSide {
    /// +1 for a left fingertip, -1 for a right one: the sign of its compressive deformation.
    pub fn sign(self) -> f64 {
        match self {
            ContactSide::Left => 1.0,
            ContactSide::Right => -1.0,
        }
    }
}

/// One finger: a prismatic joint driven by a DC motor through a transmission, x = D phi.
#[derive(Clone, Debug, PartialEq)]
pub struct Finger {
    /// Moving mass of the finger, m_f (kg).
    pub mass: f64,
    /// Rotor inertia of the motor, I_m (kg m^2).
    pub motor_inertia: f64,
    /// Transmission ratio, D (m/rad): fingertip travel per motor angle.
    pub transmission: f64,
}

impl Finger {
    /// Effective joint inertia I* = I_m + m_f D^2 (kg m^2), eq. (38).
    pub fn effective_inertia(&self) -> f64 {
        self.motor_inertia + self.mass * self.transmission * self.transmission
    }

    /// The effective inertia seen at the fingertip, I* / D^2 (kg).
    pub fn effective_mass(&self) -> f64 {
        self.effective_inertia() / (self.transmission * self.transmission)
    }
}

/// A soft fingertip: a hemisphere with 4-DOF spring-damper contact (eq. 2) in its contact frame
/// (x, y, z, rotation about the normal). The planar model uses the xx entries.
#[derive(Clone, Debug, PartialEq)]
pub struct Fingertip {
    /// Radius of the fingertip, r_tip (m).
    pub radius: f64,
    /// Stiffness matrix K (N/m for the translational block, N m/rad for phi).
    pub stiffness: Matrix4<f64>,
    /// Damping matrix B (N s/m for the translational block, N m s/rad for phi).
    pub damping: Matrix4<f64>,
    /// Deformation at t = 0, d0 (m for x, y, z; rad for phi).
    pub initial_deformation: Vector4<f64>,
}

impl Fingertip {
    /// A fingertip whose only non-zero entries are the xx stiffness and damping, as in the
    /// paper's planar hand.
    pub fn planar(radius: f64, stiffness_xx: f64, damping_xx: f64, deformation_x: f64) -> Self {
        let mut stiffness = Matrix4::zeros();
        stiffness[(0, 0)] = stiffness_xx;
        let mut damping = Matrix4::zeros();
        damping[(0, 0)] = damping_xx;
        Fingertip {
            radius,
            stiffness,
            damping,
            initial_deformation: Vector4::new(deformation_x, 0.0, 0.0, 0.0),
        }
    }

    /// Stiffness along the contact normal, K_xx (N/m).
    pub fn normal_stiffness(&self) -> f64 {
        self.stiffness[(0, 0)]
    }

    /// Damping along the contact normal, B_xx (N s/m).
    pub fn normal_damping(&self) -> f64 {
        self.damping[(0, 0)]
    }

    /// Sets the stiffness along the contact normal, K_xx (N/m).
    pub fn set_normal_stiffness(&mut self, stiffness: f64) {
        self.stiffness[(0, 0)] = stiffness;
    }

    /// Sets the damping along the contact normal, B_xx (N s/m).
    pub fn set_normal_damping(&mut self, damping: f64) {
        self.damping[(0, 0)] = damping;
    }
}

/// Where a fingertip touches the object.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactPoint {
    /// Side of the object the fingertip presses on.
    pub side: ContactSide,
    /// Distance from the object's origin to its surface at this contact, l (m).
    pub half_width: f64,
}

/// The rigid object.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    /// Mass, m_o (kg).
    pub mass: f64,
    /// Pose at t = 0 in the hand's base frame; the planar model uses the x translation.
    pub initial_pose: Isometry3<f64>,
    /// One contact point per finger.
    pub contacts: Vec<ContactPoint>,
}

/// The dynamic manipulation controller of eq. (33).
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerParameters {
    /// Position gain Kp (1/s^2).
    pub position_gain: f64,
    /// Velocity gain Kv (1/s).
    pub velocity_gain: f64,
    /// How gamma is compensated.
    pub gamma_mode: GammaMode,
    /// Control period T_c (s): sample and zero-order hold.
    pub period: f64,
}

/// Everything that defines a run of the closed loop of Fig. 2.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameters {
    /// The fingers, index i = 0.. (finger i + 1 in the vocabulary).
    pub fingers: Vec<Finger>,
    /// One soft fingertip per finger.
    pub fingertips: Vec<Fingertip>,
    /// The object, with one contact point per finger.
    pub object: Object,
    /// Controller gains, gamma mode and period.
    pub controller: ControllerParameters,
    /// The desired object motion.
    pub trajectory: TrapezoidalTrajectory,
}

/// Parameters set per finger by [`Parameters::set_by_name`] (`l` is the object's half width at
/// that finger's contact).
pub const PER_FINGER_NAMES: [&str; 7] = ["K", "B", "d0", "m_f", "I_m", "D", "l"];
/// Scalar parameters set by [`Parameters::set_by_name`].
pub const SCALAR_NAMES: [&str; 10] = [
    "m_o",
    "r_tip",
    "Kp",
    "Kv",
    "T_c",
    "gamma_mode",
    "x_travel",
    "t_move",
    "accel_fraction",
    "t_start",
];

/// The planar model keeps one exact propagator table per contact set (2^n_f sets).
pub const MAX_PLANAR_FINGERS: usize = 4;

fn ensure_all_finite(name: &str, values: &[f64]) -> Result<(), ParameterError> {
    values
        .iter()
        .try_for_each(|&value| ensure_finite(name, value))
}

impl Parameters {
    /// Number of fingers, n_f.
    pub fn finger_count(&self) -> usize {
        self.fingers.len()
    }

    /// Checks every value for the planar model; the error names the variable and the bound.
    pub fn validate(&self) -> Result<(), ParameterError> {
        let count = self.fingers.len();
        if count == 0 || count > MAX_PLANAR_FINGERS {
            return Err(ParameterError::Inconsistent {
                what: format!(
                    "the planar model takes 1 to {MAX_PLANAR_FINGERS} fingers, got {count}"
                ),
            });
        }
        if self.fingertips.len() != count || self.object.contacts.len() != count {
            return Err(ParameterError::Inconsistent {
                what: format!(
                    "{count} fingers need {count} fingertips and {count} contact points, got {} and {}",
                    self.fingertips.len(),
                    self.object.contacts.len()
                ),
            });
        }
        for (index, finger) in self.fingers.iter().enumerate() {
            let i = index + 1;
            ensure_positive(&format!("m_f[{i}]"), finger.mass, "kg")?;
            ensure_non_negative(&format!("I_m[{i}]"), finger.motor_inertia, "kg m^2")?;
            let name = format!("D[{i}]");
            ensure_finite(&name, finger.transmission)?;
            if finger.transmission == 0.0 {
                return Err(ParameterError::OutOfRange {
                    name,
                    value: 0.0,
                    bound: "must be non-zero m/rad".into(),
                });
            }
        }
        for (index, tip) in self.fingertips.iter().enumerate() {
            let i = index + 1;
            ensure_non_negative(&format!("r_tip[{i}]"), tip.radius, "m")?;
            ensure_all_finite(&format!("K[{i}]"), tip.stiffness.as_slice())?;
            ensure_all_finite(&format!("B[{i}]"), tip.damping.as_slice())?;
            ensure_all_finite(&format!("d0[{i}]"), tip.initial_deformation.as_slice())?;
            ensure_non_negative(&format!("K[{i}]"), tip.normal_stiffness(), "N/m")?;
            ensure_non_negative(&format!("B[{i}]"), tip.normal_damping(), "N s/m")?;
        }
        ensure_positive("m_o", self.object.mass, "kg")?;
        let pose = &self.object.initial_pose;
        ensure_all_finite("x_o", pose.translation.vector.as_slice())?;
        ensure_all_finite("object orientation", pose.rotation.coords.as_slice())?;
        for (index, contact) in self.object.contacts.iter().enumerate() {
            ensure_non_negative(&format!("l[{}]", index + 1), contact.half_width, "m")?;
        }
        let controller = &self.controller;
        ensure_non_negative("Kp", controller.position_gain, "1/s^2")?;
        ensure_non_negative("Kv", controller.velocity_gain, "1/s")?;
        ensure_positive("T_c", controller.period, "s")?;
        self.trajectory.validate()
    }

    /// Initial deformations from grasp forces by eq. (34), d0_i = f_g,i / K_i; the forces are
    /// those of the fingertips ON the object along x (N), one per finger.
    pub fn set_initial_deformations_from_grasp_forces(
        &mut self,
        grasp_forces: &[f64],
    ) -> Result<(), ParameterError> {
        if grasp_forces.len() != self.fingertips.len() {
            return Err(ParameterError::Inconsistent {
                what: format!(
                    "{} grasp forces given for {} fingertips",
                    grasp_forces.len(),
                    self.fingertips.len()
                ),
            });
        }
        for (index, (tip, &force)) in self.fingertips.iter_mut().zip(grasp_forces).enumerate() {
            let i = index + 1;
            ensure_finite(&format!("f_g[{i}]"), force)?;
            let stiffness = tip.normal_stiffness();
            ensure_positive(&format!("K[{i}]"), stiffness, "N/m (eq. 34 divides by it)")?;
            tip.initial_deformation[0] = force / stiffness;
        }
        Ok(())
    }

    /// Sets one parameter by its vocabulary name: a per-finger name with a 1-based index
    /// (`K[2]`), a per-finger name alone for every finger (`K`), or a scalar (`m_o`, `Kp`,
    /// `gamma_mode` as its Integer code, ...). The value is in the variable's SI unit. Nothing
    /// is validated here: call [`Parameters::validate`] after the last change.
    pub fn set_by_name(&mut self, name: &str, value: f64) -> Result<(), ParameterError> {
        let unknown = || ParameterError::Inconsistent {
            what: format!(
                "unknown parameter `{name}`: use one of {} (with [i] or for every finger), or {}",
                PER_FINGER_NAMES.join(", "),
                SCALAR_NAMES.join(", ")
            ),
        };
        let (base, index) = match name.split_once('[') {
            Some((base, rest)) => {
                let index: usize = rest
                    .strip_suffix(']')
                    .and_then(|digits| digits.parse().ok())
                    .ok_or_else(unknown)?;
                if index == 0 || index > self.fingers.len() {
                    return Err(ParameterError::Inconsistent {
                        what: format!("`{name}`: finger index must be 1 to {}", self.fingers.len()),
                    });
                }
                (base, Some(index - 1))
            }
            None => (name, None),
        };
        if PER_FINGER_NAMES.contains(&base) {
            let fingers = match index {
                Some(i) => i..i + 1,
                None => 0..self.fingers.len(),
            };
            for i in fingers {
                *self.per_finger_slot(base, i) = value;
            }
            return Ok(());
        }
        if index.is_some() {
            return Err(unknown());
        }
        match base {
            "r_tip" => self
                .fingertips
                .iter_mut()
                .for_each(|tip| tip.radius = value),
            "gamma_mode" => {
                if value.fract() != 0.0 {
                    return Err(GammaMode::from_code(-1).unwrap_err());
                }
                self.controller.gamma_mode = GammaMode::from_code(value as i32)?;
            }
            _ => *self.scalar_slot(base).ok_or_else(unknown)? = value,
        }
        Ok(())
    }

    /// The per-finger parameter `base` (one of [`PER_FINGER_NAMES`]) of finger `i` (0-based).
    fn per_finger_slot(&mut self, base: &str, i: usize) -> &mut f64 {
        match base {
            "K" => &mut self.fingertips[i].stiffness[(0, 0)],
            "B" => &mut self.fingertips[i].damping[(0, 0)],
            "d0" => &mut self.fingertips[i].initial_deformation[0],
            "m_f" => &mut self.fingers[i].mass,
            "I_m" => &mut self.fingers[i].motor_inertia,
            "D" => &mut self.fingers[i].transmission,
            _ => &mut self.object.contacts[i].half_width,
        }
    }

    /// The scalar parameter `base` held as one number (all of [`SCALAR_NAMES`] but `r_tip`,
    /// which every fingertip holds, and `gamma_mode`); None for any other name.
    fn scalar_slot(&mut self, base: &str) -> Option<&mut f64> {
        Some(match base {
            "m_o" => &mut self.object.mass,
            "Kp" => &mut self.controller.position_gain,
            "Kv" => &mut self.controller.velocity_gain,
            "T_c" => &mut self.controller.period,
            "x_travel" => &mut self.trajectory.x_travel,
            "t_move" => &mut self.trajectory.t_move,
            "accel_fraction" => &mut self.trajectory.accel_fraction,
            "t_start" => &mut self.trajectory.t_start,
            _ => return None,
        })
    }

    /// Every parameter [`Parameters::set_by_name`] sets, by name and in SI units: the
    /// per-finger ones with their 1-based index (`K[1]`, ...), `gamma_mode` as its Integer
    /// code, then `x_start`, the desired position before the move (m). These are the
    /// parameters of the closed-loop FMU.
    pub fn named_values(&self) -> Vec<(String, f64)> {
        let mut copy = self.clone();
        let mut values = Vec::new();
        for base in PER_FINGER_NAMES {
            for i in 0..self.fingers.len() {
                values.push((format!("{base}[{}]", i + 1), *copy.per_finger_slot(base, i)));
            }
        }
        for base in SCALAR_NAMES {
            let value = match base {
                "r_tip" => self.fingertips[0].radius,
                "gamma_mode" => f64::from(self.controller.gamma_mode.code()),
                _ => *copy
                    .scalar_slot(base)
                    .expect("every other scalar name has a slot"),
            };
            values.push((base.to_string(), value));
        }
        values.push(("x_start".to_string(), self.trajectory.x_start));
        values
    }

    /// The paper's simulation hand (Sec. 4.1, 4.2) for case A: K = 500 N/m, B = 0, model gamma.
    pub fn paper_case_a() -> Parameters {
        let finger = Finger {
            mass: 0.1025,
            motor_inertia: 7.83e-7,
            transmission: 1.59e-4,
        };
        Parameters {
            fingers: vec![finger.clone(), finger],
            fingertips: vec![
                Fingertip::planar(0.01, 500.0, 0.0, 0.0025),
                Fingertip::planar(0.01, 500.0, 0.0, -0.0025),
            ],
            object: Object {
                mass: 2.2,
                initial_pose: Isometry3::identity(),
                contacts: vec![
                    ContactPoint {
                        side: ContactSide::Left,
                        half_width: 0.03,
                    },
                    ContactPoint {
                        side: ContactSide::Right,
                        half_width: 0.03,
                    },
                ],
            },
            controller: ControllerParameters {
                position_gain: 50.0,
                velocity_gain: 0.012,
                gamma_mode: GammaMode::Model,
                period: 0.002,
            },
            trajectory: TrapezoidalTrajectory {
                x_start: 0.0,
                x_travel: 0.032,
                t_move: 1.6,
                accel_fraction: 0.25,
                t_start: 0.0,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message(parameters: &Parameters) -> String {
        parameters.validate().unwrap_err().to_string()
    }

    #[test]
    fn paper_parameters_are_valid() {
        Parameters::paper_case_a().validate().unwrap();
    }

    #[test]
    fn each_bound_is_named() {
        let mut p = Parameters::paper_case_a();
        p.object.mass = 0.0;
        assert_eq!(message(&p), "m_o = 0: must be > 0 kg");

        let mut p = Parameters::paper_case_a();
        p.fingers[1].mass = -1.0;
        assert!(message(&p).starts_with("m_f[2] = -1"));

        let mut p = Parameters::paper_case_a();
        p.fingers[0].transmission = 0.0;
        assert_eq!(message(&p), "D[1] = 0: must be non-zero m/rad");

        let mut p = Parameters::paper_case_a();
        p.fingertips[1].stiffness[(0, 0)] = -5.0;
        assert_eq!(message(&p), "K[2] = -5: must be >= 0 N/m");

        let mut p = Parameters::paper_case_a();
        p.fingertips[0].damping[(0, 0)] = -0.1;
        assert_eq!(message(&p), "B[1] = -0.1: must be >= 0 N s/m");

        let mut p = Parameters::paper_case_a();
        p.controller.period = 0.0;
        assert_eq!(message(&p), "T_c = 0: must be > 0 s");

        let mut p = Parameters::paper_case_a();
        p.trajectory.accel_fraction = 0.6;
        assert_eq!(message(&p), "accel_fraction = 0.6: must lie in (0, 0.5]");
    }

    #[test]
    fn nan_anywhere_is_named() {
        let mut p = Parameters::paper_case_a();
        p.controller.velocity_gain = f64::NAN;
        assert_eq!(message(&p), "Kv is NaN: it must be a finite number");

        let mut p = Parameters::paper_case_a();
        p.fingertips[1].initial_deformation[0] = f64::INFINITY;
        assert_eq!(message(&p), "d0[2] is inf: it must be a finite number");

        let mut p = Parameters::paper_case_a();
        p.fingertips[0].stiffness[(2, 3)] = f64::NAN;
        assert_eq!(message(&p), "K[1] is NaN: it must be a finite number");
    }

    #[test]
    fn finger_collections_must_agree() {
        let mut p = Parameters::paper_case_a();
        p.fingertips.pop();
        assert!(message(&p).contains("2 fingers need 2 fingertips"));
        p.fingers.clear();
        assert!(message(&p).contains("got 0"));
    }

    #[test]
    fn grasp_forces_set_deformations_by_eq_34() {
        let mut p = Parameters::paper_case_a();
        p.fingertips[0].stiffness[(0, 0)] = 2500.0;
        p.fingertips[1].stiffness[(0, 0)] = 2300.0;
        p.set_initial_deformations_from_grasp_forces(&[4.0, -4.0])
            .unwrap();
        assert_eq!(p.fingertips[0].initial_deformation[0], 4.0 / 2500.0);
        assert_eq!(p.fingertips[1].initial_deformation[0], -4.0 / 2300.0);
        p.fingertips[1].stiffness[(0, 0)] = 0.0;
        let error = p
            .set_initial_deformations_from_grasp_forces(&[4.0, -4.0])
            .unwrap_err();
        assert!(error.to_string().starts_with("K[2] = 0"));
    }

    #[test]
    fn parameters_are_set_by_their_names() {
        let mut p = Parameters::paper_case_a();
        p.set_by_name("K", 425.0).unwrap();
        p.set_by_name("B[2]", 10.0).unwrap();
        p.set_by_name("gamma_mode", 2.0).unwrap();
        p.set_by_name("Kv", 2.5).unwrap();
        assert_eq!(p.fingertips[0].normal_stiffness(), 425.0);
        assert_eq!(p.fingertips[1].normal_stiffness(), 425.0);
        assert_eq!(p.fingertips[0].normal_damping(), 0.0);
        assert_eq!(p.fingertips[1].normal_damping(), 10.0);
        assert_eq!(p.controller.gamma_mode, GammaMode::Planned);
        assert_eq!(p.controller.velocity_gain, 2.5);
        let unknown = p.set_by_name("stiffness", 1.0).unwrap_err().to_string();
        assert!(
            unknown.starts_with("unknown parameter `stiffness`"),
            "{unknown}"
        );
        let index = p.set_by_name("K[3]", 1.0).unwrap_err().to_string();
        assert_eq!(index, "`K[3]`: finger index must be 1 to 2");
        assert!(p.set_by_name("m_o[1]", 1.0).is_err());
        assert!(p.set_by_name("gamma_mode", 1.5).is_err());
    }

    #[test]
    fn gamma_mode_codes_round_trip() {
        for mode in GammaMode::ALL {
            assert_eq!(GammaMode::from_code(mode.code()).unwrap(), mode);
        }
        assert!(GammaMode::from_code(4)
            .unwrap_err()
            .to_string()
            .contains("gamma_mode"));
    }
}
