"""python3 -m obs_track.plot: each kind of figure from small runs, into PNG, SVG and PDF files
that are there and hold a drawing; bad input is one line and exit code 2."""

import os
import subprocess
import sys

import pytest

from obs_track import plot


def draw(*args):
    r = subprocess.run([sys.executable, "-m", "obs_track.plot", *args], capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def check_files(out, formats=("png", "svg"), must_contain=()):
    for fmt in formats:
        path = f"{out}.{fmt}"
        assert os.path.isfile(path), path
        size = os.path.getsize(path)
        assert size > 15000, (path, size)
        with open(path, "rb") as f:
            head = f.read()
        magic = {"png": b"\x89PNG", "pdf": b"%PDF", "svg": b"<?xml"}[fmt]
        assert head.startswith(magic), path
        if fmt == "svg":
            text = head.decode("utf-8")
            for words in must_contain:
                assert words in text, (path, words)
    assert not [f for f in os.listdir(os.path.dirname(out)) if ".tmp." in f]


def test_paths_planar(small, tmp_path):
    out = str(tmp_path / "paths")
    code, stdout, err = draw("paths", "-o", out, "-t", "Unicycle test", f"{small['output_nocbf']}=no barrier",
                             f"{small['output_cbf']}=with the barrier", "--formats", "png,svg,pdf")
    assert code == 0, err
    assert "wrote" in stdout
    check_files(out, ("png", "svg", "pdf"), ["with the barrier", "no barrier", "tracker, true", "start"])


def test_paths_of_a_sweep_run_and_series(small, tmp_path):
    # A sweep's run directories have '=' in their names; the label follows the one that ends it.
    runs = sorted(d for d in os.listdir(small["sweep"]) if os.path.isdir(os.path.join(small["sweep"], d)))
    first, last = (os.path.join(small["sweep"], runs[0]), os.path.join(small["sweep"], runs[-1]))
    out = str(tmp_path / "p")
    code, _, err = draw("paths", "-o", out, first, f"{last}=the last run", "--series", "est_err",
                        "--ref", "2.5=a reference")
    assert code == 0, err
    check_files(out, must_contain=["the last run", os.path.basename(first).split("_")[0], "a reference"])


def test_paths_3d_has_depth_and_xyz(small, tmp_path):
    out = str(tmp_path / "glider")
    code, _, err = draw("paths", "-o", out, f"{small['glider']}=glider, with barrier")
    assert code == 0, err
    check_files(out, must_contain=["depth against time", "x-y-z view", "depth z (m, down)", "x-y projection"])
    data = plot.load_runs([small["glider"]])[0][0]
    depth = plot.target_depth(data)
    assert depth is not None and (depth == data.scenario["target"]["depth"]).all()


def test_team(workdir, tmp_path):
    from conftest import cli, scenario
    d = os.path.join(workdir, "runs", "team_plot")
    cli("run", scenario("scenarios/localization/three_trackers.yaml"), "-o", d, "--set", "simulation.duration=60")
    out = str(tmp_path / "team")
    code, stdout, err = draw("team", "-o", out, "-t", "Three trackers", d)
    assert code == 0, err
    check_files(out, ("png", "svg"), ["tracker 1", "tracker 3", "target", "Three trackers"])
    code, _, err = draw("team", "-o", out, str(tmp_path))  # not a team's run
    assert code == 2 and "no trackers.csv" in err and err.count("\n") == 1


def test_timeseries(small, tmp_path):
    out = str(tmp_path / "ts")
    code, _, err = draw("timeseries", "-o", out, "-c", "est_err,track_err,B_true", "--log", "B_true",
                        f"{small['output_nocbf']}=no barrier", f"{small['output_cbf']}=with barrier")
    assert code == 0, err
    check_files(out, must_contain=["tracking error", "no barrier"])


def test_sweep(small, tmp_path):
    out = str(tmp_path / "sweep")
    code, _, err = draw("sweep", "-o", out, "-l", "-x", "noise.range_std", "-f", "track_err_max_m>3",
                        "-m", "track_err_mean_m,est_err_mean_m", "-k", "no barrier,with barrier", "-t", "tiny",
                        small["sweep"])
    assert code == 0, err
    check_files(out, must_contain=["no barrier", "fraction of runs", "95 % CI"])
    # A text axis on x: categories.
    out2 = str(tmp_path / "sweep2")
    code, _, err = draw("sweep", "-o", out2, "-x", "filter.type", small["sweep"])
    assert code == 0, err
    check_files(out2)


def test_sweep_of_teams_labels_a_trackers_axis_by_its_size(team_sweep, tmp_path):
    out = str(tmp_path / "teams")
    code, _, err = draw("sweep", "-o", out, "-x", "trackers", "-m", "target_err_final_m,est_err_mean_m", team_sweep)
    assert code == 0, err
    check_files(out, must_contain=["1 tracker", "2 trackers"])


def test_table(small, tmp_path):
    out = str(tmp_path / "table")
    code, _, err = draw("table", "-o", out, "--claims", small["claims"], small["table"])
    assert code == 0, err
    check_files(out, must_contain=["output_cbf", "C5", "claim pass rate"])


def test_bad_input_is_one_line_and_exit_2(small, tmp_path):
    for args, words in [
        (["sweep", "-x", "no.such.key", small["sweep"]], "-x no.such.key: not a varied key"),
        (["sweep", "-m", "nope", small["sweep"]], "-m: no metric nope"),
        (["paths", str(tmp_path / "missing")], "no such run directory"),
        (["timeseries", "-c", "nope", small["output_cbf"]], "no column nope"),
        (["table", small["output_cbf"] + "/summary.csv"], "not a table"),
        (["paths", "--formats", "gif", small["output_cbf"]], "--formats: gif"),
        (["nope"], "invalid choice"),
    ]:
        code, _, err = draw(*args)
        assert code == 2, (args, err)
        assert words in err and err.count("\n") == 1, (args, err)


def test_wilson_and_bounds():
    assert plot.wilson(0, 10)[0] == 0.0 and plot.wilson(10, 10)[1] == 1.0
    lo, hi = plot.wilson(5, 10)
    assert 0.2 < lo < 0.5 < hi < 0.8
    assert plot.lower_bound("track_err_max_m") == 0.0 and plot.lower_bound("B_filter") is None
    assert plot.label_of("est_err_mean_m") == r"mean estimation error $\|\kappa_e\|$ (m)"
    with pytest.raises(plot.InputError):
        plot.parse_run_spec("/no/such=label")
