//! The hand description of imported fingers: the chains in the hand file's form (joint
//! offsets between anchors, axes, links about their joint, reflected motor inertia as
//! armature with D = 1), the soft fingertips, the object and the contacts of the grasp.

use nalgebra::{UnitQuaternion, Vector3};

use super::chain::Chain;
use super::error::ImportError;
use super::grasp::{fingertip_pose, Solid};
use super::settings::{default_controller, ImportSettings};
use crate::general::{
    ContactDescription, FingerDescription, FingertipDescription, HandDescription, JointDescription,
    ObjectDescription, TaskDescription,
};

fn array(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn diagonal(values: [f64; 4]) -> [[f64; 4]; 4] {
    std::array::from_fn(|r| std::array::from_fn(|c| if r == c { values[r] } else { 0.0 }))
}

/// The initial joint positions of every chain, by the settings' names; every name must be a
/// chain's joint and every value within the joint's range.
fn initial_positions(
    chains: &[Chain],
    settings: &ImportSettings,
    origin: &str,
) -> Result<Vec<Vec<f64>>, ImportError> {
    let options = |message: String| ImportError::Options {
        origin: origin.to_owned(),
        message,
    };
    for name in settings.initial_joint_positions.keys() {
        let known = chains
            .iter()
            .any(|chain| chain.joints.iter().any(|joint| &joint.source.name == name));
        if !known {
            return Err(options(format!(
                "initial_joint_positions: `{name}` is no joint of the fingers' chains"
            )));
        }
    }
    chains
        .iter()
        .map(|chain| {
            chain
                .joints
                .iter()
                .map(|joint| {
                    let source = &joint.source;
                    let value = settings
                        .initial_joint_positions
                        .get(&source.name)
                        .copied()
                        .unwrap_or(0.0);
                    match source.range {
                        Some([low, high]) if !(low..=high).contains(&value) => {
                            Err(options(format!(
                                "initial_joint_positions: `{}` = {value} is outside its range \
                             [{low}, {high}]",
                                source.name
                            )))
                        }
                        _ => Ok(value),
                    }
                })
                .collect()
        })
        .collect()
}

/// The hand file of `chains` with the grasp and the rest from `settings`.
pub(super) fn describe(
    chains: &[Chain],
    gravity: &Vector3<f64>,
    settings: &ImportSettings,
    name: String,
    origin: &str,
) -> Result<HandDescription, ImportError> {
    let options = |message: String| ImportError::Options {
        origin: origin.to_owned(),
        message,
    };
    let initial = initial_positions(chains, settings, origin)?;
    let radius = |chain: &Chain| chain.tip_radius.unwrap_or(settings.fingertip.radius);
    let poses: Vec<(Vector3<f64>, UnitQuaternion<f64>)> = chains
        .iter()
        .zip(&initial)
        .map(|(chain, q)| fingertip_pose(chain, q))
        .collect();
    let tips: Vec<Vector3<f64>> = poses.iter().map(|(tip, _)| *tip).collect();
    let object = &settings.object;
    let center = match object.position {
        Some(position) => Vector3::from(position),
        None => tips.iter().sum::<Vector3<f64>>() / tips.len() as f64,
    };
    let mean_radius = chains.iter().map(radius).sum::<f64>() / chains.len() as f64;
    let solid = Solid::of(object, &center, &tips, mean_radius).map_err(&options)?;
    let object_rotation = UnitQuaternion::from_scaled_axis(Vector3::from(object.orientation));
    let mut fingers = Vec::new();
    for ((chain, q), (tip, link_rotation)) in chains.iter().zip(&initial).zip(&poses) {
        let local = object_rotation.inverse() * (tip - center);
        let (point, normal) = solid.contact(&local).ok_or_else(|| {
            options(format!(
                "fingertip `{}` sits at the object's centre: move the object",
                chain.tip_name
            ))
        })?;
        // The tip presses along the inward normal; the axis is fixed in the last link.
        let inward_world = -(object_rotation * normal);
        let last = chain.joints.last().expect("a chain has at least one joint");
        let mut previous = Vector3::zeros();
        let joints = chain
            .joints
            .iter()
            .map(|joint| {
                let offset = joint.anchor - previous;
                previous = joint.anchor;
                let link = &joint.link;
                let inertia = (link.inertia + link.inertia.transpose()) / 2.0;
                JointDescription {
                    name: Some(joint.source.name.clone()),
                    kind: joint.source.kind,
                    axis: array(&joint.axis),
                    offset: array(&offset),
                    link_mass: link.mass,
                    link_center_of_mass: if link.mass > 0.0 {
                        array(&(link.center - joint.anchor))
                    } else {
                        [0.0; 3]
                    },
                    link_inertia: std::array::from_fn(|r| std::array::from_fn(|c| inertia[(r, c)])),
                    motor_inertia: joint.source.armature,
                    transmission: 1.0,
                }
            })
            .collect();
        let tip_settings = &settings.fingertip;
        fingers.push(FingerDescription {
            base_position: array(&chain.base.translation.vector),
            base_orientation: array(&chain.base.rotation.scaled_axis()),
            initial_joint_positions: q.clone(),
            joints,
            fingertip: FingertipDescription {
                offset: array(&(chain.tip - last.anchor)),
                axis: array(&(link_rotation.inverse() * inward_world)),
                radius: radius(chain),
                stiffness: diagonal(tip_settings.stiffness),
                damping: diagonal(tip_settings.damping),
                friction: tip_settings.friction,
                torsional_friction: tip_settings.torsional_friction,
                initial_deformation: None,
            },
            contact: ContactDescription {
                point: array(&point),
                normal: array(&normal),
                tangent: None,
            },
        });
    }
    let dofs = object.degrees_of_freedom.clone();
    let inertia = solid.inertia(object.mass);
    Ok(HandDescription {
        name,
        description: settings
            .description
            .clone()
            .unwrap_or_else(|| format!("imported from {origin}")),
        control_period: settings.control_period,
        integrator_tolerance: settings.integrator_tolerance,
        integrator_substeps: None,
        gravity: settings.gravity,
        gravity_acceleration: array(gravity),
        object: ObjectDescription {
            mass: object.mass,
            inertia: std::array::from_fn(|r| std::array::from_fn(|c| inertia[(r, c)])),
            position: array(&center),
            orientation: object.orientation,
            degrees_of_freedom: dofs.clone(),
        },
        fingers,
        controller: settings
            .controller
            .clone()
            .unwrap_or_else(|| default_controller(dofs.len())),
        task: settings.task.clone().unwrap_or(TaskDescription {
            duration: 1.0,
            moves: Vec::new(),
        }),
    })
}
