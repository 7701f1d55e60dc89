//! What the four units generated from a hand file share: the hand configuration they are
//! declared for, their step limits, and the variable groups (hand parameters, joint, object,
//! reference and torque signals, friction outputs) that each unit declares as inputs or outputs.
//! A leaf of `units/general`, below the units and the registration in `mod.rs`.

use softfinger::general::{HandDescription, HandModel, Integrator, ObjectDegreeOfFreedom};
use softfinger::GammaMode;

use crate::declaration::{Boolean, Builder, Declaration, Integer, Real, Values};
use crate::lifetime::keep;
use crate::unit::BuildError;

/// The most control periods one fmi2DoStep of a generated unit may span with the adaptive
/// integrator (1.02 s at 2 ms): usually one integrator step each (about 15 us on the spatial
/// hand), at most 4096 when the solution needs more (the plant's own bound), so the longest
/// step takes about 8 ms and its worst case, contacts that change in every step, seconds.
pub(super) const MAX_ADAPTIVE_PERIODS_PER_STEP: u64 = 512;

/// With fixed RK4 substeps (`integrator_substeps`): the most substeps one fmi2DoStep may take
/// (512 periods at 32 substeps). 2-12 us a substep; contacts that open and close in every
/// substep (bisection) cost more: 2^18 substeps of the spatial hand falling under zero torque
/// took 336 s on a loaded machine, so this bound's worst case is about 20 s.
pub(super) const MAX_SUBSTEPS_PER_STEP: u64 = 1 << 14;

/// The step limits of a generated unit whose work grows with the step.
pub(super) fn integrating_step_limits(hand: &HandModel) -> crate::unit::StepLimits {
    let max_periods = match hand.integrator() {
        Integrator::Adaptive { .. } => MAX_ADAPTIVE_PERIODS_PER_STEP,
        Integrator::FixedSteps { substeps } => (MAX_SUBSTEPS_PER_STEP / substeps as u64).max(1),
    };
    crate::unit::StepLimits {
        period: hand.control_period(),
        max_periods: Some(max_periods),
    }
}

/// The name of the hand file in the resources of a generated FMU.
pub const HAND_FILE: &str = "hand.toml";

/// What a generated unit is declared for: the hand, its file and the model-name prefix.
#[derive(Debug)]
pub struct HandConfiguration {
    /// The hand as described by the file.
    pub(super) hand: HandModel,
    /// The hand file's text, shipped in the resources and hashed into the GUID.
    pub(super) text: &'static str,
    /// CamelCase of the hand's name, the prefix of the model identifiers.
    pub(super) prefix: String,
}

impl HandConfiguration {
    pub(super) fn description(&self) -> &HandDescription {
        self.hand.description()
    }

    /// `<prefix><kind>`, kept while the library is loaded, like the unit it names.
    pub(super) fn model_identifier(&self, kind: &str) -> &'static str {
        keep(format!("{}{kind}", self.prefix))
    }

    /// Finishes a generated unit's declaration: GUID over the variables and the hand file,
    /// the hand file in the resources.
    pub(super) fn finish(&self, builder: Builder, kind: &str, description: String) -> Declaration {
        let description: &'static str = keep(description);
        builder
            .finish_with_content(
                self.model_identifier(kind),
                description,
                "B.-H. Kim, Motion Analysis of Soft-Fingertip Manipulation Tasks: Secs. 2-3, \
                 eqs. (1)-(34), generalised as in docs/general-model.md",
                self.text,
            )
            .with_resource(HAND_FILE, self.text)
            .with_default_experiment((0.0, self.hand.task_duration(), self.hand.control_period()))
    }
}

/// `kim_two_finger` -> `KimTwoFinger`.
pub(super) fn camel_case(name: &str) -> String {
    name.split('_')
        .map(|word| {
            let mut characters = word.chars();
            characters
                .next()
                .map(|first| first.to_ascii_uppercase().to_string() + characters.as_str())
                .unwrap_or_default()
        })
        .collect()
}

/// `finger[i].joint[j]`, the structured name of a joint.
pub(super) fn joint_name(hand: &HandModel, joint: usize) -> String {
    let info = &hand.joints()[joint];
    format!("finger[{}].joint[{}]", info.finger, info.index)
}

/// The unit of a rate of a quantity in `unit` ("m" -> "m/s").
pub(super) fn rate_unit(unit: &str) -> &'static str {
    match unit {
        "m" => "m/s",
        "rad" => "rad/s",
        "m/s" => "m/s2",
        "rad/s" => "rad/s2",
        _ => "1",
    }
}

/// The scalar parameters of a generated unit, with the hand file's values as start values:
/// the object mass, each fingertip's normal stiffness, damping and friction, and (for units
/// that control) the gains and the gamma mode. Everything else is the hand file.
#[derive(Debug)]
pub(super) struct HandParameters {
    /// m_o (kg).
    pub(super) object_mass: Real,
    /// K_f[1,1] of each fingertip (N/m).
    pub(super) normal_stiffness: Vec<Real>,
    /// B_f[1,1] of each fingertip (N s/m).
    pub(super) normal_damping: Vec<Real>,
    /// The controller's parameters, when the unit has them.
    pub(super) control: Option<ControlParameters>,
}

/// Gains per active object DOF, gamma mode and friction coefficients.
#[derive(Debug)]
pub(super) struct ControlParameters {
    /// Kp per active DOF (1/s^2).
    pub(super) position_gain: Vec<Real>,
    /// Kv per active DOF (1/s).
    pub(super) velocity_gain: Vec<Real>,
    /// 0 none, 1 model, 2 planned, 3 delayed.
    pub(super) gamma_mode: Integer,
    /// mu of each fingertip (1).
    pub(super) friction: Vec<Real>,
}

impl HandParameters {
    pub(super) fn declare(
        builder: &mut Builder,
        configuration: &HandConfiguration,
        control: bool,
    ) -> Self {
        let description = configuration.description();
        let fingers = &description.fingers;
        let per_finger = |builder: &mut Builder,
                          name: &str,
                          unit: &'static str,
                          text: &str,
                          value: &dyn Fn(usize) -> f64| {
            (0..fingers.len())
                .map(|i| {
                    builder
                        .real(format!("finger[{}].{name}", i + 1), unit)
                        .describe(format!("{text} of fingertip {}", i + 1))
                        .parameter(value(i))
                })
                .collect::<Vec<_>>()
        };
        let object_mass = builder
            .real("object.mass", "kg")
            .describe("Mass of the grasped object")
            .parameter(description.object.mass);
        let normal_stiffness = per_finger(
            builder,
            "stiffness_normal",
            "N/m",
            "Normal stiffness K_f[1,1], eq. (2),",
            &|i| fingers[i].fingertip.stiffness[0][0],
        );
        let normal_damping = per_finger(
            builder,
            "damping_normal",
            "N.s/m",
            "Normal damping B_f[1,1], eq. (2),",
            &|i| fingers[i].fingertip.damping[0][0],
        );
        let control = control.then(|| {
            let dofs = configuration.hand.object_degrees_of_freedom();
            let controller = &description.controller;
            let gains = |builder: &mut Builder, name: &str, unit: &'static str, values: &[f64]| {
                dofs.iter()
                    .zip(values)
                    .map(|(dof, &value)| {
                        builder
                            .real(format!("{name}.{}", dof.name()), unit)
                            .describe(format!(
                                "{name} of object coordinate {}, eq. (33)",
                                dof.name()
                            ))
                            .parameter(value)
                    })
                    .collect::<Vec<_>>()
            };
            ControlParameters {
                position_gain: gains(builder, "Kp", "1/s2", &controller.position_gain),
                velocity_gain: gains(builder, "Kv", "1/s", &controller.velocity_gain),
                gamma_mode: builder
                    .integer("gamma_mode")
                    .describe(
                        "Treatment of the deformation effect gamma: 0 none, 1 model, 2 planned, \
                         3 delayed",
                    )
                    .range(
                        GammaMode::ALL[0].code(),
                        GammaMode::ALL[GammaMode::ALL.len() - 1].code(),
                    )
                    .parameter(controller.gamma_mode.code()),
                friction: per_finger(
                    builder,
                    "friction",
                    "1",
                    "Coulomb friction coefficient mu (for the friction margin)",
                    &|i| fingers[i].fingertip.friction,
                ),
            }
        });
        HandParameters {
            object_mass,
            normal_stiffness,
            normal_damping,
            control,
        }
    }

    /// The hand with the parameter values applied to its file, validated as the file is.
    pub(super) fn build(
        &self,
        configuration: &HandConfiguration,
        values: &Values,
    ) -> Result<HandModel, BuildError> {
        let mut description = configuration.description().clone();
        description.object.mass = values.real(self.object_mass);
        for (i, finger) in description.fingers.iter_mut().enumerate() {
            finger
                .fingertip
                .set_normal_stiffness(values.real(self.normal_stiffness[i]));
            finger
                .fingertip
                .set_normal_damping(values.real(self.normal_damping[i]));
        }
        if let Some(control) = &self.control {
            let controller = &mut description.controller;
            for (r, (kp, kv)) in control
                .position_gain
                .iter()
                .zip(&control.velocity_gain)
                .enumerate()
            {
                controller.position_gain[r] = values.real(*kp);
                controller.velocity_gain[r] = values.real(*kv);
            }
            controller.gamma_mode = GammaMode::from_code(values.integer(control.gamma_mode))?;
            for (finger, &friction) in description.fingers.iter_mut().zip(&control.friction) {
                finger.fingertip.friction = values.real(friction);
            }
        }
        HandModel::new(&description).map_err(|error| BuildError::Unit(error.to_string()))
    }
}

/// Joint positions and velocities as outputs (the plant's) or inputs (the controller's).
#[derive(Debug)]
pub(super) struct JointSignals {
    /// phi per joint (rad or m).
    pub(super) position: Vec<Real>,
    /// phi_dot per joint (rad/s or m/s).
    pub(super) velocity: Vec<Real>,
}

/// Full object pose and twist, the signals between plant and controller.
#[derive(Debug)]
pub(super) struct ObjectSignals {
    /// Position of the centre of mass (m), world frame.
    pub(super) position: [Real; 3],
    /// Orientation quaternion [w, x, y, z] (1).
    pub(super) orientation: [Real; 4],
    /// Linear velocity (m/s), world frame.
    pub(super) velocity: [Real; 3],
    /// Angular velocity (rad/s), world frame.
    pub(super) angular_velocity: [Real; 3],
}

/// How a signal group is declared: as outputs of the unit that computes it, or as inputs of
/// the unit that reads it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Direction {
    Output,
    Input,
}

pub(super) fn signal(
    builder: &mut Builder,
    direction: Direction,
    name: String,
    unit: &'static str,
    description: String,
    start: f64,
) -> Real {
    let variable = builder.real(name, unit).describe(description);
    match direction {
        Direction::Output => variable.output(),
        Direction::Input => variable.input(start),
    }
}

impl JointSignals {
    pub(super) fn declare(builder: &mut Builder, hand: &HandModel, direction: Direction) -> Self {
        let joints = hand.joints();
        let initial = hand.initial_joint_positions();
        let position = (0..joints.len())
            .map(|j| {
                signal(
                    builder,
                    direction,
                    format!("{}.phi", joint_name(hand, j)),
                    joints[j].unit(),
                    format!("Position of {}", joint_name(hand, j)),
                    initial[j],
                )
            })
            .collect();
        let velocity = (0..joints.len())
            .map(|j| {
                signal(
                    builder,
                    direction,
                    format!("{}.phi_dot", joint_name(hand, j)),
                    rate_unit(joints[j].unit()),
                    format!("Velocity of {}", joint_name(hand, j)),
                    0.0,
                )
            })
            .collect();
        JointSignals { position, velocity }
    }
}

/// The three world axes, for the components of an object vector.
pub(super) const AXES: [&str; 3] = ["x", "y", "z"];
/// The components of a quaternion.
pub(super) const QUATERNION: [&str; 4] = ["w", "x", "y", "z"];
/// The units of a contact force in its contact frame.
pub(super) const FORCE_UNITS: [&str; 4] = ["N", "N", "N", "N.m"];
/// The units of a deformation in its contact frame.
pub(super) const DEFORMATION_UNITS: [&str; 4] = ["m", "m", "m", "rad"];
/// The axes of a contact frame.
pub(super) const CONTACT_AXES: [&str; 4] = ["normal", "tangent 1", "tangent 2", "about the normal"];

/// `object.<name>[k]` for each of `components` (k one-based, as the names want), described as
/// `<text> <component>`, with the start values `start` of an input.
pub(super) fn object_vector(
    builder: &mut Builder,
    direction: Direction,
    (name, unit, text): (&str, &'static str, &str),
    components: &[&str],
    start: &[f64],
) -> Vec<Real> {
    (0..components.len())
        .map(|k| {
            signal(
                builder,
                direction,
                format!("object.{name}[{}]", k + 1),
                unit,
                format!("{text} {}", components[k]),
                start[k],
            )
        })
        .collect()
}

/// `finger[i].<name>[k]`, the four contact-frame components of a vector per fingertip (i and
/// k one-based, as the names want), each described by `describe(i, axis)`.
pub(super) fn contact_vectors(
    builder: &mut Builder,
    hand: &HandModel,
    direction: Direction,
    (name, units): (&str, [&'static str; 4]),
    describe: &dyn Fn(usize, &str) -> String,
) -> Vec<[Real; 4]> {
    (1..=hand.finger_count())
        .map(|i| {
            std::array::from_fn(|k| {
                signal(
                    builder,
                    direction,
                    format!("finger[{i}].{name}[{}]", k + 1),
                    units[k],
                    describe(i, CONTACT_AXES[k]),
                    0.0,
                )
            })
        })
        .collect()
}

impl ObjectSignals {
    pub(super) fn declare(builder: &mut Builder, hand: &HandModel, direction: Direction) -> Self {
        let pose = hand.initial_object_pose();
        let mut vector =
            |name: &str, unit: &'static str, text: &str, components: &[&str], start: &[f64]| {
                object_vector(builder, direction, (name, unit, text), components, start)
            };
        let axes = AXES;
        let position = vector(
            "position",
            "m",
            "Object centre of mass, world",
            &axes,
            &pose.position,
        );
        let orientation = vector(
            "orientation",
            "1",
            "Object orientation quaternion (object to world), component",
            &QUATERNION,
            &pose.orientation,
        );
        let velocity = vector(
            "velocity",
            "m/s",
            "Object linear velocity, world",
            &axes,
            &[0.0; 3],
        );
        let angular_velocity = vector(
            "angular_velocity",
            "rad/s",
            "Object angular velocity about world",
            &axes,
            &[0.0; 3],
        );
        let (position, orientation) = (sized(position), sized(orientation));
        let (velocity, angular_velocity) = (sized(velocity), sized(angular_velocity));
        ObjectSignals {
            position,
            orientation,
            velocity,
            angular_velocity,
        }
    }

    pub(super) fn read(&self, values: &Values) -> (softfinger::general::ObjectPose, [f64; 6]) {
        let pose = softfinger::general::ObjectPose {
            position: self.position.map(|handle| values.real(handle)),
            orientation: self.orientation.map(|handle| values.real(handle)),
        };
        let mut twist = [0.0; 6];
        for k in 0..3 {
            twist[k] = values.real(self.velocity[k]);
            twist[3 + k] = values.real(self.angular_velocity[k]);
        }
        (pose, twist)
    }
}

/// The desired motion of the active object coordinates: outputs of the task, inputs of the
/// controller (`desired.x`, `desired_velocity.x`, `desired_acceleration.x`).
#[derive(Debug)]
pub(super) struct ReferenceSignals {
    /// u_o^d per active DOF (m or rad).
    pub(super) position: Vec<Real>,
    /// Its rate (m/s or rad/s).
    pub(super) velocity: Vec<Real>,
    /// Its second rate (m/s^2 or rad/s^2).
    pub(super) acceleration: Vec<Real>,
}

impl ReferenceSignals {
    pub(super) fn declare(builder: &mut Builder, hand: &HandModel, direction: Direction) -> Self {
        let mut group = |name: &str, text: &str, unit: &dyn Fn(&'static str) -> &'static str| {
            hand.object_degrees_of_freedom()
                .iter()
                .enumerate()
                .map(|(r, dof)| {
                    let start = hand.trajectory(r).evaluate(0.0);
                    let start = match name {
                        "desired" => start.position,
                        "desired_velocity" => start.velocity,
                        _ => start.acceleration,
                    };
                    signal(
                        builder,
                        direction,
                        format!("{name}.{}", dof.name()),
                        unit(dof.unit()),
                        format!("{text} of object coordinate {}", dof.name()),
                        start,
                    )
                })
                .collect::<Vec<_>>()
        };
        ReferenceSignals {
            position: group("desired", "Desired value u_o^d", &|unit| unit),
            velocity: group("desired_velocity", "Desired rate", &rate_unit),
            acceleration: group("desired_acceleration", "Desired acceleration", &|unit| {
                rate_unit(rate_unit(unit))
            }),
        }
    }
}

/// The handles of a vector declared component by component.
pub(super) fn sized<const N: usize>(handles: Vec<Real>) -> [Real; N] {
    handles.try_into().expect("declared with N components")
}

/// One output per active object coordinate, named `object.<dof>` (x, y, z in m, rx, ry, rz in
/// rad: rotation-vector components of R_o R_o(0)^T).
pub(super) fn coordinate_outputs(
    builder: &mut Builder,
    hand: &HandModel,
    prefix: &str,
    text: &str,
) -> Vec<Real> {
    hand.object_degrees_of_freedom()
        .iter()
        .map(|dof: &ObjectDegreeOfFreedom| {
            builder
                .real(format!("{prefix}.{}", dof.name()), dof.unit())
                .describe(format!("{text} {}", dof.name()))
                .output()
        })
        .collect()
}

/// Per-fingertip friction margin and slip flag (controller and closed loop).
#[derive(Debug)]
pub(super) struct FrictionOutputs {
    /// 1 - used/available friction of each fingertip (1).
    pub(super) margin: Vec<Real>,
    /// Whether each fingertip's margin is below the slip threshold.
    pub(super) slip_risk: Vec<Boolean>,
}

impl FrictionOutputs {
    pub(super) fn declare(builder: &mut Builder, hand: &HandModel, depends_on: &[u32]) -> Self {
        let fingers = 1..=hand.finger_count();
        FrictionOutputs {
            margin: fingers
                .clone()
                .map(|i| {
                    builder
                        .real(format!("finger[{i}].friction_margin"), "1")
                        .describe(format!(
                            "Friction margin of fingertip {i}: 1 - (used / available) of the \
                             tangential force and torsional moment limits; < 0 means slipping"
                        ))
                        .depends_on(depends_on)
                        .output()
                })
                .collect(),
            slip_risk: fingers
                .map(|i| {
                    builder
                        .boolean(format!("finger[{i}].slip_risk"))
                        .describe(format!(
                            "Whether fingertip {i}'s friction margin is below the slip threshold"
                        ))
                        .output()
                })
                .collect(),
        }
    }

    pub(super) fn write(&self, values: &mut Values, margins: &[f64], slip_risk: &[bool]) {
        for (i, (&margin, &risk)) in margins.iter().zip(slip_risk).enumerate() {
            values.set_real(self.margin[i], margin);
            values.set_boolean(self.slip_risk[i], risk);
        }
    }
}

/// Per-joint torque handles (`finger[i].joint[j].tau`), inputs of the plant, outputs of the
/// controller.
pub(super) fn torque_signals(
    builder: &mut Builder,
    hand: &HandModel,
    direction: Direction,
    depends_on: &[u32],
) -> Vec<Real> {
    hand.joints()
        .iter()
        .enumerate()
        .map(|(j, info)| {
            let name = format!("{}.tau", joint_name(hand, j));
            let text = format!(
                "Generalised force of {} (motor torque / D), held over each step",
                joint_name(hand, j)
            );
            let variable = builder.real(name, info.torque_unit()).describe(text);
            match direction {
                Direction::Input => variable.input(0.0),
                Direction::Output => variable.depends_on(depends_on).output(),
            }
        })
        .collect()
}
