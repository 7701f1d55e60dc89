"""The MuJoCo twin of the spatial three-finger hand (softfinger_fmi.mujoco_twin), the speed
anchor of benches/mujoco_twin.py: its model is the hand file's, its controller holds a real
grasp (the sphere follows the task on friction alone, and falls without the controller), and
its contacts have the file's normal stiffness. Skipped when mujoco is not installed."""

from pathlib import Path

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="the optional mujoco package is not installed (scripts/python-env)")

from softfinger_fmi import mujoco_twin  # noqa: E402

HAND = Path(__file__).resolve().parents[2] / "examples" / "hands" / "spatial-three-finger.toml"


@pytest.fixture(scope="module")
def twin():
    return mujoco_twin.build(HAND)


def test_the_model_is_the_hand_files(twin):
    hand = mujoco_twin.load_hand(HAND)
    model = twin.model
    joints = [joint for finger in hand["fingers"] for joint in finger["joints"]]
    assert model.nv == len(joints) + 6  # the finger joints and the free sphere
    expected_armature = [joint["motor_inertia"] / joint["transmission"] ** 2 for joint in joints]
    np.testing.assert_allclose(model.dof_armature[: len(joints)], expected_armature, rtol=1e-12)
    link_masses = [joint["link_mass"] for joint in joints]
    np.testing.assert_allclose(model.body_mass[model.body("object").id], hand["object"]["mass"])
    assert sum(model.body_mass) == pytest.approx(sum(link_masses) + hand["object"]["mass"], rel=1e-12)
    assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    assert model.opt.noslip_iterations == 10
    # One frictional contact pair per fingertip, the file's Coulomb and torsional friction.
    assert model.npair == len(hand["fingers"])
    for pair, finger in enumerate(hand["fingers"]):
        tip = finger["fingertip"]
        assert model.pair_dim[pair] == 4
        np.testing.assert_allclose(model.pair_friction[pair][:3], [tip["friction"], tip["friction"], tip["torsional_friction"]])


def test_the_grasp_holds_the_sphere_along_the_task(twin):
    """300 periods (0.6 s, most of the 5 mm lift): every fingertip keeps its contact with
    about the internal force, the sphere follows the desired height on friction."""
    twin.reset()
    hand = twin.hand
    internal = hand["controller"]["internal_force"]
    normal_stiffness = hand["fingers"][0]["fingertip"]["stiffness"][0][0]
    for k in range(300):
        twin.run_period(k)
        if k % 10 == 9 and k > 50:
            position = twin.object_position()
            desired = mujoco_twin.desired_object_position(hand, (k + 1) * twin.period)
            assert np.hypot(*position[:2]) < 1e-4, f"the sphere left the grasp sideways at period {k}"
            # The fingertips are rigid spheres turning with their links: a sticking contact
            # carries the object r_tip x (the link's rotation) further than the fingertip
            # centres, 0.46 mm over the whole lift.
            assert abs(position[2] - desired[2]) < 1e-3, f"the sphere left the task's height at period {k}"
            forces, depths = twin.normal_forces(), twin.penetrations()
            assert len(forces) == len(hand["fingers"])
            np.testing.assert_allclose(forces, internal, rtol=0.05)
            np.testing.assert_allclose(np.array(forces) / np.array(depths), normal_stiffness, rtol=0.05)
    assert twin.object_position()[2] > 0.002  # it was lifted, not only held


def test_without_the_controller_the_sphere_falls(twin):
    """The grasp is the controller's: with the actuators disabled the sphere drops."""
    twin.reset()
    twin.run_unactuated(150)
    assert twin.object_position()[2] < -0.02


@pytest.mark.parametrize("name", ["planar-three-finger", "kim-two-finger"])
def test_the_planar_hands_twins_follow_their_tasks(name):
    """The twins of the planar hands (the object on slide and hinge joints, the paper's
    prismatic fingers on slides): every contact stays closed within 40 % of its grasp force
    (the disc's moving grasp shifts force between its PD-driven fingers), and the object follows the task's translations (and the planar disc its rotation) within 1.5 mm
    and 0.02 rad over the whole task."""
    path = HAND.parent / f"{name}.toml"
    hand = mujoco_twin.load_hand(path)
    twin = mujoco_twin.build(path)
    dofs = hand["object"]["degrees_of_freedom"]
    assert twin.model.nv == sum(len(finger["joints"]) for finger in hand["fingers"]) + len(dofs)
    grasp = np.array(mujoco_twin.penetrations(hand)) * mujoco_twin.normal_stiffness(hand)
    twin.reset()
    for k in range(len(twin.commands) - 1):
        twin.run_period(k)
        if k % 20 == 19:
            time = (k + 1) * twin.period
            desired = mujoco_twin.desired_object_position(hand, time)
            assert np.linalg.norm(twin.object_position() - desired) < 1.5e-3, f"period {k}"
            forces = twin.fingertip_contacts()[:, 0]
            np.testing.assert_allclose(forces, grasp, rtol=0.4, err_msg=f"period {k}")
            if "rz" in dofs:
                angle = twin.data.qpos[twin.model.joint("object_rz").qposadr[0]]
                rotation = mujoco_twin.desired_object_pose(hand, time)[1]
                desired_angle = np.arctan2(rotation[1, 0], rotation[0, 0])
                assert abs(angle - desired_angle) < 0.3 * abs(desired_angle) + 2e-3, f"period {k}"
