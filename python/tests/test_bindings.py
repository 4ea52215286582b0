"""obs_track._core against the command line: the same scenario and seed give the same numbers,
bit for bit (compared as the CSV prints them, "%.12g", through the library's own formatter, and at
full precision between the binding's own paths); errors are the command line's."""

import csv
import math
import os
import threading
import time

import numpy as np
import pytest

import obs_track
from conftest import CLI, cli, scenario

CLOCK = {"wall_time_s", "controller_time_s", "controller_time_per_step_us"}
TEXT = ("scenario", "vehicle", "controller", "filter", "feedback", "seed")


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def assert_columns_as_printed(arrays, header, rows, csv_name):
    """Every column of a CSV the command line wrote, field for field, is the array printed as it
    prints numbers (texts as they are, integers in decimal)."""
    assert len(rows) == len(arrays["t"]) > 10
    for i, name in enumerate(header):
        column = arrays[name]
        if column.dtype == object:
            got = list(column)
        elif column.dtype.kind == "i":
            got = [str(v) for v in column]
        else:
            got = obs_track.format_numbers(column)
        assert got == [row[i] for row in rows], f"{csv_name} column {name}"


def assert_same_as_cli(tmp, path, seed, overrides=()):
    args = []
    for o in overrides:
        args += ["--set", o]
    out = os.path.join(tmp, f"cli_{os.path.basename(path)}_{seed}")
    cli("run", path, "-o", out, "--seed", str(seed), *args)
    r = obs_track.run(path, seed=seed, set=list(overrides))

    header, rows = read_csv(os.path.join(out, "timeseries.csv"))
    assert r.columns == header  # the names, in order
    assert_columns_as_printed(r.timeseries, header, rows, "timeseries.csv")

    header, rows = read_csv(os.path.join(out, "summary.csv"))
    assert len(rows) == 1
    assert header[:6] == list(TEXT)
    assert header[6:] == list(r.summary)
    line = dict(zip(header, rows[0]))
    assert line["scenario"] == path and int(line["seed"]) == seed == r.seed
    for key in ("vehicle", "controller", "filter", "feedback"):
        assert line[key] == r.labels[key]
    for name, value in r.summary.items():
        if name not in CLOCK:
            assert obs_track.format_numbers([value]) == [line[name]], f"summary column {name}"
    return r


@pytest.mark.parametrize("path,seed", [
    ("scenarios/paper/table1/output_cbf.yaml", 3),
    ("scenarios/paper/table1/output_nocbf.yaml", 1),
    ("scenarios/paper/table2/output_cbf.yaml", 2),
    ("scenarios/auv/output_cbf.yaml", 1),
    ("scenarios/studies/barriers/det_op_min_range.yaml", 5),
])
def test_run_is_bit_identical_to_the_command_line(tmp_path, path, seed):
    assert_same_as_cli(str(tmp_path), scenario(path), seed)


def test_overrides_are_the_command_lines(tmp_path):
    path = scenario("scenarios/paper/table1/output_cbf.yaml")
    r = assert_same_as_cli(str(tmp_path), path, 2, ["noise.range_std=0.5", "filter.type=none"])
    as_dict = obs_track.run(path, seed=2, set={"noise.range_std": 0.5, "filter.type": "none"})
    for c, v in r.summary.items():
        if c not in CLOCK:
            assert np.float64(v).tobytes() == np.float64(as_dict.summary[c]).tobytes(), c
    assert r.labels["filter"] == "none"


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype == object:
        return list(a) == list(b)
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def test_run_many_equals_run_at_full_precision():
    path = scenario("scenarios/paper/table1/output_cbf.yaml")
    many = obs_track.run_many(path, seeds=[4, 1], jobs=2, timeseries=True, set={"simulation.duration": 50})
    assert [m.seed for m in many] == [4, 1]
    for m in many:
        one = obs_track.run(path, seed=m.seed, set={"simulation.duration": 50})
        assert m.ok and m.columns == one.columns
        for c in one.columns:
            assert same_bits(m.timeseries[c], one.timeseries[c]), c
        for c, v in one.summary.items():
            if c not in CLOCK:
                assert np.float64(v).tobytes() == np.float64(m.summary[c]).tobytes(), c


def test_run_many_matches_table(small):
    runs = obs_track.run_many(small["cases"], seeds="1-3", jobs=2, set={"simulation.duration": 60})
    assert [(r.scenario, r.seed) for r in runs] == [(c, s) for c in small["cases"] for s in (1, 2, 3)]
    frame = obs_track.summaries(runs)
    header, rows = read_csv(small["table"])
    table = {row[0]: dict(zip(header, row)) for row in rows}
    for case in small["cases"]:
        mine = frame[frame["scenario"] == case]
        for column in ("est_err_mean_m", "track_err_max_m", "obs_score_s", "range_min_m"):
            # min and max are exact (no sums in between): the table's, byte for byte.
            assert obs_track.format_numbers([mine[column].min()]) == [table[case][f"{column}_min"]]
            assert obs_track.format_numbers([mine[column].max()]) == [table[case][f"{column}_max"]]


def test_run_many_releases_the_gil():
    # While C++ threads run, Python code in this thread must keep running: the longest pause of
    # the loop below stays far under the batch's length (holding the GIL, it would be all of it).
    path = scenario("scenarios/paper/table1/output_cbf.yaml")
    done = []
    worker = threading.Thread(target=lambda: done.append(obs_track.run_many(path, seeds="1-16", jobs=1)))
    start = time.perf_counter()
    worker.start()
    last, longest = time.perf_counter(), 0.0
    while worker.is_alive():
        now = time.perf_counter()
        longest = max(longest, now - last)
        last = now
    worker.join()
    length = time.perf_counter() - start
    assert len(done[0]) == 16 and all(r.ok for r in done[0])
    assert length > 0.3
    assert longest < 0.5 * length, (longest, length)


def cli_error(*args):
    code, out, err = cli(*args, check=False)
    return code, err.rstrip("\n")


def test_bad_input_is_the_command_lines_error(tmp_path):
    path = scenario("scenarios/paper/table1/output_cbf.yaml")
    cases = [
        (dict(set={"filter.gama": 0.2}), ["--set", "filter.gama=0.2"]),
        (dict(set={"noise.range_std": -1}), ["--set", "noise.range_std=-1"]),
        (dict(set=["simulation.duration=1e7"]), ["--set", "simulation.duration=1e7"]),  # the work limit
        (dict(seed=-1), ["--seed", "-1"]),
    ]
    for kwargs, args in cases:
        code, err = cli_error("run", path, "-o", str(tmp_path / "x"), *args)
        assert code == 2
        with pytest.raises(obs_track.BadInputError) as e:
            obs_track.run(path, **kwargs)
        assert str(e.value) == err
        assert e.value.exit_code == 2 and e.value.errors == err.splitlines()
        assert isinstance(e.value, obs_track.Error) and isinstance(e.value, ValueError)
    missing = str(tmp_path / "no_such.yaml")
    code, err = cli_error("run", missing, "-o", str(tmp_path / "x"))
    with pytest.raises(obs_track.BadInputError) as e:
        obs_track.run(missing)
    assert code == 2 and str(e.value) == err


def test_a_failed_run_is_the_command_lines_error(tmp_path):
    path = scenario("scenarios/paper/table1/output_cbf.yaml")
    code, err = cli_error("run", path, "-o", str(tmp_path / "x"), "--seed", "2", "--set", "fault.nonfinite_derivative_at=3")
    assert code == 3
    with pytest.raises(obs_track.RunFailedError) as e:
        obs_track.run(path, seed=2, set={"fault.nonfinite_derivative_at": 3})
    assert str(e.value) == err and e.value.exit_code == 3
    runs = obs_track.run_many(path, seeds=[1, 2], set={"fault.nonfinite_derivative_at": 3})
    assert [r.ok for r in runs] == [False, False]
    assert runs[1].error == err
    frame = obs_track.summaries(runs)
    assert list(frame["status"]) == ["failed", "failed"] and frame["est_err_mean_m"].isna().all()
    with pytest.raises(obs_track.RunFailedError):
        obs_track.run_many(path, seeds=[1], set={"fault.nonfinite_derivative_at": 3}, errors="raise")


def test_run_many_checks_its_arguments():
    path = scenario("scenarios/paper/table1/output_cbf.yaml")
    for kwargs, message in [(dict(seeds="3-1"), "obs_track table: --seeds 3-1: expected N or A-B"),
                            (dict(seeds=[1, -2]), "obs_track table: --seeds [1, -2]: expected"),
                            (dict(seeds="1", jobs=5000), "obs_track table: -j 5000: expected a number of threads")]:
        with pytest.raises(obs_track.BadInputError) as e:
            obs_track.run_many(path, **kwargs)
        assert str(e.value).startswith(message)
    with pytest.raises(obs_track.BadInputError) as e:
        obs_track.run_many([path, path + ".missing"], seeds=1)
    assert ".missing" in str(e.value)


def test_run_many_keeps_tables_work_limit(tmp_path):
    path = scenario("scenarios/paper/table1/output_cbf.yaml")
    code, err = cli_error("table", path, "--seeds", "1-1000", "--set", "simulation.duration=100000",
                          "-o", str(tmp_path / "t.csv"))
    assert code == 2 and err.startswith("obs_track table: 1000 runs of each of 1 scenario(s)")
    with pytest.raises(obs_track.BadInputError) as e:
        obs_track.run_many(path, seeds="1-1000", set={"simulation.duration": 100000})
    assert str(e.value) == err


def test_validate_reports_what_the_command_line_reports(tmp_path):
    good = scenario("scenarios/paper/table1/output_cbf.yaml")
    assert obs_track.validate(good) == []
    bad = tmp_path / "bad.yaml"
    bad.write_text("vehicle:\n  type: unicycle\nfilter:\n  gama: 0.2\nsimulation:\n  dt: 0\n")
    code, err = cli_error("validate", str(bad))
    assert code == 2
    problems = obs_track.validate(str(bad))
    assert len(problems) >= 2 and problems == err.splitlines()
    assert obs_track.validate(good, set={"noise.range_std": "x"}) == cli_error(
        "validate", good, "--set", "noise.range_std=x")[1].splitlines()


def test_keys_are_obs_track_keys():
    _, out, _ = cli("keys")
    lines = [l.split("\t") for l in out.splitlines()]
    frame = obs_track.keys()
    assert list(frame.columns) == ["vehicle", "section", "key", "default", "unit", "range", "meaning"]
    assert frame.values.tolist() == lines[1:]


def test_arrays_have_the_documented_dtypes():
    r = obs_track.run(scenario("scenarios/studies/barriers/det_op_min_range.yaml"), seed=1,
                      set={"simulation.duration": 10})
    ts = r.timeseries
    assert ts["t"].dtype == np.float64 and ts["nominal_evaluations"].dtype == np.int64
    assert ts["barrier_min_range_active"].dtype == np.int64
    assert ts["filter_status"].dtype == object and set(ts["filter_status"]) <= {"off", "inactive", "active", "infeasible"}
    assert math.isclose(ts["t"][-1], 10.0) and len(ts["t"]) == 51
    frame = r.timeseries_frame()
    assert str(frame["filter_status"].dtype) == "category" and frame.attrs["units"]["t"] == "s"
    assert r.summary_frame()["seed"].dtype == np.uint64
    assert obs_track.run(scenario("scenarios/paper/table1/output_cbf.yaml"), timeseries=False).timeseries is None
    assert os.path.isfile(CLI)


def test_a_teams_run_is_bit_identical_to_the_command_line(tmp_path):
    # A team (trackers:): its summary.csv row, timeseries.csv and trackers.csv, field for field.
    path = scenario("scenarios/localization/three_trackers.yaml")
    overrides = ["simulation.duration=30"]
    out = os.path.join(str(tmp_path), "team")
    cli("run", path, "-o", out, "--seed", "2", "--set", overrides[0])
    r = obs_track.run(path, seed=2, set=overrides)
    assert r.team and r.ok and r.seed == 2
    assert [t["vehicle"] for t in r.labels["trackers"]] == ["speed_unicycle"] * 3
    assert r.labels["estimation"] == "distributed"

    header, rows = read_csv(os.path.join(out, "summary.csv"))
    line = dict(zip(header, rows[0]))
    frame = r.summary_frame()
    assert list(frame.columns) == header
    for name, value in r.summary.items():
        if name in CLOCK or any(name.endswith("_" + c) for c in CLOCK):
            continue
        assert obs_track.format_numbers([value]) == [line[name]], f"summary column {name}"
    for i in (1, 2, 3):
        assert frame[f"tracker{i}_vehicle"].iloc[0] == line[f"tracker{i}_vehicle"]

    for csv_name, columns, values in (("timeseries.csv", r.columns, r.timeseries),
                                      ("trackers.csv", r.tracker_columns, r.trackers)):
        header, rows = read_csv(os.path.join(out, csv_name))
        assert columns == header
        assert_columns_as_printed(values, header, rows, csv_name)
    assert r.trackers_frame()["tracker"].max() == 3
    assert len(r.timeseries_frame()) == len(rows) // 3


def test_run_many_runs_teams_and_keeps_them_apart_from_summaries():
    path = scenario("scenarios/localization/three_trackers.yaml")
    runs = obs_track.run_many(path, "1-2", set={"simulation.duration": 10}, jobs=2)
    assert [r.team for r in runs] == [True, True]
    one = obs_track.run(path, seed=2, set={"simulation.duration": 10}, timeseries=False)
    assert runs[1].summary["target_err_final_m"] == one.summary["target_err_final_m"]
    assert runs[1].trackers is None and one.timeseries is None
    with pytest.raises(ValueError, match="a team's run has its own row"):
        obs_track.summaries(runs)
