//! MJCF (MuJoCo's XML) into the kinematic tree: `<compiler>` (angle, eulerseq,
//! inertiafromgeom), `<option gravity>`, the `<default>` classes with `childclass`, and the
//! `<worldbody>`'s bodies with their poses (pos with quat, euler, axisangle, xyaxes or zaxis),
//! hinge and slide joints, inertials and primitive geoms. What a hand file cannot hold is
//! refused with the element and its line; actuators, sensors, contact filters, assets and
//! visuals are counted and left out.

mod defaults;

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use roxmltree::{Document, Node};

use self::defaults::{Compiler, Defaults, InertiaFromGeoms};
use super::error::{ImportError, Location};
use super::inertia::{MassProperties, Primitive};
use super::orientation;
use super::tree::{ModelTree, NamedPoint, TreeBody, TreeJoint};
use super::xml::numbers;
use crate::general::JointKind;

/// MuJoCo's default geom density (kg/m^3).
const DEFAULT_DENSITY: f64 = 1000.0;

/// Top-level sections whose content never enters a hand file.
const IGNORED_SECTIONS: [&str; 10] = [
    "actuator",
    "sensor",
    "contact",
    "asset",
    "visual",
    "statistic",
    "keyframe",
    "custom",
    "size",
    "extension",
];

/// Elements inside a body that never enter a hand file.
const IGNORED_BODY_ELEMENTS: [&str; 2] = ["camera", "light"];

struct Reader<'a, 'input> {
    document: &'a Document<'input>,
    origin: &'a str,
    compiler: Compiler,
    defaults: Defaults,
    tree: ModelTree,
}

/// Reads an MJCF document (root `<mujoco>`; `origin` names it in messages).
pub(super) fn read(document: &Document, origin: &str) -> Result<ModelTree, ImportError> {
    let root = document.root_element();
    let mut reader = Reader {
        document,
        origin,
        compiler: Compiler::new(),
        defaults: Defaults::default(),
        tree: ModelTree::new(),
    };
    // Settings first: they apply to the whole file wherever they stand.
    for node in root.children().filter(Node::is_element) {
        match node.tag_name().name() {
            "compiler" => reader.compiler.read(document, node, origin)?,
            "default" => reader.defaults.read(document, node, origin)?,
            "option" => reader.option(node)?,
            _ => {}
        }
    }
    let mut world = None;
    for node in root.children().filter(Node::is_element) {
        match node.tag_name().name() {
            "compiler" | "default" | "option" => {}
            "worldbody" => world = Some(node),
            tag @ ("tendon" | "equality") => reader.refuse_section(node, tag)?,
            "include" => {
                return Err(reader.refusal(
                    node,
                    "included files are not read: merge them into one file",
                ))
            }
            tag if IGNORED_SECTIONS.contains(&tag) => {
                for child in node.children().filter(Node::is_element) {
                    reader.tree.ignore(child.tag_name().name());
                }
            }
            tag => reader.tree.ignore(tag),
        }
    }
    let world = world.ok_or_else(|| ImportError::Options {
        origin: origin.to_owned(),
        message: "the file has no <worldbody>".into(),
    })?;
    reader.contents(world, 0)?;
    Ok(reader.tree)
}

impl Reader<'_, '_> {
    fn refusal(&self, node: Node, message: impl Into<String>) -> ImportError {
        Location::of(self.document, node).error(self.origin, message)
    }

    /// Numbers of `node`'s attribute `name` (its own or its class's), `count` of them.
    fn numbers_of(
        &self,
        node: Node,
        name: &str,
        count: std::ops::RangeInclusive<usize>,
    ) -> Result<Option<Vec<f64>>, ImportError> {
        match self.defaults.attribute(node, name) {
            Some(text) => numbers(&text, name, count)
                .map(Some)
                .map_err(|message| self.refusal(node, message)),
            None => Ok(None),
        }
    }

    fn vector_of(&self, node: Node, name: &str) -> Result<Option<Vector3<f64>>, ImportError> {
        Ok(self
            .numbers_of(node, name, 3..=3)?
            .map(|v| Vector3::new(v[0], v[1], v[2])))
    }

    fn option(&mut self, node: Node) -> Result<(), ImportError> {
        if let Some(gravity) = self.vector_of(node, "gravity")? {
            self.tree.gravity = gravity;
        }
        let flag = node.children().find(|child| child.has_tag_name("flag"));
        if flag.and_then(|flag| flag.attribute("gravity")) == Some("disable") {
            self.tree.gravity = Vector3::zeros();
        }
        Ok(())
    }

    /// `<tendon>` and `<equality>` couple joints or close loops: refused when not empty.
    fn refuse_section(&self, node: Node, tag: &str) -> Result<(), ImportError> {
        let Some(child) = node.children().find(Node::is_element) else {
            return Ok(());
        };
        let why = if tag == "tendon" {
            "tendons couple joints, which the hand file's independent joints cannot represent"
        } else {
            "equality constraints close kinematic loops or couple joints, which the hand \
             file's serial chains cannot represent"
        };
        Err(self.refusal(child, why))
    }

    /// The orientation of `node` from whichever one of its orientation attributes it has.
    fn orientation(&self, node: Node) -> Result<UnitQuaternion<f64>, ImportError> {
        let forms = ["quat", "axisangle", "euler", "xyaxes", "zaxis"];
        let given: Vec<&str> = forms
            .into_iter()
            .filter(|form| self.defaults.attribute(node, form).is_some())
            .collect();
        if given.len() > 1 {
            return Err(self.refusal(
                node,
                format!(
                    "gives its orientation twice ({}): give one",
                    given.join(", ")
                ),
            ));
        }
        let Some(&form) = given.first() else {
            return Ok(UnitQuaternion::identity());
        };
        let count = match form {
            "quat" | "axisangle" => 4..=4,
            "xyaxes" => 6..=6,
            _ => 3..=3,
        };
        let v = self.numbers_of(node, form, count)?.unwrap_or_default();
        let vector = |i: usize| Vector3::new(v[i], v[i + 1], v[i + 2]);
        match form {
            "quat" => orientation::from_wxyz([v[0], v[1], v[2], v[3]]),
            "axisangle" => orientation::from_axis_angle(vector(0), self.compiler.angle(v[3])),
            "euler" => orientation::from_euler(
                [v[0], v[1], v[2]].map(|a| self.compiler.angle(a)),
                &self.compiler.euler_sequence,
            ),
            "xyaxes" => orientation::from_xy_axes(vector(0), vector(3)),
            _ => orientation::from_z_axis(vector(0)),
        }
        .map_err(|message| self.refusal(node, message))
    }

    /// `pos` and orientation of `node` as a pose.
    fn pose(&self, node: Node) -> Result<Isometry3<f64>, ImportError> {
        let position = self.vector_of(node, "pos")?.unwrap_or_default();
        Ok(Isometry3::from_parts(
            Translation3::from(position),
            self.orientation(node)?,
        ))
    }

    /// The elements inside body `index` (`node`), recursively.
    fn contents(&mut self, node: Node, index: usize) -> Result<(), ImportError> {
        let mut explicit = None;
        let mut geoms = Vec::new();
        for child in node.children().filter(Node::is_element) {
            self.defaults
                .check_class(self.document, child, self.origin)?;
            match child.tag_name().name() {
                "body" => self.body(child, index)?,
                "inertial" => explicit = Some(self.inertial(child)?),
                "joint" => {
                    let joint = self.joint(child, index)?;
                    self.tree.bodies[index].joints.push(joint);
                }
                "freejoint" => {
                    return Err(self.refusal(
                        child,
                        "a free joint makes the body free-floating; the hand file's palm is \
                         fixed to the world",
                    ))
                }
                "geom" => {
                    if let Some(point) = self.sphere_point(child)? {
                        self.tree.bodies[index].points.push(point);
                    }
                    geoms.push(child);
                }
                "site" => self.site(child, index)?,
                tag if IGNORED_BODY_ELEMENTS.contains(&tag) => self.tree.ignore(tag),
                tag => {
                    return Err(self.refusal(
                        child,
                        format!("<{tag}> inside a body is not read by the importer"),
                    ))
                }
            }
        }
        if index > 0 {
            self.tree.bodies[index].mass = self.body_mass(node, explicit, &geoms)?;
        }
        Ok(())
    }

    /// A child body `node` of body `parent`, with its contents.
    fn body(&mut self, node: Node, parent: usize) -> Result<(), ImportError> {
        let body = TreeBody {
            name: node.attribute("name").unwrap_or_default().to_owned(),
            parent: Some(parent),
            pose: self.pose(node)?,
            joints: Vec::new(),
            mass: MassProperties::ZERO,
            points: Vec::new(),
        };
        self.tree.bodies.push(body);
        let index = self.tree.bodies.len() - 1;
        self.contents(node, index)
    }

    /// A named `<site>` of body `index`: a point the hand file may name.
    fn site(&mut self, node: Node, index: usize) -> Result<(), ImportError> {
        let position = self.vector_of(node, "pos")?.unwrap_or_default();
        if let Some(name) = node.attribute("name") {
            self.tree.bodies[index].points.push(NamedPoint {
                name: name.to_owned(),
                position,
                radius: None,
            });
        }
        Ok(())
    }

    fn inertial(&self, node: Node) -> Result<MassProperties, ImportError> {
        let mass = self
            .numbers_of(node, "mass", 1..=1)?
            .ok_or_else(|| self.refusal(node, "an <inertial> needs a mass"))?[0];
        let diagonal = self.numbers_of(node, "diaginertia", 3..=3)?;
        let full = self.numbers_of(node, "fullinertia", 6..=6)?;
        let inertia = match (diagonal, full) {
            (Some(d), None) => Matrix3::from_diagonal(&Vector3::new(d[0], d[1], d[2])),
            // MJCF's order: Ixx, Iyy, Izz, Ixy, Ixz, Iyz.
            (None, Some(f)) => Matrix3::new(f[0], f[3], f[4], f[3], f[1], f[5], f[4], f[5], f[2]),
            _ => {
                return Err(self.refusal(
                    node,
                    "an <inertial> needs one of diaginertia and fullinertia",
                ))
            }
        };
        let pose = self.pose(node)?;
        Ok(MassProperties {
            mass,
            center: Vector3::zeros(),
            inertia,
        }
        .transformed(&pose))
    }

    fn joint(&self, node: Node, body: usize) -> Result<TreeJoint, ImportError> {
        let location = Location::of(self.document, node);
        if body == 0 {
            return Err(self.refusal(node, "a joint in <worldbody> itself moves nothing"));
        }
        let kind = match self.defaults.attribute(node, "type").as_deref() {
            None | Some("hinge") => JointKind::Revolute,
            Some("slide") => JointKind::Prismatic,
            Some("free") => {
                return Err(self.refusal(
                    node,
                    "a free joint makes the body free-floating; the hand file's palm is fixed \
                     to the world",
                ))
            }
            Some(other) => {
                return Err(self.refusal(
                    node,
                    format!(
                        "type=\"{other}\": the hand file's joints are hinges (revolute) and \
                         slides (prismatic) with one degree of freedom each"
                    ),
                ))
            }
        };
        let scalar = |name: &str| -> Result<f64, ImportError> {
            Ok(self.numbers_of(node, name, 1..=1)?.map_or(0.0, |v| v[0]))
        };
        if scalar("ref")? != 0.0 {
            return Err(self.refusal(
                node,
                "a non-zero ref shifts the joint's zero away from the body's pose; the hand \
                 file's joint positions start at it: set ref to 0 and move the body instead",
            ));
        }
        let axis = self.vector_of(node, "axis")?.unwrap_or_else(Vector3::z);
        if axis.norm() < 1e-14 {
            return Err(self.refusal(node, "the joint axis is zero"));
        }
        let limited = self.defaults.attribute(node, "limited");
        let range = match self.numbers_of(node, "range", 2..=2)? {
            Some(r) if limited.as_deref() != Some("false") => Some(match kind {
                JointKind::Revolute => [self.compiler.angle(r[0]), self.compiler.angle(r[1])],
                JointKind::Prismatic => [r[0], r[1]],
            }),
            _ => None,
        };
        Ok(TreeJoint {
            name: node.attribute("name").unwrap_or_default().to_owned(),
            location,
            kind,
            anchor: self.vector_of(node, "pos")?.unwrap_or_default(),
            axis: axis.normalize(),
            armature: scalar("armature")?,
            damping: scalar("damping")?,
            range,
        })
    }

    /// The shape of a primitive geom with its pose in the body; `None` for mesh-like geoms.
    fn primitive(&self, node: Node) -> Result<Option<(Primitive, Isometry3<f64>)>, ImportError> {
        let kind = self
            .defaults
            .attribute(node, "type")
            .unwrap_or_else(|| "sphere".into());
        let mut size = self.numbers_of(node, "size", 1..=3)?.unwrap_or_default();
        size.resize(3, 0.0);
        let mut pose = self.pose(node)?;
        if let Some(ends) = self.numbers_of(node, "fromto", 6..=6)? {
            let from = Vector3::new(ends[0], ends[1], ends[2]);
            let to = Vector3::new(ends[3], ends[4], ends[5]);
            let along = to - from;
            let rotation = orientation::from_z_axis(along)
                .map_err(|message| self.refusal(node, format!("fromto: {message}")))?;
            pose = Isometry3::from_parts(Translation3::from((from + to) / 2.0), rotation);
            let half_length_index = if matches!(kind.as_str(), "box" | "ellipsoid") {
                2
            } else {
                1
            };
            size[half_length_index] = along.norm() / 2.0;
        }
        let shape = match kind.as_str() {
            "sphere" => Primitive::Sphere(size[0]),
            "capsule" => Primitive::Capsule(size[0], size[1]),
            "cylinder" => Primitive::Cylinder(size[0], size[1]),
            "box" => Primitive::Box([size[0], size[1], size[2]]),
            "ellipsoid" => Primitive::Ellipsoid([size[0], size[1], size[2]]),
            _ => return Ok(None),
        };
        Ok(Some((shape, pose)))
    }

    /// A named sphere geom as a fingertip candidate.
    fn sphere_point(&self, node: Node) -> Result<Option<NamedPoint>, ImportError> {
        let Some(name) = node.attribute("name") else {
            return Ok(None);
        };
        Ok(match self.primitive(node)? {
            Some((Primitive::Sphere(radius), pose)) => Some(NamedPoint {
                name: name.to_owned(),
                position: pose.translation.vector,
                radius: Some(radius),
            }),
            _ => None,
        })
    }

    /// The body's mass properties by `<compiler inertiafromgeom>`: its inertial, or the sum
    /// of its geoms'.
    fn body_mass(
        &self,
        body: Node,
        explicit: Option<MassProperties>,
        geoms: &[Node],
    ) -> Result<MassProperties, ImportError> {
        match (self.compiler.inertia_from_geoms, explicit) {
            (InertiaFromGeoms::Never, None) => return Ok(MassProperties::ZERO),
            (InertiaFromGeoms::Never | InertiaFromGeoms::WhenMissing, Some(inertial)) => {
                return Ok(inertial)
            }
            _ => {}
        }
        let mut total = MassProperties::ZERO;
        for &geom in geoms {
            let mass = self.numbers_of(geom, "mass", 1..=1)?.map(|v| v[0]);
            let density = self
                .numbers_of(geom, "density", 1..=1)?
                .map_or(DEFAULT_DENSITY, |v| v[0]);
            match self.primitive(geom)? {
                Some((shape, pose)) => {
                    let mass = mass.unwrap_or_else(|| density * shape.volume());
                    total = total.plus(&shape.mass_properties(&pose, mass));
                }
                None if mass.unwrap_or(density) == 0.0 => {}
                None => {
                    let kind = self.defaults.attribute(geom, "type").unwrap_or_default();
                    let body_name = body.attribute("name").unwrap_or("(unnamed)");
                    return Err(self.refusal(
                        geom,
                        format!(
                            "body `{body_name}` has no <inertial>, so its mass would come from \
                             this {kind} geom, and meshes are not read: give the body an \
                             <inertial> (or the geom density=\"0\")"
                        ),
                    ));
                }
            }
        }
        Ok(total)
    }
}
