//! The units generated from a hand description file (`softfinger::general`): for a hand named
//! `kim_two_finger`, `KimTwoFingerHand` (the plant), `KimTwoFingerController` (eq. 33),
//! `KimTwoFingerTask` (the desired object motion) and `KimTwoFingerManipulation` (the closed
//! loop). Their variables are named per finger and joint (`finger[2].joint[1].tau`); the hand
//! file travels in the FMU's `resources/hand.toml`, and the GUIDs hash it, so every hand has its
//! own.
//!
//! These units are registered when an FMU of them is first instantiated (the library cannot know
//! the hand before it reads the resources) and are kept for the life of the process, like the
//! paper's units: one set per distinct hand file.

use std::sync::Mutex;

use softfinger::general::{Hand, HandDescription, Integrator, ObjectDegreeOfFreedom};
use softfinger::GammaMode;

use crate::declaration::{Boolean, Builder, Declaration, Integer, Real, Values};
use crate::lifetime::{keep, lock};
use crate::registry::{register, RegisteredUnit};
use crate::unit::BuildError;

mod closed_loop;
mod controller;
mod plant;
mod task;

/// The most control periods one fmi2DoStep of a generated unit may span with the adaptive
/// integrator (1.02 s at 2 ms): usually one integrator step each (about 15 us on the spatial
/// hand), at most 4096 when the solution needs more (the plant's own bound), so the longest
/// step takes about 8 ms and its worst case, contacts that change in every step, seconds.
const MAX_ADAPTIVE_PERIODS_PER_STEP: u64 = 512;

/// With fixed RK4 substeps (`integrator_substeps`): the most substeps one fmi2DoStep may take
/// (512 periods at 32 substeps). 2-12 us a substep; contacts that open and close in every
/// substep (bisection) cost more: 2^18 substeps of the spatial hand falling under zero torque
/// took 336 s on a loaded machine, so this bound's worst case is about 20 s.
const MAX_SUBSTEPS_PER_STEP: u64 = 1 << 14;

/// The step limits of a generated unit whose work grows with the step.
fn integrating_step_limits(hand: &Hand) -> crate::unit::StepLimits {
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
    hand: Hand,
    /// The hand file's text, shipped in the resources and hashed into the GUID.
    text: &'static str,
    /// CamelCase of the hand's name, the prefix of the model identifiers.
    prefix: String,
}

impl HandConfiguration {
    fn description(&self) -> &HandDescription {
        self.hand.description()
    }

    /// `<prefix><kind>`, kept while the library is loaded, like the unit it names.
    fn model_identifier(&self, kind: &str) -> &'static str {
        keep(format!("{}{kind}", self.prefix))
    }

    /// Finishes a generated unit's declaration: GUID over the variables and the hand file,
    /// the hand file in the resources.
    fn finish(&self, builder: Builder, kind: &str, description: String) -> Declaration {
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
fn camel_case(name: &str) -> String {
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

/// Declares the four units of the hand file `text` (`origin` names it in errors).
pub fn declare_hand_units(
    text: &str,
    origin: &str,
) -> Result<Vec<Box<dyn RegisteredUnit>>, String> {
    let description = HandDescription::parse(text, origin).map_err(|error| error.to_string())?;
    let hand = Hand::new(&description).map_err(|error| error.to_string())?;
    let configuration = HandConfiguration {
        prefix: camel_case(hand.name()),
        hand,
        text: keep(text.to_owned()),
    };
    // The units' variables borrow the configuration while the library is loaded.
    let configuration: &'static HandConfiguration = keep(configuration);
    Ok(vec![
        register::<plant::GeneralHandUnit>(&configuration),
        register::<controller::GeneralControllerUnit>(&configuration),
        register::<task::GeneralTaskUnit>(&configuration),
        register::<closed_loop::GeneralManipulationUnit>(&configuration),
    ])
}

/// The hand files declared so far and their units.
type Declared = Vec<(&'static str, &'static [Box<dyn RegisteredUnit>])>;
static DECLARED: Mutex<Declared> = Mutex::new(Vec::new());

/// The units of the hand file `text`, declared on first use and then reused (one set per
/// distinct file while the library is loaded).
pub fn hand_units(text: &str, origin: &str) -> Result<&'static [Box<dyn RegisteredUnit>], String> {
    let mut declared = lock(&DECLARED);
    if let Some((_, units)) = declared.iter().find(|(known, _)| *known == text) {
        return Ok(units);
    }
    let units: &'static [Box<dyn RegisteredUnit>] = keep(declare_hand_units(text, origin)?);
    declared.push((keep(text.to_owned()), units));
    Ok(units)
}

/// Frees the list of declared hand files when the library is unloaded (their units are
/// freed with everything else kept).
pub(crate) fn release_hand_units() {
    drop(std::mem::take(&mut *lock(&DECLARED)));
}

/// `finger[i].joint[j]`, the structured name of a joint.
fn joint_name(hand: &Hand, joint: usize) -> String {
    let info = &hand.joints()[joint];
    format!("finger[{}].joint[{}]", info.finger, info.index)
}

/// The unit of a rate of a quantity in `unit` ("m" -> "m/s").
fn rate_unit(unit: &str) -> &'static str {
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
struct HandParameters {
    /// m_o (kg).
    object_mass: Real,
    /// K_f[1,1] of each fingertip (N/m).
    normal_stiffness: Vec<Real>,
    /// B_f[1,1] of each fingertip (N s/m).
    normal_damping: Vec<Real>,
    /// The controller's parameters, when the unit has them.
    control: Option<ControlParameters>,
}

/// Gains per active object DOF, gamma mode and friction coefficients.
#[derive(Debug)]
struct ControlParameters {
    /// Kp per active DOF (1/s^2).
    position_gain: Vec<Real>,
    /// Kv per active DOF (1/s).
    velocity_gain: Vec<Real>,
    /// 0 none, 1 model, 2 planned, 3 delayed.
    gamma_mode: Integer,
    /// mu of each fingertip (1).
    friction: Vec<Real>,
}

impl HandParameters {
    fn declare(builder: &mut Builder, configuration: &HandConfiguration, control: bool) -> Self {
        let description = configuration.description();
        let fingers = &description.fingers;
        let per_finger = |builder: &mut Builder,
                          name: &str,
                          unit: &'static str,
                          text: &str,
                          value: &dyn Fn(usize) -> f64| {
            (0..fingers.len())
                .map(|i| {
                    builder.parameter(
                        format!("finger[{}].{name}", i + 1),
                        unit,
                        format!("{text} of fingertip {}", i + 1),
                        value(i),
                    )
                })
                .collect::<Vec<_>>()
        };
        let object_mass = builder.parameter(
            "object.mass",
            "kg",
            "Mass of the grasped object",
            description.object.mass,
        );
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
                        builder.parameter(
                            format!("{name}.{}", dof.name()),
                            unit,
                            format!("{name} of object coordinate {}, eq. (33)", dof.name()),
                            value,
                        )
                    })
                    .collect::<Vec<_>>()
            };
            ControlParameters {
                position_gain: gains(builder, "Kp", "1/s2", &controller.position_gain),
                velocity_gain: gains(builder, "Kv", "1/s", &controller.velocity_gain),
                gamma_mode: builder.integer_parameter(
                    "gamma_mode",
                    "Treatment of the deformation effect gamma: 0 none, 1 model, 2 planned, \
                     3 delayed",
                    controller.gamma_mode.code(),
                    (
                        GammaMode::ALL[0].code(),
                        GammaMode::ALL[GammaMode::ALL.len() - 1].code(),
                    ),
                ),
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
    fn build(
        &self,
        configuration: &HandConfiguration,
        values: &Values,
    ) -> Result<Hand, BuildError> {
        let mut description = configuration.description().clone();
        description.object.mass = values.real(self.object_mass);
        for (i, finger) in description.fingers.iter_mut().enumerate() {
            finger.fingertip.stiffness[0][0] = values.real(self.normal_stiffness[i]);
            finger.fingertip.damping[0][0] = values.real(self.normal_damping[i]);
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
        Hand::new(&description).map_err(|error| BuildError::Unit(error.to_string()))
    }
}

/// Joint positions and velocities as outputs (the plant's) or inputs (the controller's).
#[derive(Debug)]
struct JointSignals {
    /// phi per joint (rad or m).
    position: Vec<Real>,
    /// phi_dot per joint (rad/s or m/s).
    velocity: Vec<Real>,
}

/// Full object pose and twist, the signals between plant and controller.
#[derive(Debug)]
struct ObjectSignals {
    /// Position of the centre of mass (m), world frame.
    position: [Real; 3],
    /// Orientation quaternion [w, x, y, z] (1).
    orientation: [Real; 4],
    /// Linear velocity (m/s), world frame.
    velocity: [Real; 3],
    /// Angular velocity (rad/s), world frame.
    angular_velocity: [Real; 3],
}

/// How a signal group is declared: as outputs of the unit that computes it, or as inputs of
/// the unit that reads it.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Direction {
    Output,
    Input,
}

fn signal(
    builder: &mut Builder,
    direction: Direction,
    name: String,
    unit: &'static str,
    description: String,
    start: f64,
) -> Real {
    match direction {
        Direction::Output => builder.output(name, unit, description, &[]),
        Direction::Input => builder.input(name, unit, description, start),
    }
}

impl JointSignals {
    fn declare(builder: &mut Builder, hand: &Hand, direction: Direction) -> Self {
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

impl ObjectSignals {
    fn declare(builder: &mut Builder, hand: &Hand, direction: Direction) -> Self {
        let pose = hand.initial_object_pose();
        let mut vector =
            |name: &str, unit: &'static str, text: &str, components: &[&str], start: &[f64]| {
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
                    .collect::<Vec<_>>()
            };
        let axes = ["x", "y", "z"];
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
            &["w", "x", "y", "z"],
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

    fn write(&self, values: &mut Values, pose: &softfinger::general::ObjectPose, twist: &[f64; 6]) {
        for k in 0..3 {
            values.set_real(self.position[k], pose.position[k]);
            values.set_real(self.velocity[k], twist[k]);
            values.set_real(self.angular_velocity[k], twist[3 + k]);
        }
        for k in 0..4 {
            values.set_real(self.orientation[k], pose.orientation[k]);
        }
    }

    fn read(&self, values: &Values) -> (softfinger::general::ObjectPose, [f64; 6]) {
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
struct ReferenceSignals {
    /// u_o^d per active DOF (m or rad).
    position: Vec<Real>,
    /// Its rate (m/s or rad/s).
    velocity: Vec<Real>,
    /// Its second rate (m/s^2 or rad/s^2).
    acceleration: Vec<Real>,
}

impl ReferenceSignals {
    fn declare(builder: &mut Builder, hand: &Hand, direction: Direction) -> Self {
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
fn sized<const N: usize>(handles: Vec<Real>) -> [Real; N] {
    handles.try_into().expect("declared with N components")
}

/// One output per active object coordinate, named `object.<dof>` (x, y, z in m, rx, ry, rz in
/// rad: rotation-vector components of R_o R_o(0)^T).
fn coordinate_outputs(builder: &mut Builder, hand: &Hand, prefix: &str, text: &str) -> Vec<Real> {
    hand.object_degrees_of_freedom()
        .iter()
        .map(|dof: &ObjectDegreeOfFreedom| {
            builder.output(
                format!("{prefix}.{}", dof.name()),
                dof.unit(),
                format!("{text} {}", dof.name()),
                &[],
            )
        })
        .collect()
}

/// Per-fingertip friction margin and slip flag (controller and closed loop).
#[derive(Debug)]
struct FrictionOutputs {
    /// 1 - used/available friction of each fingertip (1).
    margin: Vec<Real>,
    /// Whether each fingertip's margin is below the slip threshold.
    slip_risk: Vec<Boolean>,
}

impl FrictionOutputs {
    fn declare(builder: &mut Builder, hand: &Hand, depends_on: &[u32]) -> Self {
        let fingers = 1..=hand.finger_count();
        FrictionOutputs {
            margin: fingers
                .clone()
                .map(|i| {
                    builder.output(
                        format!("finger[{i}].friction_margin"),
                        "1",
                        format!(
                            "Friction margin of fingertip {i}: 1 - (used / available) of the \
                             tangential force and torsional moment limits; < 0 means slipping"
                        ),
                        depends_on,
                    )
                })
                .collect(),
            slip_risk: fingers
                .map(|i| {
                    builder.boolean_output(
                        format!("finger[{i}].slip_risk"),
                        format!(
                            "Whether fingertip {i}'s friction margin is below the slip threshold"
                        ),
                    )
                })
                .collect(),
        }
    }

    fn write(&self, values: &mut Values, margins: &[f64], slip_risk: &[bool]) {
        for (i, (&margin, &risk)) in margins.iter().zip(slip_risk).enumerate() {
            values.set_real(self.margin[i], margin);
            values.set_boolean(self.slip_risk[i], risk);
        }
    }
}

/// Per-joint torque handles (`finger[i].joint[j].tau`), inputs of the plant, outputs of the
/// controller.
fn torque_signals(
    builder: &mut Builder,
    hand: &Hand,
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
            match direction {
                Direction::Input => builder.input(name, info.torque_unit(), text, 0.0),
                Direction::Output => builder.output(name, info.torque_unit(), text, depends_on),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model_description::UNIT_DEFINITIONS;

    const SHIPPED_HANDS: [&str; 3] = [
        "kim-two-finger.toml",
        "planar-three-finger.toml",
        "spatial-three-finger.toml",
    ];

    fn shipped(file: &str) -> String {
        let path = format!("{}/../examples/hands/{file}", env!("CARGO_MANIFEST_DIR"));
        std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{path}: {error}"))
    }

    #[test]
    fn names_become_model_identifier_prefixes() {
        assert_eq!(camel_case("kim_two_finger"), "KimTwoFinger");
        assert_eq!(camel_case("hand"), "Hand");
    }

    #[test]
    fn every_shipped_hand_declares_four_consistent_units() {
        let mut guids = Vec::new();
        for file in SHIPPED_HANDS {
            let units = hand_units(&shipped(file), file).expect("the shipped hand is valid");
            let identifiers: Vec<&str> = units
                .iter()
                .map(|unit| unit.declaration().model_identifier)
                .collect();
            let prefix = identifiers[0]
                .strip_suffix("Hand")
                .expect("the plant comes first");
            for (identifier, kind) in
                identifiers
                    .iter()
                    .zip(["Hand", "Controller", "Task", "Manipulation"])
            {
                assert_eq!(*identifier, format!("{prefix}{kind}"));
            }
            for unit in units {
                let declaration = unit.declaration();
                guids.push(declaration.guid.clone());
                let mut names: Vec<&str> = declaration
                    .variables
                    .iter()
                    .map(|v| v.name.as_str())
                    .collect();
                names.sort_unstable();
                let count = names.len();
                names.dedup();
                assert_eq!(
                    names.len(),
                    count,
                    "{}: duplicate variable names",
                    declaration.model_identifier
                );
                for variable in &declaration.variables {
                    if let Some(unit) = variable.unit {
                        assert!(
                            UNIT_DEFINITIONS.iter().any(|d| d.name == unit),
                            "{}: {} uses the undefined unit {unit}",
                            declaration.model_identifier,
                            variable.name
                        );
                    }
                }
                assert_eq!(
                    declaration.resources,
                    vec![(HAND_FILE, declaration.resources[0].1)]
                );
            }
            // Declared once per distinct file: the second lookup is the same set.
            let again = hand_units(&shipped(file), file).expect("valid");
            assert!(std::ptr::eq(units, again));
        }
        let count = guids.len();
        guids.sort();
        guids.dedup();
        assert_eq!(guids.len(), count, "every generated unit has its own GUID");
    }

    #[test]
    fn the_guid_follows_the_hand_file_beyond_its_variables() {
        let text = shipped("kim-two-finger.toml");
        let original = declare_hand_units(&text, "original").expect("valid");
        let changed = text.replacen("[task]", "# a comment changes the file\n[task]", 1);
        assert_ne!(changed, text, "the shipped file has a [task] table");
        let changed = declare_hand_units(&changed, "changed").expect("valid");
        assert_eq!(
            original[0].declaration().variables,
            changed[0].declaration().variables
        );
        assert_ne!(
            original[0].declaration().guid,
            changed[0].declaration().guid
        );
    }

    #[test]
    fn a_bad_hand_file_is_an_error_naming_the_key() {
        let text = shipped("kim-two-finger.toml").replacen("control_period", "control_perod", 1);
        let error = declare_hand_units(&text, "bad.toml")
            .map(|_| ())
            .unwrap_err();
        assert!(
            error.contains("bad.toml") && error.contains("control_perod"),
            "{error}"
        );
    }
}
