"""The `softfinger` extension against the core's command-line program: the same columns and
bits for a run, a hand file, a sweep and the analysis; bad input raises exceptions that name the
key; the GIL is free while the core runs."""

import csv
import re
import subprocess
import threading
import time
import tomllib

import numpy
import pytest

import softfinger
from conftest import REPOSITORY, SCENARIOS, cli_sweep, read_csv, write_sweep

CASE_C = SCENARIOS / "case-c.toml"


def read_numeric_csv(path):
    """(header, numpy array of the rows) of a CSV the CLI wrote."""
    with open(path, newline="") as handle:
        rows = list(csv.reader(handle))
    return rows[0], numpy.array([[float(value) for value in row] for row in rows[1:]])


def assert_bit_identical(table, header, values):
    assert table.names == header
    for index, name in enumerate(header):
        ours, theirs = table[name], values[:, index]
        assert ours.dtype == numpy.float64, name
        assert numpy.array_equal(ours.view(numpy.uint64), theirs.view(numpy.uint64)), name


def test_run_of_case_c_equals_the_cli_csv_bit_for_bit(softfinger_cli, tmp_path):
    subprocess.run([str(softfinger_cli), "run", str(CASE_C), "--csv", str(tmp_path / "c.csv")],
                   check=True, capture_output=True)
    header, values = read_numeric_csv(tmp_path / "c.csv")
    run = softfinger.run(CASE_C)
    assert_bit_identical(run, header, values)
    assert len(run) == 801
    # The metrics of the README's table: case C tracks to 1.0e-3 m and its swing grows 1.9x.
    assert run.metrics["max_tracking_error"] == pytest.approx(1.0e-3, rel=0.05)
    assert run.metrics["growth_ratio"] == pytest.approx(1.9, rel=0.05)
    assert run.metrics["contact_lost_at"] is None and run.metrics["contact_lost"] == 0.0
    assert run.metrics["max_tracking_error"] == numpy.abs(run["e_o"][run["time"] <= 1.6]).max()


def test_a_dict_and_toml_text_give_the_same_run_as_the_file():
    from_file = softfinger.run(CASE_C)
    for source in (tomllib.loads(CASE_C.read_text()), CASE_C.read_text(), str(CASE_C)):
        run = softfinger.run(source)
        assert run.names == from_file.names
        assert all(numpy.array_equal(run[name], from_file[name]) for name in run.names)
        assert run.metrics == from_file.metrics
    shorter = softfinger.run(CASE_C, t_stop=0.5)
    assert len(shorter) == 251 and shorter["time"][-1] == 0.5


def test_to_pandas_and_records_hold_the_columns():
    run = softfinger.run(CASE_C, t_stop=0.1)
    frame = run.to_pandas()
    assert list(frame.columns) == run.names
    assert numpy.array_equal(frame["d[2]"].to_numpy(), run["d[2]"])
    records = run.to_records()
    assert numpy.array_equal(records["tau[1]"], run["tau[1]"])


def test_an_unknown_key_names_the_key_and_the_line():
    text = CASE_C.read_text().replace("Kp =", "Kq =")
    with pytest.raises(softfinger.ScenarioError) as raised:
        softfinger.run(text)
    message = str(raised.value)
    line = next(number for number, row in enumerate(text.splitlines(), 1) if row.startswith("Kq"))
    assert "unknown field `Kq`" in message and f"line {line}" in message, message
    assert isinstance(raised.value, softfinger.SoftfingerError)


def test_a_bad_value_in_a_dict_names_the_key():
    scenario = tomllib.loads(CASE_C.read_text())
    scenario["fingertips"]["K"] = [425.0, -1.0]
    with pytest.raises(softfinger.ScenarioError, match=r"K\[2\]"):
        softfinger.run(scenario)
    scenario["fingertips"]["K"] = [425.0, "soft"]
    with pytest.raises(softfinger.ScenarioError, match=r"fingertips\.K|invalid type"):
        softfinger.run(scenario)
    with pytest.raises(softfinger.ScenarioError, match="no-such-case.toml"):
        softfinger.run(SCENARIOS / "no-such-case.toml")
    with pytest.raises(TypeError, match="a path, TOML text or a dict"):
        softfinger.run(42)
    with pytest.raises(softfinger.ScenarioError, match="t_stop"):
        softfinger.run(CASE_C, t_stop=-1.0)


def test_hand_equals_the_cli_csv_bit_for_bit(softfinger_cli, tmp_path):
    hand_file = REPOSITORY / "examples" / "hands" / "planar-three-finger.toml"
    subprocess.run([str(softfinger_cli), "hand", str(hand_file), "--out", str(tmp_path),
                    "--gamma", "none", "--t-stop", "0.3"], check=True, capture_output=True)
    header, values = read_numeric_csv(tmp_path / "planar_three_finger-none.csv")
    run = softfinger.hand(hand_file, gamma="none", t_stop=0.3)
    assert_bit_identical(run, header, values)
    assert run.gamma == "none" and run.diverged_at is None
    with pytest.raises(ValueError, match="`sideways` is not a gamma mode"):
        softfinger.hand(hand_file, gamma="sideways")
    bad = hand_file.read_text().replace("name =", "nmae =", 1)
    with pytest.raises(softfinger.HandError, match="nmae"):
        softfinger.hand(bad)


def test_sweep_equals_the_cli_runs_csv(softfinger_cli, tmp_path, capsys):
    sweep = write_sweep(tmp_path, 'base = "BASE"\n[grid]\nK = [150.0, 425.0, 2500.0]\n'
                                  'gamma_mode = ["none", "model"]\nB = [0.0, 10.0]\n')
    expected = cli_sweep(softfinger_cli, sweep, tmp_path / "cli")
    table = softfinger.sweep(sweep, progress=True)
    assert "12/12" in capsys.readouterr().err
    table.write_csv(tmp_path / "runs.csv")
    assert (tmp_path / "runs.csv").read_bytes() == expected
    rows = read_csv(tmp_path / "cli" / "runs.csv")
    assert table.names == list(rows[0])
    for index, row in enumerate(rows):
        for name, text in row.items():
            value = table[name][index]
            assert (numpy.isnan(value) if text == "" else value == float(text)), (index, name)
    assert table["contact_lost"].sum() >= 1, "K = 150 N/m without gamma loses the grasp"
    assert list(table.to_pandas().columns) == table.names


def test_a_plan_expands_and_pickles_as_the_cli_does(softfinger_cli, tmp_path):
    import pickle

    sweep = write_sweep(tmp_path, 'base = "BASE"\n[random]\nsamples = 7\nseed = 3\n'
                                  '[random.axes]\n"K[1]" = { uniform = [400.0, 900.0] }\n')
    subprocess.run([str(softfinger_cli), "sweep", str(sweep), "--out", str(tmp_path),
                    "--plan-only"], check=True, capture_output=True)
    plan = softfinger.plan(sweep)
    assert plan.csv() == (tmp_path / "plan.csv").read_bytes()
    chunk = pickle.loads(pickle.dumps(plan.chunk(2, 5)))
    assert chunk.first_run == 2 and numpy.array_equal(chunk.runs, plan.runs[2:5])
    assert numpy.array_equal(chunk.simulate(parallel=False), plan.simulate()[2:5], equal_nan=True)
    assert chunk.parameters(0)["K[1]"] == plan.runs[2, 0]
    with pytest.raises(IndexError):
        plan.chunk(5, 8)
    with pytest.raises(softfinger.SweepError, match="unknown parameter `Q`"):
        softfinger.plan({"base": str(SCENARIOS / "case-b.toml"), "grid": {"Q": [1.0]}})


def test_analyse_gives_the_poles_the_cli_prints(softfinger_cli):
    printed = subprocess.run([str(softfinger_cli), "analyse", str(CASE_C)], check=True,
                             capture_output=True, text=True).stdout
    radii = re.findall(r"gamma_mode = (\w+).*?spectral radius ([\d.e+-]+), growth rate ([\d.e+-]+)",
                       printed, re.S)
    analysis = softfinger.analyse(CASE_C)
    assert sorted(analysis) == sorted(mode for mode, _, _ in radii) == sorted(
        ["none", "model", "planned", "delayed"])
    for mode, radius, growth in radii:
        assert analysis[mode]["spectral_radius"] == pytest.approx(float(radius), rel=1e-6)
        assert analysis[mode]["growth_rate"] == pytest.approx(float(growth), rel=1e-5)
        poles = analysis[mode]["poles"]
        assert numpy.abs(poles).max() == pytest.approx(analysis[mode]["spectral_radius"], rel=1e-15)
    assert list(analysis["model"]["coefficients"]) == pytest.approx([1.0, 0.012, 50.0])


def test_the_gil_is_free_while_the_core_runs():
    plan = softfinger.plan({"base": str(SCENARIOS / "case-b.toml"),
                            "grid": {"K": {"from": 300.0, "to": 2500.0, "count": 400}}})
    worker = threading.Thread(target=plan.simulate, kwargs={"parallel": False})
    worker.start()
    # Were the GIL held for the whole call, this thread could not run again before it ended.
    steps_while_running = 0
    while worker.is_alive():
        steps_while_running += 1
        time.sleep(0.001)
    worker.join()
    assert steps_while_running >= 10


def test_the_paper_cases_are_the_cores_list_of_shipped_scenarios():
    assert softfinger.PAPER_CASES == ["case-a", "case-b", "case-c", "case-c-gamma", "case-d", "case-e"]
    for name in softfinger.PAPER_CASES:
        assert softfinger.scenario(SCENARIOS / f"{name}.toml")["name"]
