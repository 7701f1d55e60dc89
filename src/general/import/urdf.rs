//! URDF into the kinematic tree: links with their `<inertial>` (mass and inertia tensor in
//! the inertial origin), joints with origin xyz/rpy (fixed-axis roll, pitch, yaw), axis,
//! limits and damping. The root link is fixed to the world; revolute, continuous and
//! prismatic joints move, fixed joints fuse a link into its parent. Closed loops (a link with
//! two parents), floating and planar joints and mimic joints are refused with the element and
//! its line; transmissions, visuals, collisions and simulator extensions are left out.

use std::collections::HashMap;

use nalgebra::{Isometry3, Matrix3, Translation3, Vector3};
use roxmltree::{Document, Node};

use super::error::{ImportError, Location};
use super::inertia::MassProperties;
use super::orientation::from_roll_pitch_yaw;
use super::tree::{ModelTree, NamedPoint, TreeBody, TreeJoint};
use super::xml::numbers;
use crate::general::JointKind;

struct Reader<'a, 'input> {
    document: &'a Document<'input>,
    origin: &'a str,
}

/// A joint as read, before the tree is built.
struct JointElement<'a, 'input> {
    node: Node<'a, 'input>,
    parent: String,
    child: String,
    pose: Isometry3<f64>,
    joint: Option<TreeJoint>,
}

/// Reads a URDF document (root `<robot>`; `origin` names it in messages).
pub(super) fn read(document: &Document, origin: &str) -> Result<ModelTree, ImportError> {
    let reader = Reader { document, origin };
    let root = document.root_element();
    let mut tree = ModelTree::new();
    let mut links = Vec::new();
    let mut joints = Vec::new();
    for node in root.children().filter(Node::is_element) {
        match node.tag_name().name() {
            "link" => links.push(node),
            "joint" => joints.push(reader.joint(node)?),
            tag => tree.ignore(tag),
        }
    }
    let mut parent_joint: HashMap<&str, usize> = HashMap::new();
    for (index, joint) in joints.iter().enumerate() {
        if let Some(&first) = parent_joint.get(joint.child.as_str()) {
            let first = Location::of(document, joints[first].node);
            return Err(reader.refusal(
                joint.node,
                format!(
                    "link `{}` is already the child of the joint on line {}: a closed \
                     kinematic loop, which the hand file's serial chains cannot represent",
                    joint.child, first.line
                ),
            ));
        }
        parent_joint.insert(joint.child.as_str(), index);
    }
    let link_named: HashMap<&str, Node> = links
        .iter()
        .map(|&node| (node.attribute("name").unwrap_or_default(), node))
        .collect();
    for joint in &joints {
        for name in [&joint.parent, &joint.child] {
            if !link_named.contains_key(name.as_str()) {
                return Err(reader.refusal(joint.node, format!("link `{name}` is not defined")));
            }
        }
    }
    let roots: Vec<Node> = links
        .iter()
        .copied()
        .filter(|node| !parent_joint.contains_key(node.attribute("name").unwrap_or_default()))
        .collect();
    let [root_link] = roots.as_slice() else {
        return Err(ImportError::Options {
            origin: origin.to_owned(),
            message: format!(
                "the links form {} trees: a URDF robot has one root link",
                roots.len()
            ),
        });
    };
    // Parents before children: breadth first from the root.
    let mut queue = vec![(*root_link, 0usize, Isometry3::identity(), None::<TreeJoint>)];
    while let Some((node, parent, pose, joint)) = queue.pop() {
        tree.bodies.push(reader.link(node, parent, pose, joint)?);
        let index = tree.bodies.len() - 1;
        let name = node.attribute("name").unwrap_or_default();
        for element in joints.iter().filter(|joint| joint.parent == name) {
            let child = link_named[element.child.as_str()];
            queue.insert(0, (child, index, element.pose, element.joint.clone()));
        }
    }
    Ok(tree)
}

impl Reader<'_, '_> {
    fn refusal(&self, node: Node, message: impl Into<String>) -> ImportError {
        Location::of(self.document, node).error(self.origin, message)
    }

    fn child<'a, 'input>(&self, node: Node<'a, 'input>, tag: &str) -> Option<Node<'a, 'input>> {
        node.children().find(|child| child.has_tag_name(tag))
    }

    fn numbers_of(
        &self,
        node: Node,
        name: &str,
        count: usize,
    ) -> Result<Option<Vec<f64>>, ImportError> {
        match node.attribute(name) {
            Some(text) => numbers(text, name, count..=count)
                .map(Some)
                .map_err(|message| self.refusal(node, message)),
            None => Ok(None),
        }
    }

    fn required(&self, node: Node, name: &str) -> Result<f64, ImportError> {
        self.numbers_of(node, name, 1)?
            .map(|v| v[0])
            .ok_or_else(|| self.refusal(node, format!("needs the attribute {name}")))
    }

    /// The pose of an `<origin xyz rpy>` child of `node` (identity when there is none).
    fn origin(&self, node: Node) -> Result<Isometry3<f64>, ImportError> {
        let Some(origin) = self.child(node, "origin") else {
            return Ok(Isometry3::identity());
        };
        let xyz = self
            .numbers_of(origin, "xyz", 3)?
            .unwrap_or_else(|| vec![0.0; 3]);
        let rpy = self
            .numbers_of(origin, "rpy", 3)?
            .unwrap_or_else(|| vec![0.0; 3]);
        Ok(Isometry3::from_parts(
            Translation3::new(xyz[0], xyz[1], xyz[2]),
            from_roll_pitch_yaw([rpy[0], rpy[1], rpy[2]]),
        ))
    }

    /// A `<joint>`: its parent and child links, its pose and, unless it is fixed, the one
    /// degree of freedom it adds.
    fn joint<'a, 'input>(
        &self,
        node: Node<'a, 'input>,
    ) -> Result<JointElement<'a, 'input>, ImportError> {
        let link = |tag: &str| -> Result<String, ImportError> {
            self.child(node, tag)
                .and_then(|element| element.attribute("link"))
                .map(str::to_owned)
                .ok_or_else(|| self.refusal(node, format!("needs <{tag} link=\"...\">")))
        };
        let (parent, child) = (link("parent")?, link("child")?);
        let pose = self.origin(node)?;
        if let Some(mimic) = self.child(node, "mimic") {
            return Err(self.refusal(
                mimic,
                "a mimic joint is coupled to another joint, which the hand file's independent \
                 joints cannot represent",
            ));
        }
        let joint = match self.joint_kind(node)? {
            Some(kind) => Some(self.tree_joint(node, kind)?),
            None => None,
        };
        Ok(JointElement {
            node,
            parent,
            child,
            pose,
            joint,
        })
    }

    /// The kind of a `<joint type>`: none for a fixed joint, a refusal for what a hand file's
    /// joints cannot be.
    fn joint_kind(&self, node: Node) -> Result<Option<JointKind>, ImportError> {
        match node.attribute("type").unwrap_or_default() {
            "revolute" | "continuous" => Ok(Some(JointKind::Revolute)),
            "prismatic" => Ok(Some(JointKind::Prismatic)),
            "fixed" => Ok(None),
            "floating" => Err(self.refusal(
                node,
                "a floating joint makes the link free-floating; the hand file's palm is fixed \
                 to the world",
            )),
            other => Err(self.refusal(
                node,
                format!(
                    "type=\"{other}\": the hand file's joints are revolute, continuous or \
                     prismatic (one degree of freedom each), or fixed"
                ),
            )),
        }
    }

    /// The degree of freedom of a moving `<joint>` of `kind`: its axis, limits and damping.
    fn tree_joint(&self, node: Node, kind: JointKind) -> Result<TreeJoint, ImportError> {
        let axis = match self.child(node, "axis") {
            Some(axis) => {
                let v = self
                    .numbers_of(axis, "xyz", 3)?
                    .unwrap_or_else(|| vec![1.0, 0.0, 0.0]);
                Vector3::new(v[0], v[1], v[2])
            }
            None => Vector3::x(),
        };
        if axis.norm() < 1e-14 {
            return Err(self.refusal(node, "the joint axis is zero"));
        }
        let range = match (node.attribute("type"), self.child(node, "limit")) {
            (Some("continuous"), _) | (_, None) => None,
            (_, Some(limit)) => Some([
                self.numbers_of(limit, "lower", 1)?.map_or(0.0, |v| v[0]),
                self.numbers_of(limit, "upper", 1)?.map_or(0.0, |v| v[0]),
            ]),
        };
        let damping = match self.child(node, "dynamics") {
            Some(dynamics) => self
                .numbers_of(dynamics, "damping", 1)?
                .map_or(0.0, |v| v[0]),
            None => 0.0,
        };
        Ok(TreeJoint {
            name: node.attribute("name").unwrap_or_default().to_owned(),
            location: Location::of(self.document, node),
            kind,
            anchor: Vector3::zeros(),
            axis: axis.normalize(),
            armature: 0.0,
            damping,
            range,
        })
    }

    fn link(
        &self,
        node: Node,
        parent: usize,
        pose: Isometry3<f64>,
        joint: Option<TreeJoint>,
    ) -> Result<TreeBody, ImportError> {
        let mass = match self.child(node, "inertial") {
            Some(inertial) => {
                let mass = self
                    .child(inertial, "mass")
                    .ok_or_else(|| self.refusal(inertial, "needs <mass value=\"...\">"))?;
                let mass = self.required(mass, "value")?;
                let tensor = self
                    .child(inertial, "inertia")
                    .ok_or_else(|| self.refusal(inertial, "needs <inertia ixx=... izz=...>"))?;
                let mut moments = [0.0; 6];
                for (value, name) in moments
                    .iter_mut()
                    .zip(["ixx", "ixy", "ixz", "iyy", "iyz", "izz"])
                {
                    *value = self.required(tensor, name)?;
                }
                let [xx, xy, xz, yy, yz, zz] = moments;
                let inertia = Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
                MassProperties {
                    mass,
                    center: Vector3::zeros(),
                    inertia,
                }
                .transformed(&self.origin(inertial)?)
            }
            None => MassProperties::ZERO,
        };
        let mut points = Vec::new();
        for collision in node
            .children()
            .filter(|child| child.has_tag_name("collision"))
        {
            let sphere = self
                .child(collision, "geometry")
                .and_then(|geometry| self.child(geometry, "sphere"));
            if let (Some(name), Some(sphere)) = (collision.attribute("name"), sphere) {
                points.push(NamedPoint {
                    name: name.to_owned(),
                    position: self.origin(collision)?.translation.vector,
                    radius: Some(self.required(sphere, "radius")?),
                });
            }
        }
        Ok(TreeBody {
            name: node.attribute("name").unwrap_or_default().to_owned(),
            parent: Some(parent),
            pose,
            joints: joint.into_iter().collect(),
            mass,
            points,
        })
    }
}
