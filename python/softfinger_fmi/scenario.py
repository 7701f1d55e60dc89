"""Scenario files (examples/scenarios/*.toml) as start values of the SoftFingerManipulation FMU,
and sweep axes (the vocabulary names of `softfinger sweep`) as FMU variables."""

import pathlib
import tomllib

GAMMA_MODES = {"none": 0, "model": 1, "planned": 2, "delayed": 3}

#: Names set per finger: `K` alone means every finger's `K[i]` (as in Parameters::set_by_name).
PER_FINGER_NAMES = ("K", "B", "d0", "m_f", "I_m", "D", "l")


def load(path):
    """The scenario file at `path` as a dictionary."""
    return tomllib.loads(pathlib.Path(path).read_text())


def finger_count(scenario):
    return len(scenario["hand"]["m_f"])


def start_values(scenario):
    """The FMU's start values (SI units, gamma_mode as its Integer code) for a scenario."""
    hand, tips = scenario["hand"], scenario["fingertips"]
    obj, controller, trajectory = scenario["object"], scenario["controller"], scenario["trajectory"]
    values = {
        "m_o": obj["m_o"],
        "r_tip": tips["r_tip"],
        "Kp": controller["Kp"],
        "Kv": controller["Kv"],
        "gamma_mode": GAMMA_MODES[controller["gamma_mode"]],
        "T_c": controller["T_c"],
        "x_travel": trajectory["x_travel"],
        "t_move": trajectory["t_move"],
        "accel_fraction": trajectory["accel_fraction"],
        "t_start": trajectory["t_start"],
        "x_start": obj["x_o"],
    }
    for i in range(finger_count(scenario)):
        stiffness = tips["K"][i]
        # Eq. (34) when the scenario gives grasp forces.
        deformation = tips["d0"][i] if "d0" in tips else tips["grasp_force"][i] / stiffness
        values.update(
            {
                f"K[{i + 1}]": stiffness,
                f"B[{i + 1}]": tips["B"][i],
                f"m_f[{i + 1}]": hand["m_f"][i],
                f"I_m[{i + 1}]": hand["I_m"][i],
                f"D[{i + 1}]": hand["D"][i],
                f"l[{i + 1}]": obj["l"][i],
                f"d0[{i + 1}]": deformation,
            }
        )
    return values


def apply_axis(values, axis, value, fingers):
    """Sets one sweep axis (e.g. `K`, `K[2]`, `gamma_mode`) in a start-value dictionary."""
    if axis in PER_FINGER_NAMES:
        for i in range(1, fingers + 1):
            values[f"{axis}[{i}]"] = value
    elif axis == "gamma_mode":
        values[axis] = int(value)
    elif axis == "r_tip" or axis in values:
        values[axis] = value
    else:
        raise ValueError(f"sweep axis `{axis}` is not a variable of the closed-loop FMU")
