//! Hand descriptions made in code: the planar core's hand as a general hand, and n fingers
//! around a sphere.

use super::description::{
    default_gravity, default_slip_threshold, ContactDescription, ControllerDescription,
    FingerDescription, FingertipDescription, HandDescription, JointDescription, MoveDescription,
    ObjectDescription, TaskDescription, Vector3Field,
};
use super::joint::JointKind;
use super::object::ObjectDegreeOfFreedom;
use crate::parameters::{ContactPoint, Finger, Fingertip, GammaMode, Parameters};

impl HandDescription {
    /// The planar hand of the core (fingers along x, each one prismatic joint driven through
    /// its transmission) as a general hand: contact x only, object x only, no gravity, the
    /// planar controller's gains and gamma mode, its trapezoidal move as the task.
    pub fn from_planar(parameters: &Parameters) -> HandDescription {
        let fingers = parameters
            .fingers
            .iter()
            .zip(&parameters.fingertips)
            .zip(&parameters.object.contacts)
            .map(|((finger, tip), contact)| planar_finger(finger, tip, contact))
            .collect();
        let trajectory = &parameters.trajectory;
        let controller = &parameters.controller;
        let translation = parameters.object.initial_pose.translation.vector;
        let rotation = parameters.object.initial_pose.rotation.scaled_axis();
        HandDescription {
            name: "kim_two_finger".into(),
            description: "The paper's two-finger hand (Sec. 4.1, Fig. 3) as a general hand".into(),
            control_period: controller.period,
            integrator_tolerance: None,
            integrator_substeps: None,
            gravity: false,
            gravity_acceleration: default_gravity(),
            object: ObjectDescription {
                mass: parameters.object.mass,
                // The x-only object never rotates; any positive inertia gives the same motion.
                inertia: [[1e-3, 0.0, 0.0], [0.0, 1e-3, 0.0], [0.0, 0.0, 1e-3]],
                position: [translation.x, translation.y, translation.z],
                orientation: [rotation.x, rotation.y, rotation.z],
                degrees_of_freedom: vec![ObjectDegreeOfFreedom::X],
            },
            fingers,
            controller: ControllerDescription {
                position_gain: vec![controller.position_gain],
                velocity_gain: vec![controller.velocity_gain],
                gamma_mode: controller.gamma_mode,
                internal_force: 0.0,
                grasp_bandwidth: 0.0,
                slip_threshold: default_slip_threshold(),
            },
            task: TaskDescription {
                duration: trajectory.t_start + trajectory.t_move,
                moves: vec![MoveDescription {
                    degree_of_freedom: ObjectDegreeOfFreedom::X,
                    travel: trajectory.x_travel,
                    t_move: trajectory.t_move,
                    accel_fraction: trajectory.accel_fraction,
                    t_start: trajectory.t_start,
                }],
            },
        }
    }

    /// A generated hand for scaling studies: `finger_count` (>= 2) three-joint fingers (yaw,
    /// pitch, pitch) spaced evenly around the equator of a sphere of radius 0.04 m, pressing
    /// towards its centre; the object moves in x, y, z and rz; no gravity; model gamma; a
    /// 5 mm move in x over 1 s.
    pub fn fingers_around_sphere(finger_count: usize) -> HandDescription {
        let fingers = (0..finger_count)
            .map(|i| sphere_finger(2.0 * std::f64::consts::PI * i as f64 / finger_count as f64))
            .collect();
        let dofs = [
            ObjectDegreeOfFreedom::X,
            ObjectDegreeOfFreedom::Y,
            ObjectDegreeOfFreedom::Z,
            ObjectDegreeOfFreedom::Rz,
        ];
        HandDescription {
            name: format!("sphere_{finger_count}_fingers"),
            description: "generated: fingers around a sphere".into(),
            control_period: 0.002,
            integrator_tolerance: None,
            integrator_substeps: None,
            gravity: false,
            gravity_acceleration: default_gravity(),
            object: ObjectDescription {
                mass: 0.3,
                inertia: [[1.9e-4, 0.0, 0.0], [0.0, 1.9e-4, 0.0], [0.0, 0.0, 1.9e-4]],
                position: [0.0; 3],
                orientation: [0.0; 3],
                degrees_of_freedom: dofs.to_vec(),
            },
            fingers,
            controller: ControllerDescription {
                position_gain: vec![50.0; dofs.len()],
                velocity_gain: vec![10.0; dofs.len()],
                gamma_mode: GammaMode::Model,
                internal_force: SPHERE_NORMAL_FORCE,
                grasp_bandwidth: 0.0,
                slip_threshold: default_slip_threshold(),
            },
            task: TaskDescription {
                duration: 1.0,
                moves: vec![MoveDescription {
                    degree_of_freedom: ObjectDegreeOfFreedom::X,
                    travel: 0.005,
                    t_move: 1.0,
                    accel_fraction: 0.25,
                    t_start: 0.0,
                }],
            },
        }
    }
}

/// A planar finger as a general one: one prismatic joint along x driven through its
/// transmission, a fingertip acting along the contact normal x only.
fn planar_finger(finger: &Finger, tip: &Fingertip, contact: &ContactPoint) -> FingerDescription {
    let side = contact.side.sign();
    let mut stiffness = [[0.0; 4]; 4];
    stiffness[0][0] = tip.normal_stiffness();
    let mut damping = [[0.0; 4]; 4];
    damping[0][0] = tip.normal_damping();
    FingerDescription {
        base_position: [0.0; 3],
        base_orientation: [0.0; 3],
        initial_joint_positions: vec![0.0],
        joints: vec![JointDescription {
            name: None,
            kind: JointKind::Prismatic,
            axis: [1.0, 0.0, 0.0],
            offset: [0.0; 3],
            link_mass: finger.mass,
            link_center_of_mass: [0.0; 3],
            link_inertia: [[0.0; 3]; 3],
            motor_inertia: finger.motor_inertia,
            transmission: finger.transmission,
        }],
        fingertip: FingertipDescription {
            offset: [0.0; 3],
            axis: [side, 0.0, 0.0],
            radius: tip.radius,
            stiffness,
            damping,
            friction: 1.0,
            torsional_friction: 0.01,
            // The planar d is along +x; the contact frame's x points into the object, so a
            // left fingertip (side +1) keeps its sign, a right one flips it: both are
            // compressed when positive.
            initial_deformation: Some([side * tip.initial_deformation[0], 0.0, 0.0, 0.0]),
        },
        contact: ContactDescription {
            point: [-side * contact.half_width, 0.0, 0.0],
            normal: [-side, 0.0, 0.0],
            tangent: Some([0.0, 1.0, 0.0]),
        },
    }
}

/// The sphere's radius (m) in [`HandDescription::fingers_around_sphere`].
const SPHERE_RADIUS: f64 = 0.04;
/// The length of each of its fingers' links (m).
const SPHERE_LINK: f64 = 0.05;
/// Its fingertips' radius (m).
const SPHERE_TIP_RADIUS: f64 = 0.01;
/// The normal force each fingertip presses with at the start (N).
const SPHERE_NORMAL_FORCE: f64 = 2.0;
/// The fingertips' normal and tangential stiffness (N/m).
const SPHERE_STIFFNESS: (f64, f64) = (1000.0, 500.0);

/// A three-joint finger (yaw, pitch, pitch, the elbow at 30 degrees) at `angle` (rad) around
/// the sphere's equator, pressing towards its centre.
fn sphere_finger(angle: f64) -> FingerDescription {
    let elbow: f64 = 30f64.to_radians();
    let (normal_stiffness, tangent_stiffness) = SPHERE_STIFFNESS;
    let reach = 2.0 * SPHERE_LINK * elbow.cos();
    let distance =
        SPHERE_RADIUS + SPHERE_TIP_RADIUS + reach - SPHERE_NORMAL_FORCE / normal_stiffness;
    let (sin, cos) = angle.sin_cos();
    // The base's x axis points at the sphere's centre.
    let yaw = angle + std::f64::consts::PI;
    let joint = |axis: Vector3Field, offset: Vector3Field, mass: f64| JointDescription {
        name: None,
        kind: JointKind::Revolute,
        axis,
        offset,
        link_mass: mass,
        link_center_of_mass: [if mass > 0.0 { SPHERE_LINK / 2.0 } else { 0.0 }, 0.0, 0.0],
        link_inertia: [[1e-6, 0.0, 0.0], [0.0, 2e-5, 0.0], [0.0, 0.0, 2e-5]],
        motor_inertia: 1e-6,
        transmission: 0.01,
    };
    let mut stiffness = [[0.0; 4]; 4];
    stiffness[0][0] = normal_stiffness;
    stiffness[1][1] = tangent_stiffness;
    stiffness[2][2] = tangent_stiffness;
    FingerDescription {
        base_position: [distance * cos, distance * sin, 0.0],
        base_orientation: [0.0, 0.0, yaw],
        initial_joint_positions: vec![0.0, elbow, -2.0 * elbow],
        joints: vec![
            joint([0.0, 0.0, 1.0], [0.0; 3], 0.02),
            joint([0.0, 1.0, 0.0], [0.0; 3], 0.03),
            joint([0.0, 1.0, 0.0], [SPHERE_LINK, 0.0, 0.0], 0.03),
        ],
        fingertip: FingertipDescription {
            offset: [SPHERE_LINK, 0.0, 0.0],
            axis: [elbow.cos(), 0.0, -elbow.sin()],
            radius: SPHERE_TIP_RADIUS,
            stiffness,
            damping: [[0.0; 4]; 4],
            friction: 0.8,
            torsional_friction: 0.005,
            initial_deformation: None,
        },
        contact: ContactDescription {
            point: [SPHERE_RADIUS * cos, SPHERE_RADIUS * sin, 0.0],
            normal: [cos, sin, 0.0],
            tangent: Some([0.0, 0.0, 1.0]),
        },
    }
}

impl FingertipDescription {
    /// Sets the stiffness along the contact normal, `K[1,1]` (N/m), the entry the FMUs expose.
    pub fn set_normal_stiffness(&mut self, stiffness: f64) {
        self.stiffness[0][0] = stiffness;
    }

    /// Sets the damping along the contact normal, `B[1,1]` (N s/m), the entry the FMUs expose.
    pub fn set_normal_damping(&mut self, damping: f64) {
        self.damping[0][0] = damping;
    }
}
