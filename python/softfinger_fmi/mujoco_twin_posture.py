"""A grasp posture for a lift, searched on the MuJoCo model a hand is imported from: how the
joint positions of examples/models/leap_hand/leap-sphere-lift-settings.toml were found
(docs/import.md, "A lift").

A four-joint finger's Jacobian G (the fingertip centre's velocity and the rotation about its
pressing axis, 4 x 4) loses rank where the finger stretches or its joint axes line up; the
closed loop's G^+ then amplifies every deformation rate and the loop diverges. The search
keeps each finger's posture on the sphere and near the settings' contact, and picks, finger by
finger, the posture whose smallest singular value of G stays largest along the lift:

- a candidate is the settings' joint positions plus a uniform perturbation in [-spread,
  spread] rad, moved back onto the sphere (the tip centre at the object's radius plus the tip
  radius from its centre) by least-norm Gauss-Newton steps;
- it is dropped if its contact normal turns more than `normal_limit` degrees from the
  settings' or a joint leaves its range along the lift;
- the lift follows the object's translation kinematically: G dq = [v ds; 0], the pressing
  axis (the inward normal at the candidate) fixed in the last link.

Run: PYTHONPATH=python .venv/bin/python -m softfinger_fmi.mujoco_twin_posture MODEL SETTINGS
--fingertip BODY@X,Y,Z ... (prints the [initial_joint_positions] table). Needs `mujoco`.
"""

import argparse
import tomllib

import numpy as np


class Finger:
    """One finger of the source model: its joints (the chain to the fingertip's body) and its
    fingertip point, BODY@X,Y,Z (the body's frame origin plus an offset in it, m)."""

    def __init__(self, model, data, fingertip):
        body, _, offset = fingertip.partition("@")
        self.model, self.data = model, data
        self.body = model.body(body).id
        self.offset = np.array([float(value) for value in offset.split(",")]) if offset else np.zeros(3)
        self.joints = []
        link = self.body
        while link > 0:
            start = model.body_jntadr[link]
            self.joints[:0] = range(start, start + model.body_jntnum[link])
            link = model.body_parentid[link]
        self.names = [model.joint(joint).name for joint in self.joints]
        self.dofs = [int(model.jnt_dofadr[joint]) for joint in self.joints]
        self.qpos = [int(model.jnt_qposadr[joint]) for joint in self.joints]

    def place(self, positions):
        """Sets the finger's joint positions (rad) and updates the frames."""
        import mujoco

        self.data.qpos[self.qpos] = positions
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_comPos(self.model, self.data)

    def fingertip(self):
        """The fingertip point (world, m) at the placed positions."""
        return self.data.xpos[self.body] + self.data.xmat[self.body].reshape(3, 3) @ self.offset

    def jacobians(self):
        """Translation and rotation Jacobians of the fingertip point over the finger's joints."""
        import mujoco

        translation, rotation = np.zeros((3, self.model.nv)), np.zeros((3, self.model.nv))
        mujoco.mj_jac(self.model, self.data, translation, rotation, self.fingertip(), self.body)
        return translation[:, self.dofs], rotation[:, self.dofs]


def onto_sphere(finger, positions, centre, distance, iterations=30):
    """Joint positions near `positions` whose fingertip lies `distance` (m) from `centre`, or
    None if Gauss-Newton does not get there to 1e-12 m."""
    positions = np.array(positions, float)
    for _ in range(iterations):
        finger.place(positions)
        arm = finger.fingertip() - centre
        residual = np.linalg.norm(arm) - distance
        if abs(residual) < 1e-12:
            return positions
        gradient = arm / np.linalg.norm(arm) @ finger.jacobians()[0]
        positions -= residual * gradient / (gradient @ gradient)
    return None


def smallest_singular_value_along(finger, positions, centre, direction, travel, steps):
    """The smallest singular value of G along a kinematic translation of the object by
    `travel` (m) along `direction`, or -1 if a joint leaves its range."""
    finger.place(positions)
    inward = centre - finger.fingertip()
    axis = finger.data.xmat[finger.body].reshape(3, 3).T @ (inward / np.linalg.norm(inward))
    low, high = finger.model.jnt_range[finger.joints].T
    positions, worst = np.array(positions, float), np.inf
    for step in range(steps + 1):
        translation, rotation = finger.jacobians()
        jacobian = np.vstack([translation, (finger.data.xmat[finger.body].reshape(3, 3) @ axis) @ rotation])
        worst = min(worst, np.linalg.svd(jacobian, compute_uv=False)[-1])
        if step < steps:
            positions += np.linalg.solve(jacobian, np.r_[direction * travel / steps, 0.0])
            finger.place(positions)
        if (positions < low).any() or (positions > high).any():
            return -1.0
    return worst


def search(model_path, settings, fingertips, direction=(0, 0, 1), travel=0.006, steps=30, trials=600, spread=0.5, normal_limit=15.0, seed=2):
    """Joint positions by name (rad) for every finger of the source model at `model_path`,
    starting from the settings' (a dict of the importer's settings: [object] position and
    radius, [fingertip] radius, [initial_joint_positions]), searched for a lift of `travel` (m)
    along `direction` in `steps` steps: `trials` candidates a finger. Returns the positions and,
    per fingertip, the smallest singular value of its G along the lift."""
    import mujoco

    model = mujoco.MjModel.from_xml_path(str(model_path))
    data = mujoco.MjData(model)
    centre = np.asarray(settings["object"]["position"], float)
    distance = settings["object"]["radius"] + settings["fingertip"]["radius"]
    direction = np.asarray(direction, float) / np.linalg.norm(direction)
    initial = settings["initial_joint_positions"]
    random = np.random.default_rng(seed)
    chosen, values = dict(initial), {}
    for fingertip in fingertips:
        finger = Finger(model, data, fingertip)
        start = np.array([initial[name] for name in finger.names], float)
        finger.place(start)
        normal = finger.fingertip() - centre
        normal /= np.linalg.norm(normal)
        best_value, best = smallest_singular_value_along(finger, start, centre, direction, travel, steps), start
        for _ in range(trials):
            candidate = onto_sphere(finger, start + random.uniform(-spread, spread, len(start)), centre, distance)
            if candidate is None:
                continue
            finger.place(candidate)
            outward = finger.fingertip() - centre
            if np.degrees(np.arccos(np.clip(outward @ normal / np.linalg.norm(outward), -1.0, 1.0))) > normal_limit:
                continue
            value = smallest_singular_value_along(finger, candidate, centre, direction, travel, steps)
            if value > best_value:
                best_value, best = value, candidate
        chosen.update(zip(finger.names, best.tolist()))
        values[fingertip] = best_value
    return chosen, values


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model", help="the MJCF the hand is imported from")
    parser.add_argument("settings", help="the importer's settings (TOML)")
    parser.add_argument("--fingertip", action="append", required=True, help="BODY@X,Y,Z, once per finger")
    arguments = parser.parse_args()
    with open(arguments.settings, "rb") as handle:
        settings = tomllib.load(handle)
    positions, values = search(arguments.model, settings, arguments.fingertip)
    for fingertip, value in values.items():
        print(f"# {fingertip}: smallest singular value of G along the lift {value:.2e}")
    print("[initial_joint_positions]")
    for name, value in positions.items():
        print(f"{name} = {round(value, 3)!r}")


if __name__ == "__main__":
    main()
