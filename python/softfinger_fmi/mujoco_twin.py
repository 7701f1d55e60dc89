"""A MuJoCo twin of a hand file (examples/hands/spatial-three-finger.toml, and the planar
planar-three-finger.toml and kim-two-finger.toml, whose objects move in some DOFs only): the same
fingers, links, motors and object as an MJCF model, soft frictional contacts between the
fingertip spheres and the object, and a grasp controller inside MuJoCo, so that the general
model's cost per control period can be set against what a MuJoCo user would run instead
(benches/mujoco_twin.py, docs/performance.md).

What is the same as the hand file: the chain of every finger (base pose, joint offsets and
axes, revolute joints as hinges and prismatic ones as slides, link masses, centres of mass and
inertias), the object's degrees of freedom (a free joint, or one slide or hinge joint per
listed DOF), the motors' rotor inertia reflected through
the transmissions (armature = I_m / D^2), the fingertip radii, the object's mass, inertia and
size, gravity, the friction coefficients (Coulomb and torsional, condim 4) and the task (the
trapezoidal moves of [task]).

What MuJoCo cannot represent, and what the twin does instead:
- The fingertip's stiffness: a MuJoCo contact is a soft constraint whose force per penetration
  depends on the effective mass at the contact. The twin gives the normal direction the
  file's normal stiffness K[1][1] at the grasp's operating point: `solref` in MuJoCo's direct
  (negative: stiffness, damping) form, calibrated by a static hold so that each contact's
  normal force over its penetration is K[1][1] (`calibrate_stiffness`), critically damped,
  `solimp` with a constant impedance. The tangential and torsional stiffness have no
  counterpart: MuJoCo's friction is a velocity-level constraint; `noslip_iterations` removes
  its creep.
- Where the friction acts: in the hand file the tangential spring acts at the fingertip
  sphere's centre, so the sphere may turn under the object; in MuJoCo the rigid sphere is
  part of the last link and a sticking contact carries the object with the sphere's surface.
  Over the 5 mm lift the last links turn, and the object rises 0.46 mm more than the
  fingertip centres (r_tip times the turn). The planar disc, turned by rolling spheres, turns
  up to (R + r_tip) / R = 1.25 times the task's rotation.
- The controller: eq. (33) with the gamma compensation is the hand file's own; the twin holds
  and lifts the object with what a MuJoCo user writes: per joint a PD position actuator
  towards the inverse-kinematics pose along the task, a motor whose feed-forward torque
  G^T f_grasp presses with the grasp forces of the generalised eq. (34) (the internal force
  along every normal plus an equal share of the weight), and gravity compensation of the links
  (`gravcomp`). The actuator commands of every control period are computed before the run,
  so a period is: write the commands, `mj_step` over the period.
- A link without rotational inertia (the paper's prismatic fingers): MuJoCo refuses a moving
  body without inertia, so the twin gives it LINK_INERTIA_FLOOR on the diagonal, which a slide
  joint never feels.

A hand imported from an MJCF file (docs/import.md) can run its source model instead of the
generated one: `build(HAND, source=MODEL)` (mujoco_twin_imported.py; the LEAP grasp's twin).

Needs the `mujoco` package (optional in scripts/python-env).
"""

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

# Impedance of the soft contacts: constant (dmin = dmax), so that the force per penetration
# does not depend on the penetration.
IMPEDANCE = 0.95
SOLIMP = [IMPEDANCE, IMPEDANCE, 0.001, 0.5, 2]
# Bandwidth (rad/s) and damping ratio of the joint PD actuators, against the joint's
# reflected inertia (armature plus links).
PD_BANDWIDTH = 40.0
PD_DAMPING_RATIO = 0.7
# Diagonal inertia (kg m^2) of a link the hand file gives none (see the module's text).
LINK_INERTIA_FLOOR = 1e-9
# MuJoCo joint of each object DOF of a hand file: (type, axis).
OBJECT_JOINTS = {
    "x": ("slide", [1, 0, 0]), "y": ("slide", [0, 1, 0]), "z": ("slide", [0, 0, 1]),
    "rx": ("hinge", [1, 0, 0]), "ry": ("hinge", [0, 1, 0]), "rz": ("hinge", [0, 0, 1]),
}
# The joint types a finger's joint kind becomes.
FINGER_JOINTS = {"revolute": "hinge", "prismatic": "slide"}


def import_mujoco(script):
    """The `mujoco` module, or None after printing why `script` (a bench) is skipped."""
    try:
        import mujoco
    except ImportError as error:
        print(f"{script}: skipped: the mujoco package is not importable ({error}); "
              "scripts/python-env installs it as an optional package")
        return None
    return mujoco


def load_hand(path):
    """The hand file as a dict (the TOML of examples/hands/)."""
    with open(path, "rb") as handle:
        return tomllib.load(handle)


def quaternion(rotation_vector):
    """The unit quaternion [w, x, y, z] of a rotation vector."""
    vector = np.asarray(rotation_vector, dtype=float)
    angle = np.linalg.norm(vector)
    if angle < 1e-15:
        return np.array([1.0, 0.0, 0.0, 0.0])
    axis = vector / angle
    return np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * axis])


def numbers(values):
    return " ".join(repr(float(v)) for v in np.ravel(values))


def full_inertia(matrix):
    """MJCF fullinertia: Ixx Iyy Izz Ixy Ixz Iyz (a matrix of zeros: LINK_INERTIA_FLOOR)."""
    m = np.asarray(matrix, dtype=float)
    if not m.any():
        m = LINK_INERTIA_FLOOR * np.eye(3)
    return numbers([m[0, 0], m[1, 1], m[2, 2], m[0, 1], m[0, 2], m[1, 2]])


def joint_names(hand):
    """The twin's joint names in the hand file's order: a joint's `name` (an imported hand's
    joints keep the source model's names), else finger{f}_joint{j}."""
    return [
        joint.get("name", f"finger{f}_joint{j}")
        for f, finger in enumerate(hand["fingers"], start=1)
        for j, joint in enumerate(finger["joints"], start=1)
    ]


def contact_radius(hand):
    """The object sphere's radius (m): the mean distance of the file's contact points from
    the object's origin."""
    radii = [float(np.linalg.norm(finger["contact"]["point"])) for finger in hand["fingers"]]
    radius = float(np.mean(radii))
    # The shipped file rounds its contact points to 0.1 mm.
    if max(radii) - min(radii) > 0.01 * radius:
        raise ValueError("the twin models a sphere: every contact point must lie within 1 % of one distance from the object's origin")
    return radius


def friction(tip):
    """MJCF pair friction (condim 4) of a hand file's fingertip: Coulomb twice, torsional (m),
    the unused rolling terms."""
    return [float(tip["friction"]), float(tip["friction"]), float(tip["torsional_friction"]), 0.0001, 0.0001]


def mjcf(hand, timestep, noslip_iterations, stiffness, gains=None):
    """The MJCF text of the hand's twin. `timestep` (s) is MuJoCo's step; `stiffness` the
    direct-form solref stiffness of the contacts (MuJoCo's reference acceleration per metre of
    penetration, 1/s^2), one for all or one per fingertip; `gains` the (kp, kv) of every
    joint's PD actuator, joint by joint (N m/rad, N m s/rad; default 0)."""
    object_ = hand["object"]
    joint_count = sum(len(finger["joints"]) for finger in hand["fingers"])
    gains = iter([(0.0, 0.0)] * joint_count if gains is None else gains)
    names = iter(joint_names(hand))
    radius = contact_radius(hand)
    solrefs = contact_solrefs(hand, stiffness)
    gravity = hand.get("gravity_acceleration", [0.0, 0.0, -9.81]) if hand.get("gravity") else [0.0, 0.0, 0.0]
    lines = [
        f'<mujoco model="{hand["name"]}_twin">',
        '  <compiler angle="radian" inertiafromgeom="false"/>',
        f'  <option timestep="{timestep!r}" integrator="implicitfast" cone="elliptic" '
        f'noslip_iterations="{noslip_iterations}" gravity="{numbers(gravity)}"/>',
        '  <default><geom contype="0" conaffinity="0"/></default>',
        "  <worldbody>",
    ]
    actuators, pairs = [], []
    for f, finger in enumerate(hand["fingers"], start=1):
        lines.append(
            f'    <body name="finger{f}" pos="{numbers(finger["base_position"])}" '
            f'quat="{numbers(quaternion(finger.get("base_orientation", [0, 0, 0])))}">'
        )
        depth = 0
        for j, joint in enumerate(finger["joints"], start=1):
            kind = FINGER_JOINTS.get(joint["kind"])
            if kind is None:
                raise ValueError(f"fingers[{f}].joints[{j}]: the twin models revolute and prismatic joints only")
            armature = joint.get("motor_inertia", 0.0) / joint["transmission"] ** 2
            indent = "      " + "  " * depth
            name = next(names)
            lines += [
                f'{indent}<body name="finger{f}_link{j}" pos="{numbers(joint.get("offset", [0, 0, 0]))}" gravcomp="1">',
                f'{indent}  <joint name="{name}" type="{kind}" axis="{numbers(joint["axis"])}" '
                f'armature="{armature!r}"/>',
                f'{indent}  <inertial pos="{numbers(joint.get("link_center_of_mass", [0, 0, 0]))}" '
                f'mass="{float(joint["link_mass"])!r}" fullinertia="{full_inertia(joint["link_inertia"])}"/>',
            ]
            actuators += actuator_lines(name, *next(gains))
            depth += 1
        tip = finger["fingertip"]
        indent = "      " + "  " * depth
        lines.append(
            f'{indent}<geom name="fingertip{f}" type="sphere" size="{float(tip["radius"])!r}" '
            f'pos="{numbers(tip.get("offset", [0, 0, 0]))}"/>'
        )
        lines.append(f'{indent}<site name="fingertip{f}" pos="{numbers(tip.get("offset", [0, 0, 0]))}"/>')
        # Close the links, innermost first, then the base.
        lines += ["    " + "  " * level + "</body>" for level in reversed(range(depth + 1))]
        pairs.append(
            f'    <pair geom1="fingertip{f}" geom2="object" condim="4" friction="{numbers(friction(tip))}" '
            f'solref="{numbers(solrefs[f - 1])}" solimp="{numbers(SOLIMP)}"/>'
        )
    lines += [
        f'    <body name="object" pos="{numbers(object_["position"])}" '
        f'quat="{numbers(quaternion(object_.get("orientation", [0, 0, 0])))}">',
        *object_joint_lines(object_),
        f'      <inertial pos="0 0 0" mass="{float(object_["mass"])!r}" fullinertia="{full_inertia(object_["inertia"])}"/>',
        f'      <geom name="object" type="sphere" size="{radius!r}"/>',
        "    </body>",
        "  </worldbody>",
        "  <contact>",
        *pairs,
        "  </contact>",
        "  <actuator>",
        *actuators,
        "  </actuator>",
        "</mujoco>",
    ]
    return "\n".join(lines) + "\n"


def object_joint_lines(object_):
    """MJCF of the object's joints: a free joint when it moves in all six DOFs (or the file
    lists none), else one slide or hinge joint per listed DOF."""
    dofs = object_.get("degrees_of_freedom", list(OBJECT_JOINTS))
    if sorted(dofs) == sorted(OBJECT_JOINTS):
        return ["      <freejoint/>"]
    return [
        f'      <joint name="object_{dof}" type="{OBJECT_JOINTS[dof][0]}" axis="{numbers(OBJECT_JOINTS[dof][1])}"/>'
        for dof in dofs
    ]


def contact_solrefs(hand, stiffness):
    """Per fingertip, the direct-form solref (-stiffness, -damping) of its contact:
    `stiffness` (1/s^2, one for all or one per fingertip), critically damped per unit of
    effective mass."""
    values = np.broadcast_to(np.asarray(stiffness, float), len(hand["fingers"]))
    return [[-float(value), -2.0 * math.sqrt(value)] for value in values]


def actuator_lines(joint, kp, kv):
    """MJCF of a joint's two actuators: the PD position actuator (kp N m/rad, kv N m s/rad)
    and the feed-forward motor (N m)."""
    return [
        f'    <position name="{joint}_hold" joint="{joint}" kp="{float(kp)!r}" kv="{float(kv)!r}"/>',
        f'    <motor name="{joint}_press" joint="{joint}"/>',
    ]


def normal_stiffness(hand):
    """The fingertips' normal stiffness K[1][1] (N/m), one for all: every contact of the twin
    is calibrated to it."""
    values = {finger["fingertip"]["stiffness"][0][0] for finger in hand["fingers"]}
    if len(values) != 1:
        raise ValueError(f"the twin needs one normal stiffness for every fingertip, the file has {sorted(values)}")
    return values.pop()


def trapezoid(travel, t_move, accel_fraction, t_start, time):
    """Position of the planar planner's trapezoidal move at `time` (from 0 to travel)."""
    t = min(max(time - t_start, 0.0), t_move)
    t_a = accel_fraction * t_move
    peak = travel / (t_move - t_a)
    if t < t_a:
        return 0.5 * peak / t_a * t * t
    if t <= t_move - t_a:
        return 0.5 * peak * t_a + peak * (t - t_a)
    remaining = t_move - t
    return travel - 0.5 * peak / t_a * remaining * remaining


def desired_object_pose(hand, time):
    """The task's desired object pose at `time`: position (m) and rotation matrix, the
    rotation moves (rx, ry, rz; rad) added to the initial rotation vector."""
    position = np.array(hand["object"]["position"], dtype=float)
    rotation = np.array(hand["object"].get("orientation", [0.0, 0.0, 0.0]), dtype=float)
    for move in hand["task"].get("moves", []):
        dof = move["degree_of_freedom"]
        if dof not in OBJECT_JOINTS:
            raise ValueError(f"the twin cannot follow a move of `{dof}`")
        travel = trapezoid(
            move["travel"], move["t_move"], move.get("accel_fraction", 0.25), move.get("t_start", 0.0), time
        )
        if dof.startswith("r"):
            rotation["xyz".index(dof[1])] += travel
        else:
            position["xyz".index(dof)] += travel
    return position, rotation_matrix(rotation)


def desired_object_position(hand, time):
    """The task's desired object position (m) at `time`."""
    return desired_object_pose(hand, time)[0]


def rotation_matrix(rotation_vector):
    """The rotation matrix of a rotation vector (rad), by Rodrigues' formula."""
    vector = np.asarray(rotation_vector, dtype=float)
    angle = np.linalg.norm(vector)
    if angle < 1e-15:
        return np.eye(3)
    axis = vector / angle
    cross = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * cross + (1 - math.cos(angle)) * cross @ cross


def penetrations(hand):
    """Per fingertip, the grasp's normal penetration (m): the file's initial deformation
    along the normal, or else the internal force over the normal stiffness."""
    internal = hand["controller"].get("internal_force", 0.0)
    return [
        float(finger["fingertip"].get("initial_deformation", [0.0])[0]) or internal / normal_stiffness(hand)
        for finger in hand["fingers"]
    ]


@dataclass
class Twin:
    """A built twin: the model, its data at the initial grasp, and the actuator commands of
    every control period of the task."""

    hand: dict
    model: object
    data: object
    period: float
    steps_per_period: int
    commands: np.ndarray  # (periods + 1, actuators): per sample the poses and the torques
    stiffness: np.ndarray  # solref stiffness per fingertip (1/s^2)
    mjcf: str  # the model's MJCF text
    initial_qpos: np.ndarray  # the initial grasp
    object_address: int  # where the object's first joint starts in qpos

    def reset(self):
        """Back to the initial grasp at t = 0."""
        import mujoco

        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[:] = self.initial_qpos
        mujoco.mj_forward(self.model, self.data)

    def run_period(self, k):
        """Control period k: the commands of sample k held over one period."""
        import mujoco

        self.data.ctrl[:] = self.commands[k]
        mujoco.mj_step(self.model, self.data, nstep=self.steps_per_period)

    def run_unactuated(self, periods):
        """`periods` control periods with the actuators disabled: the grasp is the
        controller's, so the object falls."""
        import mujoco

        flags = self.model.opt.disableflags
        self.model.opt.disableflags = flags | mujoco.mjtDisableBit.mjDSBL_ACTUATION
        try:
            mujoco.mj_step(self.model, self.data, nstep=periods * self.steps_per_period)
        finally:
            self.model.opt.disableflags = flags

    def object_position(self):
        """The object's position (m) now."""
        return self.object_position_in(self.data.qpos)

    def object_position_in(self, qpos):
        """The object's position (m) in the vector of joint positions `qpos`: a free joint's
        first three entries, or the initial position moved along each slide joint's axis."""
        import mujoco

        body = self.model.body("object").id
        first, count = self.model.body_jntadr[body], self.model.body_jntnum[body]
        if self.model.jnt_type[first] == mujoco.mjtJoint.mjJNT_FREE:
            return np.array(qpos[self.object_address : self.object_address + 3])
        position = np.array(self.hand["object"]["position"], dtype=float)
        rotation = rotation_matrix(self.hand["object"].get("orientation", [0.0, 0.0, 0.0]))
        for joint in range(first, first + count):
            if self.model.jnt_type[joint] == mujoco.mjtJoint.mjJNT_SLIDE:
                position += qpos[self.model.jnt_qposadr[joint]] * (rotation @ self.model.jnt_axis[joint])
        return position

    def normal_forces(self):
        """Normal force of every active fingertip contact (N)."""
        import mujoco

        forces = np.zeros(6)
        result = []
        for i in range(self.data.ncon):
            mujoco.mj_contactForce(self.model, self.data, i, forces)
            result.append(forces[0])
        return result

    def penetrations(self):
        return [-self.data.contact[i].dist for i in range(self.data.ncon)]

    def fingertip_contacts(self):
        """Per fingertip, its contact's (normal force (N), penetration (m)), (0, 0) when
        it is open."""
        import mujoco

        fingertips = [self.model.geom(f"fingertip{f}").id for f in range(1, len(self.hand["fingers"]) + 1)]
        result = np.zeros((len(fingertips), 2))
        forces = np.zeros(6)
        for i in range(self.data.ncon):
            contact = self.data.contact[i]
            mujoco.mj_contactForce(self.model, self.data, i, forces)
            finger = fingertips.index(contact.geom1 if contact.geom1 in fingertips else contact.geom2)
            result[finger] = forces[0], -contact.dist
        return result


def _place(model, data):
    """Frames and the joint axes' motion (cdof) for the current qpos: what mj_jacSite needs."""
    import mujoco

    mujoco.mj_kinematics(model, data)
    mujoco.mj_comPos(model, data)


def _inverse_kinematics(model, data, site_ids, dof_ranges, targets, iterations=50):
    """Joint positions that put every fingertip centre at its target (damped Gauss-Newton,
    one 3x3 block per finger)."""
    import mujoco

    jacobian = np.zeros((3, model.nv))
    for _ in range(iterations):
        _place(model, data)
        worst = 0.0
        for site, dofs, target in zip(site_ids, dof_ranges, targets):
            error = target - data.site_xpos[site]
            worst = max(worst, np.linalg.norm(error))
            mujoco.mj_jacSite(model, data, jacobian, None, site)
            block = jacobian[:, dofs]
            step = np.linalg.solve(block.T @ block + 1e-12 * np.eye(len(dofs)), block.T @ error)
            data.qpos[dofs] += step  # hinge and slide joints: qpos and dof addresses coincide
        if worst < 1e-13:
            return
    raise RuntimeError(f"the twin's inverse kinematics did not converge (residual {worst:.2e} m)")


def finger_addresses(hand, model):
    """Per finger, the qpos (= dof) addresses of its joints in the twin, found by name."""
    import mujoco

    names = iter(joint_names(hand))
    addresses = []
    for finger in hand["fingers"]:
        finger_joints = []
        for _ in finger["joints"]:
            joint = model.joint(next(names))
            one_dof = int(model.jnt_type[joint.id]) in (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
            if not one_dof or model.jnt_qposadr[joint.id] != model.jnt_dofadr[joint.id]:
                raise ValueError(f"the twin's joint {joint.name} must be a hinge or slide ahead of the object's joints")
            finger_joints.append(int(model.jnt_qposadr[joint.id]))
        addresses.append(finger_joints)
    return addresses


def _grasp_poses(hand, model, data, depths):
    """Per sample of the task: the fingertip targets along the desired object motion, their
    joint positions and the feed-forward joint torques G^T f_grasp, in the hand file's joint
    order."""
    import mujoco

    period = hand["control_period"]
    periods = round(hand["task"]["duration"] / period)
    fingers = hand["fingers"]
    site_ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, f"fingertip{f}") for f in range(1, len(fingers) + 1)]
    dof_ranges = finger_addresses(hand, model)
    joints = np.concatenate(dof_ranges)
    mass = hand["object"]["mass"]
    gravity = np.array(hand.get("gravity_acceleration", [0, 0, -9.81])) if hand.get("gravity") else np.zeros(3)
    normal = normal_stiffness(hand)
    jacobian = np.zeros((3, model.nv))
    data.qpos[joints] = np.concatenate([f["initial_joint_positions"] for f in fingers])
    poses, torques = [], []
    for k in range(periods + 1):
        centre, rotation = desired_object_pose(hand, k * period)
        targets, forces, outwards = [], [], []
        for finger, depth in zip(fingers, depths):
            outward = rotation @ np.asarray(finger["contact"]["normal"], float)
            outward /= np.linalg.norm(outward)
            point = rotation @ np.asarray(finger["contact"]["point"], float)
            radius = finger["fingertip"]["radius"]
            targets.append(centre + point + outward * (radius - depth))
            outwards.append(outward)
            # Force of the finger on the object: press along the inward normal with the
            # grasp's normal force, carry an equal share of the weight.
            forces.append(-normal * depth * outward - mass * gravity / len(fingers))
        _inverse_kinematics(model, data, site_ids, dof_ranges, targets)
        _place(model, data)
        torque = np.zeros(model.nv)
        for site, dofs, force, target, finger, outward, depth in zip(
            site_ids, dof_ranges, forces, targets, fingers, outwards, depths
        ):
            # The force acts where the spheres touch: the fingertip's radius less half the
            # penetration from its centre, towards the object.
            touch = target - outward * (finger["fingertip"]["radius"] - depth / 2)
            mujoco.mj_jac(model, data, jacobian, None, touch, model.site_bodyid[site])
            torque[dofs] = jacobian[:, dofs].T @ force
        poses.append(data.qpos[joints].copy())
        torques.append(torque[joints])
    return np.array(poses), np.array(torques)


def model_text(hand, source, timestep, noslip_iterations, stiffness, gains=None):
    """The twin's MJCF: generated from the hand file, or, for a hand imported from the MJCF
    file `source`, that file with the object, the fingertips and the controller added
    (mujoco_twin_imported)."""
    if source is None:
        return mjcf(hand, timestep, noslip_iterations, stiffness, gains)
    from softfinger_fmi import mujoco_twin_imported

    return mujoco_twin_imported.mjcf(hand, source, timestep, noslip_iterations, stiffness, gains)


def build(hand_path, timestep=None, noslip_iterations=10, stiffness=None, source=None,
          internal_force=None):
    """The twin of the hand file at `hand_path`, MuJoCo step `timestep` (s; by default the
    hand's control period), contacts of solref stiffness `stiffness` (default: calibrated),
    grasp feed-forward for `internal_force` (N; default the file's). `source`: the MJCF file
    the hand was imported from, whose model the twin then runs (by default the twin is
    generated from the hand file)."""
    import mujoco

    hand = load_hand(hand_path)
    if internal_force is not None:
        hand["controller"]["internal_force"] = internal_force
    period = hand["control_period"]
    timestep = period if timestep is None else timestep
    steps = round(period / timestep)
    if abs(steps * timestep - period) > 1e-12 * period:
        raise ValueError(f"timestep {timestep} s does not divide the control period {period} s")
    if stiffness is None:
        stiffness = calibrate_stiffness(hand_path, timestep, noslip_iterations, source=source)
    stiffness = np.broadcast_to(np.asarray(stiffness, float), len(hand["fingers"])).copy()
    model = mujoco.MjModel.from_xml_string(model_text(hand, source, timestep, noslip_iterations, stiffness))
    data = mujoco.MjData(model)
    poses, feed_forward = _grasp_poses(hand, model, data, penetrations(hand))
    joints = np.concatenate(finger_addresses(hand, model))
    # PD gains per joint against the joint's inertia at the initial pose (diagonal of M).
    data.qpos[joints] = poses[0]
    mujoco.mj_forward(model, data)
    inertia = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, inertia)
    gains = [(inertia[i, i] * PD_BANDWIDTH**2, 2 * PD_DAMPING_RATIO * inertia[i, i] * PD_BANDWIDTH) for i in joints]
    text = model_text(hand, source, timestep, noslip_iterations, stiffness, gains)
    model = mujoco.MjModel.from_xml_string(text)
    data = mujoco.MjData(model)
    commands = np.empty((len(poses), model.nu))
    commands[:, 0::2] = poses  # position actuators: the pose
    commands[:, 1::2] = feed_forward  # motors: the grasp forces
    initial_qpos = np.array(model.qpos0)
    initial_qpos[joints] = poses[0]
    object_address = int(model.jnt_qposadr[model.body("object").jntadr[0]])
    twin = Twin(hand, model, data, period, steps, commands, stiffness, text, initial_qpos, object_address)
    twin.reset()
    return twin


def calibrate_stiffness(hand_path, timestep, noslip_iterations, holds=3, hold_time=0.3, source=None):
    """Per fingertip, the solref stiffness (1/s^2) for which the twin's static grasp has the
    hand file's normal stiffness at that contact (MuJoCo's force per penetration scales with
    the contact's effective mass): hold the initial grasp for `hold_time`, measure each normal
    force over its penetration, rescale, `holds` times."""
    hand = load_hand(hand_path)
    target = normal_stiffness(hand)
    stiffness = np.full(len(hand["fingers"]), target / hand["object"]["mass"])
    for _ in range(holds):
        twin = build(hand_path, timestep, noslip_iterations, stiffness, source)
        for _ in range(round(hold_time / twin.period)):
            twin.run_period(0)
        forces, depths = twin.fingertip_contacts().T
        if min(depths) <= 0.0:
            raise RuntimeError("the twin lost a contact while calibrating its stiffness")
        stiffness = stiffness * target * depths / forces
    return stiffness
