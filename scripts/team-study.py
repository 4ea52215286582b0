#!/usr/bin/env python3
"""The teams study (docs/results/teams.md), end to end: runs the cases with `obs_track run`
(a team runs one seed per call), reduces each run's summary to one row, and writes the rows to
docs/results/data/teams/ with RUN_INFO (date, commit, machine, load). Then
scripts/render-teams.py renders the page from them.

  main  scenarios/localization/three_trackers.yaml (distributed EKF on the ring, links every
        2 s) and scenarios/localization/one_tracker.yaml, seeds 1-100; every tracker's E_loc
        every second (mean over the seeds), and seed 1's paths;
  (a)   the three-tracker case's estimation: independent, centralized, average, covariance
        intersection, average with event-triggered sending (thresholds 0.5, 2 and 8), seeds 1-100;
        and the first four told the truth (range variance 0.25 m^2) and started at the target's
        true state, where double counting shows in the NEES;
  (b)   N = 1, 2, 3, 4, 6 trackers on a ring (scripts/team-scenario.py N ring), seeds 1-20;
  (c)   three trackers bunched on one side of the target, all aiming at one point of the circle
        (scripts/team-scenario.py 3 bunched), the separation barrier on, the team information
        barrier off and on (solved per tracker and jointly), seeds 1-100;
  (d)   the three-tracker case with its link losing 0, 10, 25, 50 % of the messages
        (independent) and 25, 50 % in bursts (mean 3), and with its ranges arriving 1 s and 4 s
        late (ranging.delay), seeds 1-100;
  (e)   the paper's problem in a team (scenarios/studies/teams/paper_problem_ranges.yaml: three
        unicycles that estimate their own positions): without ranges between them, with them
        (split covariance intersection, the independent rule, every 2 s, half of them lost),
        with no barrier and with the paper's observability barrier (and the separation barrier, its
        pairs solved per tracker and jointly), seeds 1-100;
  cost  N = 1, 2, 4, 6, 8, 12, 16 trackers (ring), the run's own wall time (summary wall_time_s,
        median of 5 runs each; seed 1), and the whole-process time of the 450 s three-tracker run
        against the one-tracker run (median of 7 each, interleaved).

The program is OBS_TRACK_BIN or build/obs_track; JOBS (default: every core) runs in parallel.
"""
import csv
import io
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "docs", "results", "data", "teams")
BIN = os.environ.get("OBS_TRACK_BIN", os.path.join(ROOT, "build", "obs_track"))
JOBS = int(os.environ.get("JOBS", "0")) or os.cpu_count() or 1
THREE = os.path.join(ROOT, "scenarios", "localization", "three_trackers.yaml")
ONE = os.path.join(ROOT, "scenarios", "localization", "one_tracker.yaml")
RANGES = os.path.join(ROOT, "scenarios", "studies", "teams", "paper_problem_ranges.yaml")
SEEDS = range(1, 101)
BARRIERS_OFF = ["filter.type=cbf", "filter.barriers.det_op.enabled=false"]

# The team summary's columns kept per run (the team's), and per tracker.
TEAM_COLUMNS = ["trackers", "target_err_mean_m", "target_err_final_m", "target_err_worst_m", "pursuit_err_mean_m",
                "nees_mean", "messages_sent", "messages_delivered", "messages_lost", "bytes_sent", "separation_min_m",
                "est_err_mean_m", "est_err_worst_m", "nees_pos_mean", "inter_tracker_ranges", "wall_time_s",
                "joint_relaxed_samples", "joint_solver_errors"]
TRACKER_COLUMNS = ["target_err_mean_m", "target_err_final_m", "nees_mean", "nees_band_low", "nees_band_high",
                   "filter_infeasible_steps", "est_err_mean_m", "nees_pos_mean"]


def team_scenario(work, n, layout):
    path = os.path.join(work, f"team_{n}_{layout}.yaml")
    if not os.path.exists(path):
        text = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "team-scenario.py"), str(n), layout],
                              check=True, capture_output=True, text=True).stdout
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
    return path


def run(work, case, scenario, seed, sets, keep=None):
    """One `obs_track run`; returns (case, seed, summary row dict, kept files: those of `keep`
    that the run wrote)."""
    out = tempfile.mkdtemp(dir=work)
    args = [BIN, "run", scenario, "--seed", str(seed), "-o", out]
    for s in sets:
        args += ["--set", s]
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        shutil.rmtree(out, ignore_errors=True)
        return case, seed, None, {}, r.stderr.strip()
    with open(os.path.join(out, "summary.csv"), encoding="utf-8") as f:
        summary = next(csv.DictReader(f))
    kept = {}
    for name in keep or []:
        if os.path.exists(os.path.join(out, name)):
            with open(os.path.join(out, name), encoding="utf-8") as f:
                kept[name] = f.read()
    shutil.rmtree(out, ignore_errors=True)
    return case, seed, summary, kept, ""


def row_of(case, seed, s):
    row = {"case": case, "seed": seed}
    if "trackers" not in s:  # a one-tracker run's summary
        row.update({"trackers": 1, "target_err_mean_m": s["target_err_mean_m"],
                    "target_err_final_m": s["target_err_final_m"], "target_err_worst_m": s["target_err_mean_m"],
                    "pursuit_err_mean_m": s["pursuit_err_mean_m"], "nees_mean": s["nees_mean"],
                    "messages_sent": 0, "messages_delivered": 0, "messages_lost": 0, "bytes_sent": 0,
                    "separation_min_m": "nan", "est_err_mean_m": s["est_err_mean_m"],
                    "est_err_worst_m": s["est_err_mean_m"], "nees_pos_mean": s["nees_pos_mean"],
                    "inter_tracker_ranges": 0, "wall_time_s": s["wall_time_s"], "joint_relaxed_samples": 0,
                    "joint_solver_errors": 0})
        for c in TRACKER_COLUMNS:
            row[f"tracker1_{c}"] = s[c]
        return row
    for c in TEAM_COLUMNS:
        row[c] = s[c]
    for i in range(1, int(float(s["trackers"])) + 1):
        for c in TRACKER_COLUMNS:
            row[f"tracker{i}_{c}"] = s[f"tracker{i}_{c}"]
    return row


def write_rows(name, rows):
    columns = []
    for r in rows:
        for c in r:
            if c not in columns:
                columns.append(c)
    with open(os.path.join(DATA, name), "w", encoding="utf-8", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, restval="", lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow(r)


def run_cases(work, cases, keep_cases=()):
    """cases: [(case, scenario, seeds, sets)]; returns rows in case and seed order, and the
    trackers.csv and timeseries.csv of the runs of `keep_cases`."""
    jobs = [(case, scenario, seed, sets) for case, scenario, seeds, sets in cases for seed in seeds]
    rows, kept, failures = {}, {}, []
    with ThreadPoolExecutor(max_workers=JOBS) as pool:
        futures = [pool.submit(run, work, c, s, seed, sets,
                               ["trackers.csv", "timeseries.csv"] if c in keep_cases else None)
                   for c, s, seed, sets in jobs]
        for f in futures:
            case, seed, summary, files, error = f.result()
            if summary is None:
                failures.append(f"{case} seed {seed}: {error}")
                continue
            rows[(case, seed)] = row_of(case, seed, summary)
            if files:
                kept[(case, seed)] = files
    order = [(c, seed) for c, _, seeds, _ in cases for seed in seeds]
    return [rows[k] for k in order if k in rows], kept, failures


def e_loc_every_second(trackers_csv):
    """{tracker: [E_loc at t = 0, 1, 2, ...]} from a trackers.csv (samples every 0.1 s)."""
    out = {}
    for r in csv.DictReader(io.StringIO(trackers_csv)):
        t = float(r["t"])
        if abs(t - round(t)) > 1e-6:
            continue
        out.setdefault(int(r["tracker"]), []).append(float(r["target_err"]))
    return out


def main():
    if not os.access(BIN, os.X_OK):
        sys.exit(f"team-study: {BIN}: no such program (run scripts/build.sh, or set OBS_TRACK_BIN)")
    os.makedirs(DATA, exist_ok=True)
    for f in os.listdir(DATA):
        os.remove(os.path.join(DATA, f))
    started = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    # The commit and whether the tree differed from it, at the start: what the runs were made from.
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", ROOT, "diff", "--quiet", "HEAD", "--", "src", "scenarios", "scripts"]).returncode
    load_before = open("/proc/loadavg").read().split()[:3]
    t0 = time.time()
    work = tempfile.mkdtemp(prefix="team-study-")
    failures = []
    try:
        # main
        print("== main: three trackers and one, seeds 1-100", flush=True)
        main_cases = [("three", THREE, SEEDS, []), ("one", ONE, SEEDS, [])]
        rows, kept, f = run_cases(work, main_cases, keep_cases={"three", "one"})
        failures += f
        write_rows("main.csv", rows)
        # E_loc every second, per tracker, mean over the seeds; seed 1's paths.
        series = {}
        for (case, seed), files in kept.items():
            if case == "three":
                for i, values in e_loc_every_second(files["trackers.csv"]).items():
                    series.setdefault(f"tracker{i}", []).append(values)
            else:  # one tracker: its own timeseries' target_err
                values = [float(r["target_err"]) for r in csv.DictReader(io.StringIO(files["timeseries.csv"]))
                          if abs(float(r["t"]) - round(float(r["t"]))) < 1e-6]
                series.setdefault("one_tracker", []).append(values)
        names = sorted(k for k in series if k.startswith("tracker")) + ["one_tracker"]
        with open(os.path.join(DATA, "e_loc_mean.csv"), "w", encoding="utf-8") as out:
            out.write("t," + ",".join(names) + "\n")
            length = min(len(v) for runs in series.values() for v in runs)
            for k in range(length):
                out.write(str(k) + "," + ",".join(
                    "%.6g" % statistics.fmean(v[k] for v in series[name]) for name in names) + "\n")
        seed1 = kept[("three", 1)]
        with open(os.path.join(DATA, "paths_seed1.csv"), "w", encoding="utf-8") as out:
            out.write("t,tracker,x,y,target_est_x,target_est_y\n")
            for r in csv.DictReader(io.StringIO(seed1["trackers.csv"])):
                if abs(float(r["t"]) * 2 - round(float(r["t"]) * 2)) < 1e-6:  # every 0.5 s
                    out.write(",".join(r[c] for c in ["t", "tracker", "x", "y", "target_est_x", "target_est_y"]) + "\n")
        with open(os.path.join(DATA, "target_seed1.csv"), "w", encoding="utf-8") as out:
            out.write("t,target_x,target_y\n")
            for r in csv.DictReader(io.StringIO(seed1["timeseries.csv"])):
                if abs(float(r["t"]) * 2 - round(float(r["t"]) * 2)) < 1e-6:
                    out.write(",".join(r[c] for c in ["t", "target_x", "target_y"]) + "\n")

        # (a)
        print("== (a) estimation across the team, seeds 1-100", flush=True)
        modes = [("independent", ["team.estimation=independent"]), ("centralized", ["team.estimation=centralized"]),
                 ("average", []), ("covariance_intersection", ["team.fusion=covariance_intersection"]),
                 ("event_0.5", ["team.link.event_threshold=0.5"]), ("event_2", ["team.link.event_threshold=2"]),
                 ("event_8", ["team.link.event_threshold=8"])]
        cases = [(m, THREE, SEEDS, s) for m, s in modes]
        # Consistency: the filters told the truth (R = 0.25 m^2) and started at the target's true
        # state with a small covariance, so that none diverges and the NEES measures the fusion.
        honest = os.path.join(work, "three_trackers_true.yaml")
        text = open(THREE, encoding="utf-8").read()
        text = re.sub(r"initial_position: \[[^]]*\]", "initial_position: [0, 0]", text)
        text = re.sub(r"initial_velocity: \[[^]]*\]", "initial_velocity: [-0.2, 0.3]", text)
        text = re.sub(r"initial_variance: \[[^]]*\]", "initial_variance: [1, 1, 0.01, 0.01]", text)
        text = text.replace("range_variance: 10", "range_variance: 0.25")
        with open(honest, "w", encoding="utf-8") as f:
            f.write(text)
        cases += [(m + "_true", honest, SEEDS, s)
                  for m, s in modes if m in ("independent", "centralized", "average", "covariance_intersection")]
        rows, _, f = run_cases(work, cases)
        failures += f
        write_rows("estimation.csv", rows)

        # (b)
        print("== (b) N = 1, 2, 3, 4, 6 trackers on a ring, seeds 1-20", flush=True)
        cases = [(f"n{n}", team_scenario(work, n, "ring"), range(1, 21), []) for n in (1, 2, 3, 4, 6)]
        rows, _, f = run_cases(work, cases)
        failures += f
        write_rows("trackers_n.csv", rows)

        # (c)
        print("== (c) bunched start, team information barrier off and on, seeds 1-100", flush=True)
        bunched = team_scenario(work, 3, "bunched")
        sep = BARRIERS_OFF + ["filter.barriers.separation.enabled=true"]
        cases = [("separation", bunched, SEEDS, sep),
                 ("separation_information", bunched, SEEDS, sep + ["filter.barriers.team_information.enabled=true"]),
                 ("separation_information_joint", bunched, SEEDS,
                  sep + ["filter.barriers.team_information.enabled=true", "team.barrier_solve=joint"]),
                 ("none", bunched, SEEDS, [])]
        rows, _, f = run_cases(work, cases)
        failures += f
        write_rows("bunched.csv", rows)

        # (d)
        print("== (d) link losses, seeds 1-100", flush=True)
        cases = [(f"loss_{p}", THREE, SEEDS, [f"team.link.dropout={p}"]) for p in ("0", "0.1", "0.25", "0.5")]
        cases += [(f"bursty_{p}", THREE, SEEDS, [f"team.link.dropout={p}", "team.link.dropout_model=bursty",
                                                  "team.link.burst_length=3"]) for p in ("0.25", "0.5")]
        cases += [(f"late_{d}", THREE, SEEDS, [f"ranging.delay={d}"]) for d in ("1", "4")]
        rows, _, f = run_cases(work, cases)
        failures += f
        write_rows("dropout.csv", rows)

        # (e)
        print("== (e) the paper's problem in a team: ranges between trackers, seeds 1-100", flush=True)
        no_ranges = [f"trackers.{i}.ranges_to=[]" for i in (1, 2, 3)]
        independent = ["team.tracker_ranges.update=independent"]
        cbf = ["filter.type=cbf"]
        separation = cbf + ["filter.barriers.separation.enabled=true", "filter.barriers.separation.distance=5"]
        cases = [("alone", RANGES, SEEDS, no_ranges), ("split", RANGES, SEEDS, []),
                 ("independent", RANGES, SEEDS, independent),
                 ("split_period_2", RANGES, SEEDS, ["team.tracker_ranges.period=2"]),
                 ("split_loss_0.5", RANGES, SEEDS, ["team.tracker_ranges.dropout=0.5"]),
                 ("alone_cbf", RANGES, SEEDS, no_ranges + cbf), ("split_cbf", RANGES, SEEDS, cbf),
                 ("independent_cbf", RANGES, SEEDS, cbf + independent),
                 ("split_cbf_separation", RANGES, SEEDS, separation),
                 ("split_cbf_separation_state", RANGES, SEEDS, separation + ["feedback=state"]),
                 ("split_separation_only_state", RANGES, SEEDS,
                  separation + ["feedback=state", "filter.barriers.det_op.enabled=false"]),
                 # The same three with the team's barriers solved jointly.
                 ("split_cbf_separation_joint", RANGES, SEEDS, separation + ["team.barrier_solve=joint"]),
                 ("split_cbf_separation_state_joint", RANGES, SEEDS,
                  separation + ["feedback=state", "team.barrier_solve=joint"]),
                 ("split_separation_only_state_joint", RANGES, SEEDS,
                  separation + ["feedback=state", "filter.barriers.det_op.enabled=false", "team.barrier_solve=joint"])]
        rows, _, f = run_cases(work, cases)
        failures += f
        write_rows("ranges.csv", rows)

        # cost: one run at a time, so that the runs do not share the cores.
        print("== cost: N = 1 to 16, the run's own time (median of 5, interleaved), seed 1", flush=True)
        sizes = (1, 2, 4, 6, 8, 12, 16)
        times = {n: [] for n in sizes}
        for _ in range(5):  # every size once per round, so that a drift of the machine hits them all
            for n in sizes:
                _, _, s, _, error = run(work, f"n{n}", team_scenario(work, n, "ring"), 1, [])
                if s is None:
                    failures.append(f"cost n{n}: {error}")
                    continue
                times[n].append(float(s["wall_time_s"]))
        write_rows("cost.csv", [{"trackers": n, "wall_time_s_median": "%.6g" % statistics.median(v), "runs": len(v)}
                                for n, v in times.items() if v])
        print("== cost: whole process, 450 s three-tracker run against the one-tracker run (median of 7)", flush=True)
        whole = {"three": [], "one": []}
        for _ in range(7):
            for case, path in (("three", THREE), ("one", ONE)):
                out = tempfile.mkdtemp(dir=work)
                start = time.perf_counter()
                subprocess.run([BIN, "run", path, "-o", out], check=True, capture_output=True)
                whole[case].append(time.perf_counter() - start)
                shutil.rmtree(out, ignore_errors=True)
        write_rows("whole_process.csv", [{"case": c, "median_s": "%.6g" % statistics.median(v), "runs": len(v)}
                                         for c, v in whole.items()])
    finally:
        shutil.rmtree(work, ignore_errors=True)

    with open(os.path.join(DATA, "RUN_INFO"), "w", encoding="utf-8") as f:
        f.write(f"started: {started}\n")
        f.write(f"commit: {commit}{' (with uncommitted changes to src/, scenarios/ or scripts/)' if dirty else ''}\n")
        f.write(f"machine: {os.cpu_count()} cores, {open('/proc/cpuinfo').read().count('processor')} processors\n")
        f.write(f"load before: {' '.join(load_before)}\n")
        f.write(f"jobs: {JOBS}\n")
        f.write(f"took: {time.time() - t0:.0f} s\n")
        f.write(f"failed runs: {len(failures)}\n")
        for line in failures:
            f.write(f"  {line}\n")
    print(f"== done in {time.time() - t0:.0f} s; {len(failures)} failed runs; data in {DATA}", flush=True)


if __name__ == "__main__":
    main()
