"""The MJCF and URDF importer (softfinger.import_hand, `softfinger hand import`) checked against
MuJoCo itself: for the MuJoCo Menagerie's LEAP right hand (examples/models/leap_hand) and for
small MJCF and URDF hands written here with every feature the importer reads (defaults with
childclass, every orientation form, compiler angle in degrees and radians, eulerseq, inertia
from every primitive geom with mass or density, fromto, prismatic joints, several joints in one
body, fused bodies, armature; URDF fixed joints, rpy, rotated inertial origins, continuous and
prismatic joints), the fingertip positions and the joint-space inertia of the imported hand
file (softfinger.hand_kinematics) equal MuJoCo's (its kinematics and mj_fullM, armature
included) at 100 random configurations within the joint ranges: positions to 1e-12 m, the
inertia to 1e-12 relative. The LEAP grasp's MuJoCo twin (the vendored model with the sphere
added, the speed anchor of benches/mujoco_twin.py) holds the sphere; the LEAP lift
(examples/hands/leap-sphere-lift.toml) lifts it 5 mm in a posture whose fingers stay away from
their Jacobians' singularities. Skipped when mujoco is not installed."""

import subprocess
import tomllib
from pathlib import Path

import numpy as np
import pytest

import softfinger

mujoco = pytest.importorskip("mujoco", reason="the optional mujoco package is not installed (scripts/python-env)")

from softfinger_fmi import mujoco_twin  # noqa: E402

REPOSITORY = Path(__file__).resolve().parents[2]
LEAP = REPOSITORY / "examples" / "models" / "leap_hand"
LEAP_TIPS = ["if_ds@0,-0.048,0.015", "mf_ds@0,-0.048,0.015", "rf_ds@0,-0.048,0.015", "th_ds@0,-0.06,-0.015"]
CONFIGURATIONS = 100

# Degrees, the default eulerseq, defaults with nested classes and childclass, every orientation
# form on bodies and geoms, inertia from every primitive (density from the default class, or a
# geom's own mass or density), fromto, a slide joint from a class, two joints in one body,
# a fused body without joints, a site fingertip (finger a) and a sphere geom fingertip (b).
MJCF_DEGREES = """<mujoco model="feature_hand">
  <compiler angle="degree"/>
  <option gravity="0 0 -9.81"/>
  <default>
    <joint armature="0.001" damping="0.1"/>
    <geom density="800"/>
    <default class="knuckle">
      <joint axis="0 1 0" range="-30 60"/>
      <default class="slider">
        <joint type="slide" axis="1 0 0" range="-0.01 0.02" armature="0.5"/>
      </default>
    </default>
    <default class="padded">
      <geom type="capsule" size="0.006 0.015"/>
    </default>
  </default>
  <worldbody>
    <body name="palm" pos="0 0 0.2" euler="10 -5 30">
      <geom type="box" size="0.04 0.03 0.01"/>
      <body name="a_base" pos="0.05 0.01 0" axisangle="0 0 1 90" childclass="knuckle">
        <joint name="a_abduct" axis="0 0 1" range="-20 20"/>
        <geom type="sphere" size="0.008"/>
        <body name="a_slide_body" pos="0.02 0 0" xyaxes="0 1 0 -1 0.2 0">
          <joint name="a_slide" class="slider"/>
          <geom type="cylinder" fromto="0 0 0 0.03 0.002 0" size="0.005" mass="0.01"/>
          <body name="a_proximal" pos="0.03 0 0" zaxis="0 0.3 1">
            <joint name="a_flex" pos="0 0 0.001"/>
            <joint name="a_twist" axis="1 0 0" range="-15 15"/>
            <geom class="padded" pos="0.015 0 0" euler="0 90 0"/>
            <geom type="ellipsoid" size="0.004 0.006 0.003" pos="0.02 0.002 0" quat="0.9 0.1 0.2 0.3"/>
            <body name="a_pad" pos="0.035 0 0" quat="0.9 0.1 0.2 0.3">
              <geom type="box" size="0.005 0.004 0.003" density="1200"/>
              <site name="a_tip" pos="0.004 0 0.002"/>
            </body>
          </body>
        </body>
      </body>
      <body name="b_base" pos="-0.05 0 0" euler="0 0 180">
        <joint name="b_yaw" axis="0 0 1" range="-30 30"/>
        <inertial pos="0.01 0 0" quat="0.7 0.1 0.7 0" mass="0.02" diaginertia="2e-6 3e-6 4e-6"/>
        <body name="b_middle" pos="0.03 0 0">
          <joint name="b_pitch" axis="0 1 0" range="-45 45"/>
          <inertial pos="0.015 0.001 0" mass="0.015" fullinertia="2e-6 3e-6 3.5e-6 1e-7 -2e-7 5e-8"/>
          <body name="b_distal" pos="0.03 0 0" axisangle="1 0 0 20">
            <joint name="b_slide" type="slide" axis="1 0 0" range="-0.005 0.01" armature="0.2"/>
            <geom type="capsule" fromto="0 0 0 0.02 0 0" size="0.005"/>
            <geom name="b_tip" type="sphere" size="0.009" pos="0.03 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="a_flex"/>
  </actuator>
</mujoco>
"""

# Radians, an extrinsic eulerseq, inertiafromgeom="true" (the geoms override the inertial), a
# childclass on the palm that the fingers inherit, unlimited hinges, fingertips as body origins
# with offsets, a joint anchor off the body's origin.
MJCF_RADIANS = """<mujoco model="radian_hand">
  <compiler angle="radian" eulerseq="ZYX" inertiafromgeom="true"/>
  <default>
    <default class="finger">
      <joint axis="0 0 1" armature="0.002"/>
      <geom type="capsule" size="0.007" density="1100"/>
    </default>
  </default>
  <worldbody>
    <body name="palm" pos="0.01 -0.02 0.15" euler="0.3 0.2 -0.1" childclass="finger">
      <body name="left" pos="0 0.05 0" euler="1.2 -0.4 0.7">
        <joint name="left_yaw"/>
        <inertial pos="0 0 0" mass="5" diaginertia="1 1 1"/>
        <geom fromto="0 0 0 0.04 0 0"/>
        <body name="left_outer" pos="0.04 0 0" zaxis="0 -1 0.2">
          <joint name="left_pitch" axis="1 0 0"/>
          <joint name="left_roll" axis="0 1 0" pos="0 0.01 0"/>
          <geom fromto="0 0 0 0 0.035 0.01"/>
        </body>
      </body>
      <body name="right" pos="0 -0.05 0" quat="0 0 0.6 0.8">
        <joint name="right_yaw"/>
        <geom fromto="0 0 0 0.04 0 0"/>
        <body name="right_outer" pos="0.04 0 0" euler="0.5 0 0">
          <joint name="right_pitch" axis="0 1 0"/>
          <geom fromto="0 0 0 0.035 0 0.01"/>
          <body name="right_tip" pos="0.035 0 0.01">
            <joint name="right_flex" axis="0 1 0"/>
            <geom type="sphere" size="0.008" pos="0.01 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""
RADIAN_TIPS = ["left_outer@0,0.04,0.012", "right_tip@0.015,0,0"]

# URDF: fixed joints (a fused link with its own inertia, and a tip link), rpy origins,
# inertia tensors in rotated inertial origins, revolute, continuous and prismatic joints.
# MuJoCo keeps the fixed links as bodies (fusestatic="false"), so that the tip link's frame
# can be read.
URDF = """<robot name="urdf_hand">
  <mujoco><compiler discardvisual="false" fusestatic="false"/></mujoco>
  <link name="palm"/>
  <link name="a1">
    <inertial><origin xyz="0.01 0.002 0" rpy="0.1 0.2 0.3"/><mass value="0.03"/>
      <inertia ixx="3e-6" ixy="1e-7" ixz="0" iyy="4e-6" iyz="-2e-7" izz="5e-6"/></inertial>
  </link>
  <link name="a_bracket">
    <inertial><origin xyz="0.005 0 0.001" rpy="0 0.4 0"/><mass value="0.01"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1.5e-6" iyz="0" izz="2e-6"/></inertial>
  </link>
  <link name="a2">
    <inertial><origin xyz="0.015 0 0"/><mass value="0.02"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="3e-6" iyz="0" izz="3e-6"/></inertial>
  </link>
  <link name="a3">
    <inertial><origin xyz="0.01 0 0.002" rpy="-0.3 0 0.5"/><mass value="0.015"/>
      <inertia ixx="1e-6" ixy="0" ixz="1e-8" iyy="2e-6" iyz="0" izz="2.5e-6"/></inertial>
  </link>
  <link name="b1">
    <inertial><origin xyz="0.02 0 0"/><mass value="0.03"/>
      <inertia ixx="2e-6" ixy="0" ixz="0" iyy="4e-6" iyz="0" izz="4e-6"/></inertial>
  </link>
  <link name="b2">
    <inertial><origin xyz="0.015 0 0"/><mass value="0.02"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="3e-6" iyz="0" izz="3e-6"/></inertial>
  </link>
  <link name="b3">
    <inertial><origin xyz="0.008 0 0"/><mass value="0.01"/>
      <inertia ixx="5e-7" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <link name="b_tip">
    <inertial><origin xyz="0 0 0"/><mass value="0.005"/>
      <inertia ixx="2e-7" ixy="0" ixz="0" iyy="2e-7" iyz="0" izz="2e-7"/></inertial>
  </link>
  <joint name="a_base" type="revolute">
    <parent link="palm"/><child link="a1"/><origin xyz="0.05 0.01 0.1" rpy="0.2 -0.1 0.4"/>
    <axis xyz="0 0 1"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="a_fix" type="fixed">
    <parent link="a1"/><child link="a_bracket"/><origin xyz="0.02 0 0" rpy="0 0 0.3"/>
  </joint>
  <joint name="a_extend" type="prismatic">
    <parent link="a_bracket"/><child link="a2"/><origin xyz="0.01 0 0"/>
    <axis xyz="1 0.1 0"/><limit lower="-0.01" upper="0.02" effort="1" velocity="1"/>
  </joint>
  <joint name="a_spin" type="continuous">
    <parent link="a2"/><child link="a3"/><origin xyz="0.03 0 0" rpy="0.5 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="b_base" type="revolute">
    <parent link="palm"/><child link="b1"/><origin xyz="-0.05 0 0.1" rpy="0 0 3.0"/>
    <axis xyz="0 0 1"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="b_bend" type="revolute">
    <parent link="b1"/><child link="b2"/><origin xyz="0.04 0 0" rpy="0 0.2 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.8" upper="0.8" effort="1" velocity="1"/>
  </joint>
  <joint name="b_roll" type="revolute">
    <parent link="b2"/><child link="b3"/><origin xyz="0.03 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-0.8" upper="0.8" effort="1" velocity="1"/>
  </joint>
  <joint name="b_tip_fix" type="fixed">
    <parent link="b3"/><child link="b_tip"/><origin xyz="0.015 0.01 0.005"/>
  </joint>
</robot>
"""
URDF_TIPS = ["a3@0.025,0,0", "b_tip"]


# The feature hands' grasp is beside the point: without gravity and internal forces the tips
# start undeformed where the joint positions put them (the default object sits between them).
KINEMATICS_ONLY = {
    "gravity": False,
    "controller": {"position_gain": [100.0] * 6, "velocity_gain": [20.0] * 6, "gamma_mode": "model", "internal_force": 0.0},
}


def parse_tip(text):
    """(name, offset) of a fingertip argument NAME[@X,Y,Z]."""
    name, _, offset = text.partition("@")
    return name, np.array([float(v) for v in offset.split(",")]) if offset else np.zeros(3)


def mujoco_tip(model, data, tip):
    """A fingertip's world position in MuJoCo: a body's frame plus the offset, a site or a geom."""
    name, offset = parse_tip(tip)
    for kind, position, rotation in (("body", data.xpos, data.xmat), ("site", data.site_xpos, data.site_xmat), ("geom", data.geom_xpos, data.geom_xmat)):
        try:
            index = getattr(model, kind)(name).id
        except KeyError:
            continue
        return position[index] + rotation[index].reshape(3, 3) @ offset
    raise KeyError(name)


def compare_with_mujoco(model, hand_text, tips, seed):
    """Max fingertip distance (m) and relative mass-matrix difference over random
    configurations within the joint ranges (unlimited hinges: [-pi, pi])."""
    data = mujoco.MjData(model)
    names = softfinger.hand_kinematics(hand_text, [0.0] * model.nq)["joint_names"]
    assert sorted(names) == sorted(model.joint(j).name for j in range(model.njnt))
    joints = [model.joint(name) for name in names]
    addresses = [int(joint.qposadr[0]) for joint in joints]
    dofs = [int(joint.dofadr[0]) for joint in joints]
    low = np.array([joint.range[0] if model.jnt_limited[joint.id] else -np.pi for joint in joints])
    high = np.array([joint.range[1] if model.jnt_limited[joint.id] else np.pi for joint in joints])
    generator = np.random.default_rng(seed)
    worst_position, worst_inertia = 0.0, 0.0
    for _ in range(CONFIGURATIONS):
        q = generator.uniform(low, high)
        data.qpos[:] = 0.0
        data.qpos[addresses] = q
        mujoco.mj_forward(model, data)
        reference = np.zeros((model.nv, model.nv))
        mujoco.mj_fullM(model, data, reference)
        reference = reference[np.ix_(dofs, dofs)]
        ours = softfinger.hand_kinematics(hand_text, q)
        for tip, position in zip(tips, ours["fingertip_positions"]):
            worst_position = max(worst_position, np.linalg.norm(position - mujoco_tip(model, data, tip)))
        worst_inertia = max(worst_inertia, np.abs(ours["mass_matrix"] - reference).max() / np.abs(reference).max())
    return worst_position, worst_inertia


def leap_hand_text():
    settings = (LEAP / "leap-sphere-settings.toml").read_text()
    return softfinger.import_hand(LEAP / "right_hand.xml", LEAP_TIPS, settings)


def test_the_leap_hand_matches_mujoco():
    text = leap_hand_text()
    hand = tomllib.loads(text)
    assert [len(finger["joints"]) for finger in hand["fingers"]] == [4, 4, 4, 4]
    model = mujoco.MjModel.from_xml_path(str(LEAP / "right_hand.xml"))
    position, inertia = compare_with_mujoco(model, text, LEAP_TIPS, seed=26)
    assert position <= 1e-12, f"fingertips differ by {position:.3e} m"
    assert inertia <= 1e-12, f"the joint-space inertia differs by {inertia:.3e} relative"


@pytest.mark.parametrize(
    "name, text, tips, suffix",
    [
        ("mjcf-degrees", MJCF_DEGREES, ["a_tip", "b_tip"], ".xml"),
        ("mjcf-radians", MJCF_RADIANS, RADIAN_TIPS, ".xml"),
        ("urdf", URDF, URDF_TIPS, ".urdf"),
    ],
)
def test_the_feature_hands_match_mujoco(tmp_path, name, text, tips, suffix):
    path = tmp_path / f"{name}{suffix}"
    path.write_text(text)
    hand_text = softfinger.import_hand(path, tips, KINEMATICS_ONLY)
    model = mujoco.MjModel.from_xml_path(str(path))
    position, inertia = compare_with_mujoco(model, hand_text, tips, seed=len(name))
    assert position <= 1e-12, f"{name}: fingertips differ by {position:.3e} m"
    assert inertia <= 1e-12, f"{name}: the joint-space inertia differs by {inertia:.3e} relative"


def test_the_imported_file_runs_and_the_cli_writes_the_same_text(tmp_path):
    out = tmp_path / "leap.toml"
    arguments = ["cargo", "run", "--quiet", "--release", "--bin", "softfinger", "--", "hand", "import", "examples/models/leap_hand/right_hand.xml"]
    for tip in LEAP_TIPS:
        arguments += ["--fingertip", tip]
    arguments += ["--settings", "examples/models/leap_hand/leap-sphere-settings.toml", "--out", str(out)]
    subprocess.run(arguments, cwd=REPOSITORY, check=True, stdout=subprocess.DEVNULL)
    # The Python import names the file as given; the CLI's relative path equals it from here.
    python_text = softfinger.import_hand(Path("examples/models/leap_hand/right_hand.xml"), LEAP_TIPS, (LEAP / "leap-sphere-settings.toml").read_text())
    assert out.read_text() == python_text


def test_a_refusal_names_the_element_and_its_line(tmp_path):
    path = tmp_path / "tendon.xml"
    path.write_text(MJCF_RADIANS.replace("</worldbody>", "</worldbody>\n  <tendon><fixed name=\"t\"><joint joint=\"left_yaw\" coef=\"1\"/></fixed></tendon>"))
    line = path.read_text().splitlines().index("  <tendon><fixed name=\"t\"><joint joint=\"left_yaw\" coef=\"1\"/></fixed></tendon>") + 1
    with pytest.raises(softfinger.ModelImportError, match=f"tendon.xml:{line}: <fixed name=\"t\">: tendons couple joints"):
        softfinger.import_hand(path, RADIAN_TIPS)


@pytest.fixture(scope="module")
def leap_fmus(fmu_directory):
    """The units of examples/hands/leap-sphere.toml and leap-sphere-lift.toml, written by
    `fmu-build --hand`."""
    for hand in ("leap-sphere", "leap-sphere-lift"):
        subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "fmu-build", "--", "--hand", f"examples/hands/{hand}.toml"], cwd=REPOSITORY, check=True, stdout=subprocess.DEVNULL)
    return fmu_directory


@pytest.mark.parametrize("hand", ["LeapSphere", "LeapSphereLift"])
@pytest.mark.parametrize("kind", ["Hand", "Controller", "Task", "Manipulation"])
def test_the_leap_units_validate(leap_fmus, hand, kind):
    from fmpy.validation import validate_fmu

    for directory in (leap_fmus, leap_fmus / "fmi3"):
        assert validate_fmu(str(directory / f"{hand}{kind}.fmu")) == [], f"{directory.name}/{hand}{kind}"


def test_the_leap_closed_loop_unit_holds_the_sphere(leap_fmus):
    import fmpy

    result = fmpy.simulate_fmu(str(leap_fmus / "LeapSphereManipulation.fmu"), stop_time=0.2, output_interval=0.002)
    for axis in "xyz":
        assert np.abs(result[f"object.{axis}"] - result[f"desired.{axis}"]).max() < 1e-8
    margins = [name for name in result.dtype.names if name.endswith(".friction_margin")]
    assert len(margins) == 4 and min(result[name].min() for name in margins) > 0.85


def test_the_leap_lift_unit_lifts_the_sphere(leap_fmus):
    import fmpy

    result = fmpy.simulate_fmu(str(leap_fmus / "LeapSphereLiftManipulation.fmu"), output_interval=0.002)
    assert result["object.z"][-1] - result["object.z"][0] == pytest.approx(0.005, abs=1e-6)
    for axis in "xyz":
        assert np.abs(result[f"object.{axis}"] - result[f"desired.{axis}"]).max() < 1e-6
    margins = [name for name in result.dtype.names if name.endswith(".friction_margin")]
    assert len(margins) == 4 and min(result[name].min() for name in margins) > 0.8


@pytest.fixture(scope="module")
def leap_twin():
    """The MuJoCo twin of the LEAP grasp: the vendored Menagerie model itself with the sphere,
    the fingertip spheres and the twin's controller added (softfinger_fmi.mujoco_twin_imported)."""
    return mujoco_twin.build(REPOSITORY / "examples" / "hands" / "leap-sphere.toml", source=LEAP / "right_hand.xml")


def test_the_leap_twin_is_the_menagerie_model_with_the_grasp_added(leap_twin):
    source = mujoco.MjModel.from_xml_path(str(LEAP / "right_hand.xml"))
    model = leap_twin.model
    # The hand's bodies, joints and inertials as MuJoCo reads them from the vendored file,
    # then the sphere (one body, a free joint).
    assert model.nbody == source.nbody + 1 and model.njnt == source.njnt + 1
    np.testing.assert_array_equal(model.body_mass[: source.nbody], source.body_mass)
    np.testing.assert_array_equal(model.body_inertia[: source.nbody], source.body_inertia)
    np.testing.assert_array_equal(model.jnt_axis[: source.njnt], source.jnt_axis)
    np.testing.assert_array_equal(model.jnt_pos[: source.njnt], source.jnt_pos)
    # The twin's fingertip spheres sit where the hand file's fingertips are.
    hand = leap_twin.hand
    q = np.concatenate([finger["initial_joint_positions"] for finger in hand["fingers"]])
    expected = softfinger.hand_kinematics(hand, q)["fingertip_positions"]
    data = mujoco.MjData(model)
    data.qpos[: len(q)] = q
    mujoco.mj_kinematics(model, data)
    sites = [data.site(f"fingertip{f}").xpos for f in range(1, 5)]
    np.testing.assert_allclose(sites, expected, atol=1e-12)
    # Four fingertip contact pairs and nothing else that collides.
    assert model.npair == 4 and not model.geom_contype.any() and not model.geom_conaffinity.any()


def test_the_leap_twin_holds_the_sphere(leap_twin):
    """The whole 1 s task: the four contacts stay closed, after a settling of 0.1 s within
    10 % of the 2 N internal force, and the sphere stays within 1.5 mm of its place on
    friction alone."""
    leap_twin.reset()
    start = leap_twin.object_position()
    for k in range(len(leap_twin.commands) - 1):
        leap_twin.run_period(k)
        forces, depths = leap_twin.fingertip_contacts().T
        assert (depths > 0).all(), f"a fingertip let go at period {k}"
        assert np.linalg.norm(leap_twin.object_position() - start) < 1.5e-3, f"the sphere left the grasp at period {k}"
        if k >= 50:
            np.testing.assert_allclose(forces, 2.0, rtol=0.1, err_msg=f"period {k}")


def test_without_its_controller_the_leap_twin_drops_the_sphere(leap_twin):
    leap_twin.reset()
    leap_twin.run_unactuated(150)
    assert leap_twin.object_position()[2] < leap_twin.hand["object"]["position"][2] - 0.02


def test_the_leap_lift_is_the_leap_hand_and_sphere_in_another_posture():
    """examples/hands/leap-sphere-lift.toml is what the importer makes of its settings, and it
    has leap-sphere.toml's fingers, fingertips, sphere and controller: only the posture (and
    with it the contacts), the task and the integrator's tolerance differ."""
    shipped = (REPOSITORY / "examples" / "hands" / "leap-sphere-lift.toml").read_text()
    settings = (LEAP / "leap-sphere-lift-settings.toml").read_text()
    assert softfinger.import_hand(Path("examples/models/leap_hand/right_hand.xml"), LEAP_TIPS, settings) == shipped
    lift, hold = tomllib.loads(shipped), tomllib.loads((REPOSITORY / "examples" / "hands" / "leap-sphere.toml").read_text())
    for hand in (lift, hold):
        for finger in hand["fingers"]:
            for key in ("initial_joint_positions", "contact"):
                finger.pop(key)
            finger["fingertip"].pop("axis")  # the pressing axis: the contact's inward normal
        for key in ("name", "description", "task"):
            hand.pop(key)
    assert lift.pop("integrator_tolerance") == 1e-7
    assert lift == hold


def test_the_leap_hand_lifts_the_sphere_5_mm():
    """The lift task in the file's gamma mode (model): 5 mm up in 0.6 s, tracked to 1e-6 m,
    every fingertip away from slipping."""
    result = softfinger.hand(REPOSITORY / "examples" / "hands" / "leap-sphere-lift.toml")
    assert result.diverged_at is None
    assert result["z"][-1] - result["z"][0] == pytest.approx(0.005, abs=1e-6)
    assert max(np.abs(result[f"e_{axis}"]).max() for axis in "xyz") < 1e-6
    assert min(result[f"friction_margin[{f}]"].min() for f in range(1, 5)) > 0.8
    assert not any(result[f"slip_risk[{f}]"].any() for f in range(1, 5))


def smallest_singular_values(hand, result):
    """Per sample of a run and per finger, the smallest singular value of the finger's 4 x 4
    Jacobian G: the fingertip centre's velocity (m per rad) and the rotation about its
    pressing axis (rad per rad), from MuJoCo's Jacobians of the vendored model at the run's
    joint positions."""
    model = mujoco.MjModel.from_xml_path(str(LEAP / "right_hand.xml"))
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    at_zero = data.xmat.copy()
    tips = [(model.body(tip.split("@")[0]).id, np.array([float(x) for x in tip.split("@")[1].split(",")])) for tip in LEAP_TIPS]
    # The hand file's pressing axis is given in its base frame at zero joint positions.
    axes = []
    for finger, (body, _) in zip(hand["fingers"], tips):
        base = np.zeros(9)
        mujoco.mju_quat2Mat(base, mujoco_twin.quaternion(finger["base_orientation"]))
        axes.append(at_zero[body].reshape(3, 3).T @ base.reshape(3, 3) @ np.asarray(finger["fingertip"]["axis"]))
    joints = [f"finger[{f}].joint[{j}].phi" for f in range(1, 5) for j in range(1, 5)]
    values = np.zeros((len(result), 4))
    translation, rotation = np.zeros((3, model.nv)), np.zeros((3, model.nv))
    for k in range(len(result)):
        data.qpos[:16] = [result[name][k] for name in joints]
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
        for f, ((body, offset), axis) in enumerate(zip(tips, axes)):
            frame = data.xmat[body].reshape(3, 3)
            mujoco.mj_jac(model, data, translation, rotation, data.xpos[body] + frame @ offset, body)
            jacobian = np.vstack([translation[:, 4 * f : 4 * f + 4], (frame @ axis) @ rotation[:, 4 * f : 4 * f + 4]])
            values[k, f] = np.linalg.svd(jacobian, compute_uv=False)[-1]
    return values


def test_the_lift_posture_keeps_every_finger_away_from_its_singularity():
    """Along the shipped lift every finger's G keeps its smallest singular value above 5e-3;
    the hold's posture, given the same lift, takes the thumb's below 2e-3 and diverges."""
    lift = tomllib.loads((REPOSITORY / "examples" / "hands" / "leap-sphere-lift.toml").read_text())
    values = smallest_singular_values(lift, softfinger.hand(lift))
    assert values.min() > 5e-3, f"smallest singular values per finger {values.min(axis=0)}"
    hold = tomllib.loads((REPOSITORY / "examples" / "hands" / "leap-sphere.toml").read_text())
    hold["task"] = lift["task"]
    result = softfinger.hand(hold)
    assert result.diverged_at is not None
    assert smallest_singular_values(hold, result)[:, 3].min() < 2e-3


def test_the_lift_posture_is_what_the_search_finds():
    """leap-sphere-lift-settings.toml's joint positions are softfinger_fmi.mujoco_twin_posture's
    search from the hold's settings, rounded to 1 mrad."""
    from softfinger_fmi import mujoco_twin_posture

    hold = tomllib.loads((LEAP / "leap-sphere-settings.toml").read_text())
    lift = tomllib.loads((LEAP / "leap-sphere-lift-settings.toml").read_text())
    positions, values = mujoco_twin_posture.search(LEAP / "right_hand.xml", hold, LEAP_TIPS)
    assert {name: round(value, 3) for name, value in positions.items()} == lift["initial_joint_positions"]
    assert min(values.values()) > 7e-3


def test_the_leap_twin_lifts_the_sphere_too():
    """The lift's twin (the same controller along the lift's inverse kinematics) ends within
    1.5 mm of the lifted place, every contact closed."""
    twin = mujoco_twin.build(REPOSITORY / "examples" / "hands" / "leap-sphere-lift.toml", source=LEAP / "right_hand.xml")
    for k in range(len(twin.commands) - 1):
        twin.run_period(k)
    assert (twin.fingertip_contacts()[:, 1] > 0).all()
    desired = mujoco_twin.desired_object_position(twin.hand, twin.hand["task"]["duration"])
    assert np.linalg.norm(twin.object_position() - desired) < 1.5e-3
    assert twin.object_position()[2] - twin.hand["object"]["position"][2] > 4e-3
