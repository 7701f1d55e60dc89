"""View fmpy results (or any run) in 3D: a thin front end of `softfinger view`.

fmpy's result CSV (``fmpy.util.write_csv``) uses the units' variable names, which are the names
the viewer reads: ``time, x_o, x_d, x_f[i], d[i], f_c[i], contact[i]`` for
``SoftFingerManipulation`` (with ``--scenario`` or the paper's ``--hand
examples/hands/kim-two-finger.toml`` for the geometry), ``finger[i].joint[j].phi,
object.position[k], object.orientation[k], finger[i].deformation[k],
finger[i].contact_force[k], finger[i].contact`` (and ``desired.<dof>`` when recorded) for a
``<Hand>Hand`` unit, with the hand file it was built from::

    python -m softfinger_fmi.view result.csv --hand examples/hands/planar-three-finger.toml --out view

The command-line program is found as $SOFTFINGER, else target/release/softfinger of this
repository, else ``softfinger`` on the PATH.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[2]


def softfinger_program() -> str:
    """Path of the `softfinger` command-line program."""
    configured = os.environ.get("SOFTFINGER")
    if configured:
        return configured
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPOSITORY / "target"))
    built = target / "release" / "softfinger"
    if built.is_file():
        return str(built)
    found = shutil.which("softfinger")
    if found is None:
        raise FileNotFoundError("no softfinger program: build it (cargo build --release --bin softfinger) or set $SOFTFINGER")
    return found


def view(
    runs: list[str | os.PathLike],
    out: str | os.PathLike | None = None,
    gif: str | os.PathLike | None = None,
    hand: str | os.PathLike | None = None,
    scenario: str | os.PathLike | None = None,
    exaggeration: float | None = None,
) -> str:
    """Writes ``out/view.html`` and/or the GIF ``gif`` of one or two runs (CSV results or
    scenario/hand files); returns what the program printed. Raises ``RuntimeError`` with the
    program's message when it fails."""
    arguments = [softfinger_program(), "view", *map(str, runs)]
    for flag, value in (("--out", out), ("--gif", gif), ("--hand", hand), ("--scenario", scenario), ("--exaggeration", exaggeration)):
        if value is not None:
            arguments += [flag, str(value)]
    completed = subprocess.run(arguments, capture_output=True, text=True)
    if completed.returncode != 0:
        raise RuntimeError(completed.stderr.strip() or f"softfinger view exited with {completed.returncode}")
    return completed.stdout


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m softfinger_fmi.view", description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", help="one or two result CSVs (or scenario/hand files)")
    parser.add_argument("--out", help="directory for view.html")
    parser.add_argument("--gif", help="GIF file to render")
    geometry = parser.add_mutually_exclusive_group()
    geometry.add_argument("--hand", help="the hand file the FMU was built from")
    geometry.add_argument("--scenario", help="the scenario file of a planar run")
    parser.add_argument("--exaggeration", type=float, help="factor the fingertip deformations are drawn with")
    options = parser.parse_args(argv)
    if options.out is None and options.gif is None:
        options.out = "view"
    try:
        print(view(options.runs, options.out, options.gif, options.hand, options.scenario, options.exaggeration), end="")
    except (RuntimeError, FileNotFoundError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
