//! Reading and checking hand files: TOML parsing and loading, and the check of every value
//! that can be checked without building the model. Value checks name the key with its path
//! (`fingers[2].joints[1].axis`); syntax and type errors come from the TOML parser with the
//! line and the key.

use std::path::Path;

use super::description::{
    FingerDescription, FingertipDescription, HandDescription, JointDescription, Vector3Field,
};
use super::error::{invalid, HandFileError};

fn check_finite(origin: &str, key: &str, values: &[f64]) -> Result<(), HandFileError> {
    match values.iter().find(|v| !v.is_finite()) {
        Some(value) => Err(invalid(
            origin,
            key,
            format!("{value} is not a finite number"),
        )),
        None => Ok(()),
    }
}

fn check_range(
    origin: &str,
    key: &str,
    value: f64,
    ok: bool,
    bound: &str,
) -> Result<(), HandFileError> {
    check_finite(origin, key, &[value])?;
    if ok {
        Ok(())
    } else {
        Err(invalid(origin, key, format!("{value}: {bound}")))
    }
}

fn check_nonzero_vector(origin: &str, key: &str, v: &Vector3Field) -> Result<(), HandFileError> {
    check_finite(origin, key, v)?;
    if v.iter().map(|x| x * x).sum::<f64>() < 1e-24 {
        return Err(invalid(origin, key, "must be a non-zero direction"));
    }
    Ok(())
}

fn check_symmetric_psd<const N: usize>(
    origin: &str,
    key: &str,
    rows: &[[f64; N]; N],
    definite: bool,
) -> Result<(), HandFileError> {
    check_finite(origin, key, rows.as_flattened())?;
    let matrix = nalgebra::DMatrix::<f64>::from_fn(N, N, |i, j| rows[i][j]);
    let scale = matrix.amax().max(f64::MIN_POSITIVE);
    if (&matrix - matrix.transpose()).amax() > 1e-12 * scale {
        return Err(invalid(origin, key, "must be symmetric"));
    }
    let smallest = matrix.symmetric_eigen().eigenvalues.min();
    if definite && smallest <= 1e-12 * scale {
        return Err(invalid(origin, key, "must be positive definite"));
    }
    if smallest < -1e-12 * scale {
        return Err(invalid(
            origin,
            key,
            format!("must be positive semi-definite (eigenvalue {smallest:e})"),
        ));
    }
    Ok(())
}

impl HandDescription {
    /// Parses and checks hand-file text; `origin` (a path or a label) starts every message.
    pub fn parse(text: &str, origin: &str) -> Result<HandDescription, HandFileError> {
        let description: HandDescription =
            toml::from_str(text).map_err(|source| HandFileError::Syntax {
                origin: origin.to_owned(),
                source: Box::new(source),
            })?;
        description.validate(origin)?;
        Ok(description)
    }

    /// Reads, parses and checks a hand file.
    pub fn load(path: &Path) -> Result<HandDescription, HandFileError> {
        let text = std::fs::read_to_string(path).map_err(|source| HandFileError::Read {
            path: path.to_owned(),
            source,
        })?;
        HandDescription::parse(&text, &path.display().to_string())
    }

    /// Checks every value that can be checked without building the model (ranges, lengths,
    /// symmetry, names); [`super::HandModel::new`] checks the rest (reachability, rank).
    pub fn validate(&self, origin: &str) -> Result<(), HandFileError> {
        self.validate_name(origin)?;
        self.validate_integrator(origin)?;
        self.validate_object(origin)?;
        self.validate_fingers(origin)?;
        self.validate_controller(origin)?;
        self.validate_task(origin)
    }

    /// The name is an identifier.
    fn validate_name(&self, origin: &str) -> Result<(), HandFileError> {
        let mut characters = self.name.chars();
        let identifier = characters
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && characters.all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !identifier {
            return Err(invalid(
                origin,
                "name",
                format!(
                    "`{}` is not an identifier ([A-Za-z_][A-Za-z0-9_]*)",
                    self.name
                ),
            ));
        }
        Ok(())
    }

    /// The control period and the integrator settings.
    fn validate_integrator(&self, origin: &str) -> Result<(), HandFileError> {
        check_range(
            origin,
            "control_period",
            self.control_period,
            self.control_period > 0.0,
            "must be > 0 s",
        )?;
        match (self.integrator_tolerance, self.integrator_substeps) {
            (Some(_), Some(_)) => {
                return Err(invalid(
                    origin,
                    "integrator_substeps",
                    "give either integrator_tolerance (adaptive steps) or integrator_substeps \
                     (fixed RK4 steps), not both",
                ))
            }
            (Some(tolerance), None) => check_range(
                origin,
                "integrator_tolerance",
                tolerance,
                (1e-14..=1e-3).contains(&tolerance),
                "must lie in [1e-14, 1e-3]",
            )?,
            (None, Some(substeps)) if !(1..=4096).contains(&substeps) => {
                return Err(invalid(
                    origin,
                    "integrator_substeps",
                    format!("{substeps}: must lie in 1..=4096"),
                ))
            }
            _ => {}
        }
        Ok(())
    }

    /// The gravity and the object: mass, inertia, pose and its distinct DOFs.
    fn validate_object(&self, origin: &str) -> Result<(), HandFileError> {
        check_finite(origin, "gravity_acceleration", &self.gravity_acceleration)?;
        let object = &self.object;
        check_range(
            origin,
            "object.mass",
            object.mass,
            object.mass > 0.0,
            "must be > 0 kg",
        )?;
        check_symmetric_psd(origin, "object.inertia", &object.inertia, true)?;
        check_finite(origin, "object.position", &object.position)?;
        check_finite(origin, "object.orientation", &object.orientation)?;
        let dofs = &object.degrees_of_freedom;
        if dofs.is_empty() {
            return Err(invalid(
                origin,
                "object.degrees_of_freedom",
                "name at least one DOF",
            ));
        }
        for (index, dof) in dofs.iter().enumerate() {
            if dofs[..index].contains(dof) {
                return Err(invalid(
                    origin,
                    "object.degrees_of_freedom",
                    format!("`{}` is listed twice", dof.name()),
                ));
            }
        }
        Ok(())
    }

    /// At least one finger, each valid.
    fn validate_fingers(&self, origin: &str) -> Result<(), HandFileError> {
        if self.fingers.is_empty() {
            return Err(invalid(
                origin,
                "fingers",
                "the hand needs at least one finger",
            ));
        }
        for (index, finger) in self.fingers.iter().enumerate() {
            finger.validate(origin, &format!("fingers[{}]", index + 1))?;
        }
        Ok(())
    }

    /// One gain of each kind per DOF, and the non-negative settings.
    fn validate_controller(&self, origin: &str) -> Result<(), HandFileError> {
        let dofs = &self.object.degrees_of_freedom;
        let controller = &self.controller;
        for (key, gains) in [
            ("controller.position_gain", &controller.position_gain),
            ("controller.velocity_gain", &controller.velocity_gain),
        ] {
            if gains.len() != dofs.len() {
                return Err(invalid(
                    origin,
                    key,
                    format!(
                        "has {} values for {} active object DOFs: one per DOF",
                        gains.len(),
                        dofs.len()
                    ),
                ));
            }
            for &gain in gains.iter() {
                check_range(origin, key, gain, gain >= 0.0, "must be >= 0")?;
            }
        }
        for (key, value) in [
            ("controller.internal_force", controller.internal_force),
            ("controller.grasp_bandwidth", controller.grasp_bandwidth),
        ] {
            check_range(origin, key, value, value >= 0.0, "must be >= 0")?;
        }
        check_range(
            origin,
            "controller.slip_threshold",
            controller.slip_threshold,
            (0.0..1.0).contains(&controller.slip_threshold),
            "must lie in [0, 1)",
        )?;
        Ok(())
    }

    /// A positive duration and moves of active DOFs, each a valid trajectory.
    fn validate_task(&self, origin: &str) -> Result<(), HandFileError> {
        let task = &self.task;
        let dofs = &self.object.degrees_of_freedom;
        check_range(
            origin,
            "task.duration",
            task.duration,
            task.duration > 0.0,
            "must be > 0 s",
        )?;
        for (index, step) in task.moves.iter().enumerate() {
            let key = format!("task.moves[{}]", index + 1);
            if !dofs.contains(&step.degree_of_freedom) {
                return Err(invalid(
                    origin,
                    format!("{key}.degree_of_freedom"),
                    format!(
                        "`{}` is not among object.degrees_of_freedom",
                        step.degree_of_freedom.name()
                    ),
                ));
            }
            let trajectory = crate::trajectory::TrapezoidalTrajectory {
                x_start: 0.0,
                x_travel: step.travel,
                t_move: step.t_move,
                accel_fraction: step.accel_fraction,
                t_start: step.t_start,
            };
            trajectory.validate().map_err(|error| {
                let message = error.to_string();
                // The trajectory's own names map onto the move's keys.
                let field = ["x_travel", "t_move", "accel_fraction", "t_start"]
                    .into_iter()
                    .find(|name| message.starts_with(name))
                    .map(|name| if name == "x_travel" { "travel" } else { name })
                    .unwrap_or("travel");
                invalid(origin, format!("{key}.{field}"), message)
            })?;
        }
        Ok(())
    }
}

impl FingerDescription {
    fn validate(&self, origin: &str, key: &str) -> Result<(), HandFileError> {
        self.validate_joints(origin, key)?;
        self.fingertip
            .validate(origin, &format!("{key}.fingertip"))?;
        self.validate_contact(origin, &format!("{key}.contact"))
    }

    /// The base pose, and one to four valid joints with their initial positions.
    fn validate_joints(&self, origin: &str, key: &str) -> Result<(), HandFileError> {
        check_finite(origin, &format!("{key}.base_position"), &self.base_position)?;
        check_finite(
            origin,
            &format!("{key}.base_orientation"),
            &self.base_orientation,
        )?;
        if self.joints.is_empty() || self.joints.len() > 4 {
            return Err(invalid(
                origin,
                format!("{key}.joints"),
                format!("a finger has 1 to 4 joints, got {}", self.joints.len()),
            ));
        }
        if self.initial_joint_positions.len() != self.joints.len() {
            return Err(invalid(
                origin,
                format!("{key}.initial_joint_positions"),
                format!(
                    "has {} values for {} joints",
                    self.initial_joint_positions.len(),
                    self.joints.len()
                ),
            ));
        }
        check_finite(
            origin,
            &format!("{key}.initial_joint_positions"),
            &self.initial_joint_positions,
        )?;
        for (index, joint) in self.joints.iter().enumerate() {
            joint.validate(origin, &format!("{key}.joints[{}]", index + 1))?;
        }
        Ok(())
    }

    /// The contact point and normal, and a tangent perpendicular to the normal.
    fn validate_contact(&self, origin: &str, key: &str) -> Result<(), HandFileError> {
        check_finite(origin, &format!("{key}.point"), &self.contact.point)?;
        check_nonzero_vector(origin, &format!("{key}.normal"), &self.contact.normal)?;
        if let Some(tangent) = &self.contact.tangent {
            let tangent_key = format!("{key}.tangent");
            check_nonzero_vector(origin, &tangent_key, tangent)?;
            let n = nalgebra::Vector3::from(self.contact.normal).normalize();
            let t = nalgebra::Vector3::from(*tangent).normalize();
            if n.dot(&t).abs() > 1e-9 {
                return Err(invalid(
                    origin,
                    tangent_key,
                    "must be perpendicular to the normal",
                ));
            }
        }
        Ok(())
    }
}

impl JointDescription {
    /// The axis, offsets, mass, inertias and transmission of the joint at `key`.
    fn validate(&self, origin: &str, key: &str) -> Result<(), HandFileError> {
        check_nonzero_vector(origin, &format!("{key}.axis"), &self.axis)?;
        check_finite(origin, &format!("{key}.offset"), &self.offset)?;
        check_finite(
            origin,
            &format!("{key}.link_center_of_mass"),
            &self.link_center_of_mass,
        )?;
        check_range(
            origin,
            &format!("{key}.link_mass"),
            self.link_mass,
            self.link_mass >= 0.0,
            "must be >= 0 kg",
        )?;
        check_symmetric_psd(
            origin,
            &format!("{key}.link_inertia"),
            &self.link_inertia,
            false,
        )?;
        check_range(
            origin,
            &format!("{key}.motor_inertia"),
            self.motor_inertia,
            self.motor_inertia >= 0.0,
            "must be >= 0 kg m^2",
        )?;
        check_range(
            origin,
            &format!("{key}.transmission"),
            self.transmission,
            self.transmission != 0.0,
            "must be non-zero (joint travel per motor radian)",
        )?;
        Ok(())
    }
}

impl FingertipDescription {
    /// The fingertip at `key`: its pose, radius, stiffness and damping (acting along the
    /// normal), friction and initial deformation.
    fn validate(&self, origin: &str, key: &str) -> Result<(), HandFileError> {
        check_finite(origin, &format!("{key}.offset"), &self.offset)?;
        check_nonzero_vector(origin, &format!("{key}.axis"), &self.axis)?;
        check_range(
            origin,
            &format!("{key}.radius"),
            self.radius,
            self.radius >= 0.0,
            "must be >= 0 m",
        )?;
        check_symmetric_psd(origin, &format!("{key}.stiffness"), &self.stiffness, false)?;
        check_symmetric_psd(origin, &format!("{key}.damping"), &self.damping, false)?;
        if self.stiffness[0][0] <= 0.0 && self.damping[0][0] <= 0.0 {
            return Err(invalid(
                origin,
                format!("{key}.stiffness"),
                "the normal direction (row 1) needs stiffness or damping: the contact acts through it",
            ));
        }
        check_range(
            origin,
            &format!("{key}.friction"),
            self.friction,
            self.friction > 0.0,
            "must be > 0",
        )?;
        check_range(
            origin,
            &format!("{key}.torsional_friction"),
            self.torsional_friction,
            self.torsional_friction >= 0.0,
            "must be >= 0 m",
        )?;
        if let Some(deformation) = &self.initial_deformation {
            check_finite(origin, &format!("{key}.initial_deformation"), deformation)?;
        }
        Ok(())
    }
}
