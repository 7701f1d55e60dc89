"""Runs the paper's cases through the closed-loop FMU in fmpy and compares them with the core.

For every scenario file, the SoftFingerManipulation FMU is simulated with the scenario's
parameters as start values; its object position and deformations are plotted against the
physics core's run (the CSV that `softfinger paper` wrote) and the largest difference is
tabulated in OUT/summary.md.

    python -m softfinger_fmi.paper --fmu target/fmu/SoftFingerManipulation.fmu \
        --scenarios examples/scenarios --reference target/paper --out target/paper/fmu
"""

import argparse
import csv
import pathlib
import sys

import fmpy
import matplotlib

import softfinger

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

#: The paper's cases, as the core lists them (scenario file stems).
CASES = softfinger.PAPER_CASES


def read_reference(path):
    """The core's run: column name -> list of floats."""
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    return {name: [float(row[name]) for row in rows] for name in rows[0]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", required=True, type=pathlib.Path)
    parser.add_argument("--scenarios", required=True, type=pathlib.Path)
    parser.add_argument("--reference", required=True, type=pathlib.Path)
    parser.add_argument("--out", required=True, type=pathlib.Path)
    arguments = parser.parse_args()
    if not arguments.fmu.is_file():
        sys.exit(f"error: no FMU at {arguments.fmu}: run `cargo run --release -p fmu-build` first")
    arguments.out.mkdir(parents=True, exist_ok=True)

    rows = []
    for case in CASES:
        scenario_path = arguments.scenarios / f"{case}.toml"
        reference_path = arguments.reference / f"{case}.csv"
        for path in (scenario_path, reference_path):
            if not path.is_file():
                sys.exit(f"error: {path} is missing")
        scenario = softfinger.scenario(scenario_path)
        period = scenario["parameters"]["T_c"]
        result = fmpy.simulate_fmu(
            str(arguments.fmu),
            start_values=scenario["parameters"],
            stop_time=scenario["t_stop"],
            step_size=period,
            output_interval=period,
            output=["x_o", "x_d", "d[1]", "d[2]", "e_o"],
        )
        reference = read_reference(reference_path)
        count = min(len(result), len(reference["time"]))
        difference = max(abs(result["x_o"][k] - reference["x_o"][k]) for k in range(count))
        max_error = max(abs(value) for value in result["e_o"])
        rows.append((case, scenario["gamma_mode"], max_error, difference))

        figure, (trajectory_axes, deformation_axes) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
        trajectory_axes.plot(result["time"], result["x_d"], "k--", label="desired x_d (FMU)")
        trajectory_axes.plot(result["time"], result["x_o"], label="x_o through the FMU")
        trajectory_axes.plot(reference["time"], reference["x_o"], ":", label="x_o, physics core")
        trajectory_axes.set_ylabel("x (m)")
        trajectory_axes.legend()
        trajectory_axes.set_title(f"{case}: {scenario['description']}", fontsize=9)
        for i in (1, 2):
            deformation_axes.plot(
                result["time"], [1e3 * d for d in result[f"d[{i}]"]], label=f"d[{i}] through the FMU"
            )
        deformation_axes.set_ylabel("d (mm)")
        deformation_axes.set_xlabel("t (s)")
        deformation_axes.legend()
        figure.tight_layout()
        figure_path = arguments.out / f"{case}-fmu.png"
        figure.savefig(figure_path, dpi=110)
        plt.close(figure)
        print(figure_path)

    summary = arguments.out / "summary.md"
    lines = [
        "| case | gamma_mode | max abs(e_o) through the FMU (m) | max abs(x_o FMU - core) (m) |",
        "|---|---|---|---|",
    ]
    lines += [f"| {c} | {m} | {e:.3e} | {d:.1e} |" for c, m, e, d in rows]
    summary.write_text("\n".join(lines) + "\n")
    print(summary)


if __name__ == "__main__":
    main()
