"""softfinger: the soft-fingertip manipulation core of B.-H. Kim's paper, native in Python.

Every computation runs in the Rust core (the extension module ``softfinger._native``), with the
GIL released: the same scenario and sweep parsing, closed loop, general model, metrics and
column names as the ``softfinger`` command-line program, so results are bit-identical to its
CSV files.

    >>> import softfinger
    >>> run = softfinger.run("examples/scenarios/case-c.toml")
    >>> run["e_o"].max(), run.metrics["growth_ratio"]
    >>> table = softfinger.sweep("examples/sweeps/softness.toml", progress=True)
    >>> table.to_pandas()

Scenarios, sweeps and hand files are given as a path, as TOML text (a str holding a newline or
``=``) or as a dict with the file's keys (the project's vocabulary: ``K``, ``B``, ``Kp``,
``gamma_mode``, ...). Bad input raises :class:`ScenarioError`, :class:`SweepError` or
:class:`HandError` (all :class:`SoftfingerError`) with the core's message, which names the key
and, for files, the line. Sweeps on a Dask cluster: ``python -m softfinger sweep --help``.
"""

import math
import os
import pathlib
import tempfile

import numpy

from softfinger import _native
from softfinger._native import (
    METRIC_COLUMNS,
    METRIC_UNITS,
    PAPER_CASES,
    HandError,
    ModelImportError,
    Plan,
    ScenarioError,
    SoftfingerError,
    SweepError,
)

__all__ = [
    "METRIC_COLUMNS",
    "METRIC_UNITS",
    "PAPER_CASES",
    "HandError",
    "HandResult",
    "LANES",
    "ModelImportError",
    "Plan",
    "RunResult",
    "ScenarioError",
    "SoftfingerError",
    "SweepError",
    "SweepResult",
    "Table",
    "analyse",
    "chunk_size",
    "hand",
    "hand_kinematics",
    "import_hand",
    "plan",
    "run",
    "scenario",
    "sweep",
]

#: A chunk of a sweep holds at most this many control periods of simulation (about 0.3 s of one
#: core for the 1.6 s case: 154 ns per period plus 138 us per run's model build): long enough
#: that a Dask task's own cost (about a millisecond) stays below 1 %, short enough that a lost
#: worker costs little.
PERIODS_PER_CHUNK = 1_000_000

#: Chunks per worker (or core): the others pick up the share of a slow or lost one.
CHUNKS_PER_WORKER = 8

#: Runs a thread of a hand sweep advances together (`Plan.simulate`'s default lanes for hands
#: whose fingers have three joints or more, on a CPU with AVX2; else 1): a chunk of a hand sweep holds at least this many runs per thread
#: that runs it, so that its lanes fill.
LANES = 4


class Table:
    """Named columns of equal length (numpy arrays), in the order of the CLI's CSV header."""

    def __init__(self, columns):
        self.columns = dict(columns)

    @property
    def names(self):
        """The column names, in order."""
        return list(self.columns)

    def __getitem__(self, name):
        return self.columns[name]

    def __contains__(self, name):
        return name in self.columns

    def __len__(self):
        return len(next(iter(self.columns.values()), ()))

    def to_records(self):
        """The table as a numpy record array (one field per column)."""
        return numpy.rec.fromarrays(list(self.columns.values()), names=self.names)

    def to_pandas(self):
        """The table as a pandas DataFrame (needs pandas)."""
        try:
            import pandas
        except ImportError as error:
            raise ImportError("to_pandas() needs pandas: pip install pandas") from error
        return pandas.DataFrame(self.columns)


class RunResult(Table):
    """One scenario's run: the columns of ``softfinger run --csv`` (SI units; ``contact[i]``
    1 or 0) and :attr:`metrics` (dict by :data:`METRIC_COLUMNS` name in
    :data:`METRIC_UNITS`; ``contact_lost_at`` None when contact was never lost)."""

    def __init__(self, result):
        super().__init__(result["columns"])
        self.name = result["name"]
        self.description = result["description"]
        self.metrics = result["metrics"]

    def __repr__(self):
        return f"<softfinger.RunResult {self.name}: {len(self)} samples>"


class HandResult(Table):
    """A hand file's run: the columns of ``softfinger hand``'s CSV, and :attr:`diverged_at`
    (s) when the integration diverged (the rows stop there), else None."""

    def __init__(self, result):
        super().__init__(result["columns"])
        self.name = result["name"]
        self.gamma = result["gamma"]
        self.diverged_at = result["diverged_at"]

    def __repr__(self):
        return f"<softfinger.HandResult {self.name} (gamma {self.gamma}): {len(self)} samples>"


class SweepResult(Table):
    """A sweep's runs: the columns of ``softfinger sweep``'s runs.csv (``run`` as integers,
    the axes, the metrics of :attr:`Plan.metric_columns`; ``contact_lost_at`` NaN where contact
    was never lost, a hand sweep's ``diverged_at`` NaN where the run did not diverge)."""

    def __init__(self, plan, metrics):
        columns = {"run": numpy.arange(len(plan))}
        columns.update(zip(plan.axes, plan.runs.T))
        columns.update(zip(plan.metric_columns, metrics.T))
        super().__init__(columns)
        self.plan = plan
        self.metrics = metrics

    def write_csv(self, path):
        """Writes runs.csv as ``softfinger sweep`` does (the core formats it), through a
        temporary file in the same directory and a rename: never half-written."""
        write_atomically(path, self.plan.csv(self.metrics))

    def __repr__(self):
        return f"<softfinger.SweepResult {self.plan.path}: {len(self)} runs>"


def write_atomically(path, contents):
    """Writes bytes to `path` through a temporary file beside it and a rename."""
    path = pathlib.Path(path)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".partial")
    try:
        with os.fdopen(handle, "wb") as file:
            file.write(contents)
        os.replace(temporary, path)
    except BaseException:
        pathlib.Path(temporary).unlink(missing_ok=True)
        raise


def run(scenario, t_stop=None):
    """Runs a scenario (path, TOML text or dict) through the closed loop of Fig. 2 from t = 0
    to its t_stop, or to `t_stop` (s): a :class:`RunResult` with every column of
    ``softfinger run --csv`` as a numpy array and the metrics over the move."""
    return RunResult(_native.run(scenario, t_stop))


def hand(file, gamma=None, t_stop=None):
    """Runs a hand file (path, TOML text or dict; see examples/hands/) through the general
    closed loop, in its gamma mode or `gamma` ("none", "model", "planned", "delayed"), over its
    task or to `t_stop` (s): a :class:`HandResult` with the columns of ``softfinger hand``."""
    return HandResult(_native.hand(file, gamma, t_stop))


def import_hand(path, fingertips, settings=None):
    """Imports an MJCF (MuJoCo) or URDF model into a hand file, returned as TOML text (for
    :func:`hand`, ``softfinger hand`` and ``fmu-build --hand``). `fingertips` names one point per
    finger, in order: a body's origin, a site or a sphere geom (URDF: a link or a named sphere
    collision), as ``"NAME"`` or ``"NAME@X,Y,Z"`` with an offset in the body's frame (m).
    `settings` (dict or TOML text, optional) gives what the model does not carry: the soft
    tips, the object, the initial joint positions by name, the controller, the task
    (docs/import.md). Raises :class:`ModelImportError` naming the element and its line for
    what a hand file cannot represent."""
    return _native.import_hand(os.fspath(path), list(fingertips), settings)


def hand_kinematics(hand, q):
    """A hand's kinematics at joint positions `q` (rad or m, in the order of
    ``joint_names``): dict with ``joint_names`` (the source model's names), ``fingertip_positions``
    (n_f x 3 numpy array, world frame, m) and ``mass_matrix`` (n_q x n_q joint-space inertia
    including the reflected motor inertia, kg m^2). `hand` is a path, TOML text or dict."""
    return _native.hand_kinematics(hand, [float(value) for value in q])


def analyse(scenario):
    """The linear analysis of a scenario's loop for every gamma mode, as ``softfinger
    analyse`` prints it: dict mode name -> dict with ``coefficients`` of the continuous
    characteristic polynomial (highest power first; empty when the mode has none), its
    ``roots`` and ``note``, the sampled-data ``poles`` (largest modulus first), their
    ``spectral_radius`` and the ``growth_rate`` ln(radius) / T_c (1/s)."""
    return _native.analyse(scenario)


def scenario(source):
    """A scenario's ``name``, ``description``, ``notes``, ``t_stop`` (s), ``gamma_mode`` (by
    name) and ``parameters``: every parameter by vocabulary name in SI units (``K[1]``, ...,
    ``gamma_mode`` as its code, ``x_start``), as the closed-loop FMU names them."""
    return _native.scenario(source)


def plan(sweep_file):
    """Expands a sweep (path, TOML text or dict) into a :class:`Plan`: the axes and the values
    of every run, exactly as ``softfinger sweep`` expands it (grid order, seeded samples)."""
    return Plan(sweep_file)


def chunk_size(plan, workers, threads_per_chunk=1):
    """Runs per chunk for `workers` workers (or cores): about :data:`CHUNKS_PER_WORKER`
    chunks each, and no chunk of more than :data:`PERIODS_PER_CHUNK` control periods; for a
    hand sweep at least :data:`LANES` runs per thread of the `threads_per_chunk` that run a
    chunk."""
    balanced = math.ceil(len(plan) / (max(1, workers) * CHUNKS_PER_WORKER))
    affordable = max(1, int(PERIODS_PER_CHUNK // max(1.0, plan.periods_per_run)))
    filled = LANES * threads_per_chunk if plan.is_hand_sweep else 1
    return max(1, filled, min(balanced, affordable))


def chunks(plan, size):
    """The plan as consecutive chunks of `size` runs."""
    return [plan.chunk(start, min(start + size, len(plan))) for start in range(0, len(plan), size)]


def progress_bar(total, enabled):
    """A tqdm bar over `total` runs when `enabled` (needs tqdm), else None."""
    if not enabled:
        return None
    try:
        from tqdm import tqdm
    except ImportError as error:
        raise ImportError("progress=True needs tqdm: pip install tqdm") from error
    return tqdm(total=total, unit="runs", smoothing=0.1)


def sweep(sweep_file, progress=False):
    """Runs every run of a sweep (path, TOML text, dict or :class:`Plan`; its base a scenario
    or a hand file) on all cores in this process: a :class:`SweepResult` equal to ``softfinger
    sweep``'s runs.csv, with a tqdm progress bar when `progress`. A hand sweep runs 4 runs at a
    time on each core, in lanes (each run bit for bit its scalar run)."""
    plan = sweep_file if isinstance(sweep_file, Plan) else Plan(sweep_file)
    bar = progress_bar(len(plan), progress)
    parts = []
    try:
        cores = os.cpu_count() or 1
        for chunk in chunks(plan, chunk_size(plan, cores, threads_per_chunk=cores)):
            parts.append(chunk.simulate())
            if bar is not None:
                bar.update(len(chunk))
    finally:
        if bar is not None:
            bar.close()
    metrics = numpy.concatenate(parts) if parts else numpy.empty((0, len(plan.metric_columns)))
    return SweepResult(plan, metrics)
