"""The readers: dtypes, values (those of the files, and of the binding for the same run), the
sweep's layout, the units, and the errors on a directory that is not what they read."""

import csv
import os

import numpy as np
import pandas as pd
import pytest

import obs_track
from conftest import scenario


def test_load_run(small):
    run = obs_track.load_run(small["output_cbf"])
    s, ts = run.summary, run.timeseries
    assert len(s) == 1 and s["seed"].dtype == np.uint64 and s["seed"].iloc[0] == 1
    for c in ("scenario", "vehicle", "controller", "filter", "feedback"):
        assert s[c].dtype == object
    assert s["vehicle"].iloc[0] == "unicycle" and s["filter"].iloc[0] == "cbf"
    numeric = [c for c in s.columns if c not in ("scenario", "vehicle", "controller", "filter", "feedback", "seed")]
    assert all(s[c].dtype == np.float64 for c in numeric)
    assert s["barrier_covariance_min"].isna().all()  # a barrier the run does not have: NaN
    assert ts["t"].dtype == np.float64 and len(ts) == 201 and ts["t"].iloc[-1] == 40.0
    assert str(ts["filter_status"].dtype) == "category" and ts["nominal_evaluations"].dtype == np.int64
    assert ts["barrier_det_op_active"].dtype == np.int64
    assert run.scenario["vehicle"]["type"] == "unicycle" and run.scenario["simulation"]["duration"] == 40
    assert ts.attrs["units"]["est_err"] == "m" and s.attrs["units"]["obs_score_s"] == "s"
    assert obs_track.units("est_err_mean_m_ci95_hi") == "m"
    # The same run through the binding: the same numbers, to the CSV's 12 digits.
    r = obs_track.run(scenario("scenarios/paper/table1/output_cbf.yaml"), set={"simulation.duration": 40})
    frame = r.timeseries_frame()
    assert list(frame.columns) == list(ts.columns)
    assert (frame.dtypes == ts.dtypes).all()
    for c in ("x", "est_err", "B_true"):
        assert np.allclose(frame[c], ts[c], rtol=1e-11, atol=0)
    assert list(frame["filter_status"]) == list(ts["filter_status"])


def test_load_run_of_a_3d_vehicle(small):
    run = obs_track.load_run(small["glider"])
    assert "z" in run.timeseries.columns and run.summary["vehicle"].iloc[0] == "glider"


def test_load_table_and_claims(small):
    table = obs_track.load_table(small["table"])
    assert list(table["scenario"]) == small["cases"] and table["seeds"].tolist() == ["1-3"] * 4
    assert table["runs_failed"].dtype == np.int64 and (table["runs_failed"] == 0).all()
    assert table["est_err_mean_m_mean"].dtype == np.float64
    assert table.attrs["units"]["track_err_max_m_max"] == "m"
    claims = obs_track.load_table(small["claims"])
    assert list(claims.columns) == ["seed", "C1", "C2", "C3", "C4", "C5"]
    assert claims["seed"].tolist() == [1, 2, 3] and claims["seed"].dtype == np.uint64
    assert all(claims[c].dtype == bool for c in ("C1", "C2", "C3", "C4", "C5"))
    with open(small["claims"]) as f:
        rows = list(csv.reader(f))[1:]
    assert claims["C5"].tolist() == [r[5] == "1" for r in rows]


def test_load_sweep(small):
    runs = obs_track.load_sweep(small["sweep"])
    assert runs.attrs["axes"] == ["noise.range_std", "filter.type"]
    assert len(runs) == 8 and runs["run"].tolist() == list(range(8))
    assert runs["noise.range_std"].dtype == np.float64 and runs["noise.range_std"].tolist() == [0.1] * 4 + [0.3] * 4
    assert runs["filter.type"].tolist() == ["none", "none", "cbf", "cbf"] * 2
    assert runs["replicate"].dtype == np.int64 and runs["seed"].tolist() == [1, 2] * 4
    assert runs["seed"].dtype == np.uint64 and (runs["status"] == "ok").all()
    assert runs["filter"].tolist() == runs["filter.type"].tolist()
    # Each run's row is its directory's summary.
    for _, row in runs.iterrows():
        one = obs_track.load_run(os.path.join(small["sweep"], row["name"]))
        assert one.summary["est_err_mean_m"].iloc[0] == row["est_err_mean_m"]
    agg = obs_track.load_aggregate(small["sweep"])
    assert agg.attrs["axes"] == ["noise.range_std", "filter.type"] and len(agg) == 4
    assert agg["runs"].dtype == np.int64 and (agg["ok"] == 2).all()
    first = runs[(runs["noise.range_std"] == 0.1) & (runs["filter.type"] == "none")]
    assert np.isclose(agg["track_err_mean_m_mean"].iloc[0], first["track_err_mean_m"].mean(), rtol=1e-10)


def test_load_sweep_of_teams(team_sweep):
    # A sweep varying the trackers list: the varied column is axis:trackers (the team's size is the
    # result column trackers), every tracker<i>_ column NaN past a smaller team's last tracker.
    out = team_sweep
    runs = obs_track.load_sweep(out)
    assert runs.attrs["axes"] == ["axis:trackers"]
    assert runs["trackers"].tolist() == [1.0, 1.0, 2.0, 2.0]
    assert runs["estimation"].tolist() == ["distributed"] * 4
    assert runs["tracker2_est_err_mean_m"].isna().tolist() == [True, True, False, False]
    for _, row in runs.iterrows():
        one = obs_track.load_run(os.path.join(out, row["name"]))
        assert one.summary["target_err_final_m"].iloc[0] == row["target_err_final_m"]
    agg = obs_track.load_aggregate(out)
    assert agg.attrs["axes"] == ["trackers"] and agg["trackers_mean"].tolist() == [1.0, 2.0]
    assert np.isnan(agg["tracker2_est_err_mean_m_mean"].iloc[0])


def test_load_sweep_with_failed_runs(small):
    runs = obs_track.load_sweep(small["failing_sweep"])
    assert runs.attrs["axes"] == ["noise.range_std", "fault.nonfinite_derivative_at"]
    failed = runs[runs["status"] == "failed"]
    assert len(failed) == 4 and (failed["fault.nonfinite_derivative_at"] == 2).all()
    assert failed["est_err_mean_m"].isna().all() and failed["error"].str.len().min() > 10
    ok = runs[runs["status"] == "ok"]
    assert len(ok) == 4 and (ok["error"] == "").all() and ok["est_err_mean_m"].notna().all()


def test_readers_refuse_what_they_do_not_read(small, tmp_path):
    with pytest.raises(FileNotFoundError, match="no summary.csv"):
        obs_track.load_run(tmp_path)
    with pytest.raises(FileNotFoundError, match="no runs.csv"):
        obs_track.load_sweep(small["output_cbf"])
    bad = tmp_path / "runs.csv"
    bad.write_text("a,b\n1,2\n")
    with pytest.raises(ValueError, match="not a sweep's runs.csv"):
        obs_track.load_sweep(tmp_path)
    claims = tmp_path / "claims.csv"
    claims.write_text("seed,C1\n1,2\n")
    with pytest.raises(ValueError, match="expected 0 or 1"):
        obs_track.load_table(claims)


def test_summaries_frame_is_summary_csv(small):
    path = scenario("scenarios/paper/table1/output_cbf.yaml")
    frame = obs_track.summaries([obs_track.run(path, set={"simulation.duration": 40}, timeseries=False)])
    from_file = obs_track.load_summary(os.path.join(small["output_cbf"], "summary.csv"))
    assert list(frame.columns[:-2]) == list(from_file.columns)
    assert (frame.dtypes[:-2] == from_file.dtypes).all()
    assert isinstance(frame, pd.DataFrame) and frame["status"].tolist() == ["ok"]


def test_load_trackers_and_a_team_summary(workdir):
    d = os.path.join(workdir, "runs", "team")
    from conftest import cli
    cli("run", scenario("scenarios/localization/three_trackers.yaml"), "-o", d, "--set", "simulation.duration=30")
    frame = obs_track.load_trackers(d)
    assert frame["tracker"].dtype == np.int64 and sorted(frame["tracker"].unique()) == [1, 2, 3]
    assert len(frame) == 3 * 301 and frame["x"].dtype == np.float64
    assert str(frame["filter_status"].dtype) == "category"
    assert frame.attrs["units"]["target_err"] == "m"
    wide = frame.pivot(index="t", columns="tracker", values="target_err")
    assert list(wide.columns) == [1, 2, 3] and len(wide) == 301
    run = obs_track.load_run(d)
    s = run.summary
    assert s["trackers"].iloc[0] == 3 and s["estimation"].iloc[0] == "distributed"
    assert s["tracker2_vehicle"].iloc[0] == "speed_unicycle" and s["tracker3_target_err_final_m"].dtype == np.float64
    assert len(run.scenario["trackers"]) == 3
    with pytest.raises(FileNotFoundError, match="no trackers.csv"):
        obs_track.load_trackers(os.path.join(workdir, "runs", "glider"))
