"""The MuJoCo twin of a hand imported from an MJCF file (docs/import.md), e.g.
examples/hands/leap-sphere.toml from the Menagerie's LEAP hand: the source model itself, as
MuJoCo reads it, with what the grasp adds (the object, the fingertip spheres, the contact
pairs) and the controller of the spatial twin (python/softfinger_fmi/mujoco_twin.py: a PD
position actuator and a feed-forward motor per joint, gravity compensation of the links).

What is the source model's: every body, joint axis and anchor, inertial, armature, joint
limit and sensor. What the twin changes, to run the grasp the hand file describes:
- the source's own actuators are replaced by the twin's controller, whose position servos
  keep the source's gains (`_position_gains`);
- its collision geoms do not collide (contype = conaffinity = 0): the hand file's only
  contacts are the fingertips' with the object, and the twin's are the same four pairs;
- joint damping and dry friction (frictionloss) are zero: the hand file models neither;
- the option's timestep, noslip iterations and gravity are the twin's (integrator and cone
  as in the spatial twin: implicitfast, elliptic; the source's other options stay).

The fingertip spheres sit where the hand file's fingertips are: the file's fingertip point
at the initial joint positions (softfinger.hand_kinematics), fixed to the body that holds
the finger's last joint.
"""

import numpy as np

from softfinger_fmi import mujoco_twin


def _fingertip_points(hand, source):
    """Per finger: the name of the body of its last joint and the fingertip point in that
    body's frame (m), from the hand file's kinematics at its initial joint positions."""
    import mujoco
    import softfinger

    model = mujoco.MjModel.from_xml_path(str(source))
    data = mujoco.MjData(model)
    names = mujoco_twin.joint_names(hand)
    initial = np.concatenate([finger["initial_joint_positions"] for finger in hand["fingers"]])
    for name, position in zip(names, initial):
        data.qpos[model.jnt_qposadr[model.joint(name).id]] = position
    mujoco.mj_kinematics(model, data)
    world = softfinger.hand_kinematics(hand, initial)["fingertip_positions"]
    last = iter(np.cumsum([len(finger["joints"]) for finger in hand["fingers"]]) - 1)
    points = []
    for point in world:
        body = model.jnt_bodyid[model.joint(names[next(last)]).id]
        rotation = data.xmat[body].reshape(3, 3)
        points.append((model.body(body).name, rotation.T @ (point - data.xpos[body])))
    return points


def _position_gains(spec):
    """The source's own joint position servos: joint name -> (kp (N m/rad), kv (N m s/rad)).
    The twin's PD actuators keep them: they are the gains the model's authors chose for its
    motors (the spatial twin's rule, a bandwidth against the joint's inertia, gives a hand
    without armature, such as LEAP, servos too weak to hold its grasp)."""
    import mujoco

    gains = {}
    for actuator in spec.actuators:
        # A <position> servo: gain kp, bias (0, -kp, -kv).
        affine = actuator.gaintype == mujoco.mjtGain.mjGAIN_FIXED and actuator.biastype == mujoco.mjtBias.mjBIAS_AFFINE
        if affine and actuator.trntype == mujoco.mjtTrn.mjTRN_JOINT and actuator.biasprm[1] == -actuator.gainprm[0]:
            gains[actuator.target] = (float(actuator.gainprm[0]), -float(actuator.biasprm[2]))
    return gains


def mjcf(hand, source, timestep, noslip_iterations, stiffness, gains=None):
    """The MJCF text of the twin of `hand` (the hand file as a dict) imported from the MJCF
    file `source`; the other arguments as mujoco_twin.mjcf's (s, 1/s^2, N m/rad and
    N m s/rad), but a joint that has a position servo in the source keeps that servo's gains."""
    import mujoco

    spec = mujoco.MjSpec.from_file(str(source))
    spec.option.timestep = timestep
    spec.option.noslip_iterations = noslip_iterations
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.option.gravity = hand.get("gravity_acceleration", [0.0, 0.0, -9.81]) if hand.get("gravity") else [0.0, 0.0, 0.0]
    source_gains = _position_gains(spec)
    for actuator in list(spec.actuators):
        spec.delete(actuator)
    for geom in spec.geoms:
        geom.contype = geom.conaffinity = 0
    for joint in spec.joints:
        joint.damping = np.zeros_like(joint.damping)
        joint.frictionloss = 0.0
    for body in spec.bodies:
        body.gravcomp = 1.0
    object_ = hand["object"]
    body = spec.worldbody.add_body(
        name="object",
        pos=object_["position"],
        quat=mujoco_twin.quaternion(object_.get("orientation", [0, 0, 0])),
        mass=object_["mass"],
        fullinertia=np.asarray(object_["inertia"], float)[[0, 1, 2, 0, 0, 1], [0, 1, 2, 1, 2, 2]],
        explicitinertial=True,
    )
    body.add_freejoint()
    sphere = mujoco.mjtGeom.mjGEOM_SPHERE
    body.add_geom(name="object", type=sphere, size=[mujoco_twin.contact_radius(hand), 0, 0], contype=0, conaffinity=0)
    solrefs = mujoco_twin.contact_solrefs(hand, stiffness)
    for f, (finger, (link, point)) in enumerate(zip(hand["fingers"], _fingertip_points(hand, source)), start=1):
        tip = finger["fingertip"]
        link = spec.body(link)
        link.add_geom(name=f"fingertip{f}", type=sphere, size=[tip["radius"], 0, 0], pos=point, contype=0, conaffinity=0)
        link.add_site(name=f"fingertip{f}", pos=point)
        spec.add_pair(
            geomname1=f"fingertip{f}",
            geomname2="object",
            condim=4,
            friction=mujoco_twin.friction(tip),
            solref=solrefs[f - 1],
            solimp=mujoco_twin.SOLIMP,
        )
    names = mujoco_twin.joint_names(hand)
    for name, (kp, kv) in zip(names, [(0.0, 0.0)] * len(names) if gains is None else gains):
        kp, kv = source_gains.get(name, (kp, kv))
        spec.add_actuator(name=f"{name}_hold", target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT).set_to_position(kp=kp, kv=kv)
        spec.add_actuator(name=f"{name}_press", target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT).set_to_motor()
    spec.compile()
    return spec.to_xml()
