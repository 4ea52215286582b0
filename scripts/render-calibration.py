#!/usr/bin/env python3
"""Renders docs/results/calibration.md from the data of scripts/calibrate.sh.

Every number on the page is read from docs/results/data/calibration/ (the files
`obs_track calibrate` and `obs_track table` wrote, copied there by scripts/calibrate.sh, with
RUN_INFO: date, commit, machine). The prose that explains a result was written for the result
it explains: where it depends on which cells stay far, the renderer checks that they still do
and refuses to render otherwise, so a rerun that changes the picture asks for new prose instead
of printing stale reasons.

Usage: render-calibration.py [--check]
With --check nothing is written: exit code 1 when the page differs from its rendering
(ctest: docs_calibration_current).
"""
import csv
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "docs", "results", "data", "calibration")
PAGE = os.path.join(ROOT, "docs", "results", "calibration.md")

QUANTITY = {
    "est_err_max_m": "max ‖κ_e‖ (m)",
    "est_err_mean_m": "mean ‖κ_e‖ (m)",
    "track_err_min_m": "min ‖τ_e‖ (m)",
    "track_err_max_m": "max ‖τ_e‖ (m)",
    "track_err_mean_m": "mean ‖τ_e‖ (m)",
    "obs_score_s": "observability score (s)",
}
# The paper's row order.
ORDER = ["est_err_max_m", "est_err_mean_m", "track_err_min_m", "track_err_max_m", "track_err_mean_m", "obs_score_s"]
CASE = {
    "state_nocbf": "SN (state, no CBF)", "output_nocbf": "ON (output, no CBF)",
    "state_cbf": "SC (state, CBF)", "output_cbf": "OC (output, CBF)",
    "unicycle_optimize": "unicycle, observability MPC", "unicycle_cbf": "unicycle, CBF",
    "glider_optimize": "glider, observability MPC", "glider_cbf": "glider, CBF",
}


class RenderError(Exception):
    pass


def path(*parts):
    p = os.path.join(DATA, *parts)
    if not os.path.exists(p):
        raise RenderError(f"docs/results/data/calibration/{'/'.join(parts)}: no such file (run scripts/calibrate.sh)")
    return p


def have(*parts):
    return os.path.exists(os.path.join(DATA, *parts))


def rows(*parts):
    with open(path(*parts), newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def info():
    out = {}
    for line in open(path("RUN_INFO"), encoding="utf-8"):
        if "=" in line:
            k, v = line.rstrip("\n").split("=", 1)
            out[k] = v
    return out


def num(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return math.nan


def g(x, digits=3):
    """A value with `digits` significant digits, as plain as possible."""
    x = num(x)
    if math.isnan(x):
        return "-"
    if x == 0:
        return "0"
    if abs(x) >= 1e4 or abs(x) < 1e-4:
        return f"{x:.{digits - 1}e}"
    return f"{x:.{digits}g}" if abs(x) >= 10 ** (digits - 1) else f"{x:.{max(0, digits - 1 - int(math.floor(math.log10(abs(x)))))}f}"


def r2(x):
    return f"{num(x):+.2f}"


def case_name(scenario):
    return CASE.get(scenario.split("/")[-1], scenario)


def summary(fit):
    return rows(fit, "summary.csv")[0]


def evaluations(fit):
    return rows(fit, "evaluations.csv")


def cells(fit):
    """The cells in the paper's row order, per scenario."""
    cs = rows(fit, "cells.csv")
    scenarios = list(dict.fromkeys(c["scenario"] for c in cs))
    return [c for s in scenarios for q in ORDER for c in cs if c["scenario"] == s and c["column"] == q]


def best_row(fit):
    ev = evaluations(fit)
    b = int(summary(fit)["best_evaluation"])
    return ev[b - 1]


def wall(fit):
    return sum(num(e["wall_time_s"]) for e in evaluations(fit))


def minutes(seconds):
    seconds = int(round(seconds))
    return f"{seconds // 60} min {seconds % 60:02d} s"


def factor(d):
    return math.exp(num(d))


def parameters_table(fit):
    out = ["| parameter | key | scale | bounds | default (start) | fitted | |", "|---|---|---|---|---|---|---|"]
    for p in rows(fit, "best.csv"):
        lo, hi, v = num(p["min"]), num(p["max"]), num(p["best"])
        if p["scale"] == "log":
            u = (math.log(v) - math.log(lo)) / (math.log(hi) - math.log(lo))
        else:
            u = (v - lo) / (hi - lo)
        flag = "at its lower bound" if u < 1e-3 else "at its upper bound" if u > 1 - 1e-3 else ""
        out.append(f"| {p['name']} | `{p['key']}` | {p['scale']} | [{g(lo)}, {g(hi)}] | {g(p['start'], 4)} | "
                   f"**{g(v, 4)}** | {flag} |")
    return "\n".join(out)


def at_bound(fit):
    out = []
    for p in rows(fit, "best.csv"):
        lo, hi, v = num(p["min"]), num(p["max"]), num(p["best"])
        u = ((math.log(v) - math.log(lo)) / (math.log(hi) - math.log(lo)) if p["scale"] == "log"
             else (v - lo) / (hi - lo))
        if u < 1e-3 or u > 1 - 1e-3:
            out.append(p["name"])
    return out


def cells_table(fit, start_title="defaults", best_title="fitted", best_only=False):
    if best_only:
        out = ["| case | quantity | paper | ours | ln(ours/paper) |", "|---|---|---|---|---|"]
        for c in cells(fit):
            out.append(f"| {case_name(c['scenario'])} | {QUANTITY[c['column']]} | {g(c['paper'], 4)} | "
                       f"{g(c['start'], 4)} | {r2(c['log_ratio_start'])} |")
        return "\n".join(out)
    out = [f"| case | quantity | weight | paper | {start_title} | ln | {best_title} | ln |",
           "|---|---|---|---|---|---|---|---|"]
    for c in cells(fit):
        out.append(f"| {case_name(c['scenario'])} | {QUANTITY[c['column']]} | {g(c['weight'])} | {g(c['paper'], 4)} | "
                   f"{g(c['start'], 4)} | {r2(c['log_ratio_start'])} | **{g(c['best'], 4)}** | "
                   f"{r2(c['log_ratio_best'])} |")
    return "\n".join(out)


def out_of_sample_table(defaults, calibrated):
    d, c = cells(defaults), cells(calibrated)
    out = ["| case | quantity | paper | defaults | ln | fitted settings | ln |", "|---|---|---|---|---|---|---|"]
    for a, b in zip(d, c):
        if (a["scenario"].split("/")[-1], a["column"]) != (b["scenario"].split("/")[-1], b["column"]):
            raise RenderError(f"{defaults} and {calibrated}: the cells differ")
        out.append(f"| {case_name(a['scenario'])} | {QUANTITY[a['column']]} | {g(a['paper'], 4)} | {g(a['start'], 4)} | "
                   f"{r2(a['log_ratio_start'])} | **{g(b['start'], 4)}** | {r2(b['log_ratio_start'])} |")
    return "\n".join(out)


def partial_distance(fit, scenario_suffix, column="start"):
    """D over the cells of one scenario (the same formula, its cells only)."""
    cs = [c for c in cells(fit) if c["scenario"].endswith(scenario_suffix)]
    key = "log_ratio_" + column
    w = sum(num(c["weight"]) for c in cs)
    return math.sqrt(sum(num(c["weight"]) * num(c[key]) ** 2 for c in cs) / w)


def convergence(fits):
    marks = [1, 10, 25, 50, 100, 150, 200, 300, 400]
    heads = []
    lines = {}
    for title, fit in fits:
        ev = evaluations(fit)
        heads.append(title)
        best = math.inf
        so_far = []
        for e in ev:
            best = min(best, num(e["distance"]))
            so_far.append(best)
        for m in marks:
            lines.setdefault(m, []).append(f"{so_far[m - 1]:.3f}" if m <= len(so_far) else "-")
    used = [m for m in marks if any(v != "-" for v in lines[m])]
    out = ["| evaluations | " + " | ".join(heads) + " |", "|---" * (len(heads) + 1) + "|"]
    for m in used:
        out.append(f"| {m} | " + " | ".join(lines[m]) + " |")
    return "\n".join(out)


def far_cells(fit, threshold=0.4):
    return [c for c in cells(fit) if abs(num(c["log_ratio_best"])) > threshold]


def cell(fit, scenario_suffix, column, which="best"):
    for c in cells(fit):
        if c["scenario"].endswith(scenario_suffix) and c["column"] == column:
            return num(c[which])
    raise RenderError(f"{fit}: no cell {scenario_suffix}:{column}")


def table_value(name, scenario_suffix, column):
    for r in rows("checks", name + ".csv"):
        if r["scenario"].endswith(scenario_suffix + ".yaml"):
            return num(r[column])
    raise RenderError(f"checks/{name}.csv: no row {scenario_suffix}")


def run_rows(name, scenario_suffix):
    return [r for r in rows("checks", name + "_runs.csv") if r["scenario"].endswith(scenario_suffix + ".yaml")]


def render():
    i = info()
    t1 = summary("table1")
    parts = []
    parts.append(
        "<!-- Generated by scripts/render-calibration.py from docs/results/data/calibration/ (the run of "
        f"{i['date']}); run scripts/calibrate.sh to redo the study, not this page. -->\n")
    parts.append("# Calibration: the paper's numbers, not only its claims\n")
    parts.append(
        "The settings the paper leaves unstated ([docs/model/settings.md](../model/settings.md)) were fixed by\n"
        "reading, so that the paper's *effects* appear: with them the claims of Table I hold on most seeds\n"
        "([table1.md](table1.md)), but the *numbers* differ, e.g. the state-feedback tracker's mean error\n"
        "(0.05 m against the paper's 0.35 m). This page fits those settings to the paper's numbers: a\n"
        "derivative-free search (`obs_track calibrate`, [docs/guide/calibration.md](../guide/calibration.md))\n"
        "over the unstated settings, each point the whole of Table I over 20 seeds, scored by its distance to\n"
        "every cell of the paper's table; then the fit is tried on a table it was not fitted to (Table III).\n")
    fits = sorted(d for d in os.listdir(DATA) if have(d, "summary.csv"))
    total = sum(wall(f) for f in fits)
    reused = i.get("reused", "").split()
    parts.append(
        f"Run of {i['date']} (commit `{i['commit']}`, {i['machine']}; load average {i['load_before']} at the start, "
        f"{i['load_after']} at the end), by `scripts/calibrate.sh`: {minutes(num(i['wall_time_s']))} of wall time"
        + (f", the complete set{'s' if len(reused) > 1 else ''} of {', '.join(reused)} taken from an earlier run of the "
           "same `obs_track calibrate` command (`REUSE=1`; the search is deterministic)" if reused else "")
        + f". The evaluations of all {len(fits)} calibrations took {minutes(total)} (the sum of their logged wall "
        "times). The data: `docs/results/data/calibration/` (each calibration's `evaluations.csv`, every\n"
        "evaluation logged, `cells.csv`, `best.csv`, `summary.csv`; the checks' tables in `checks/`).\n")

    # The distance.
    cs = cells("table1")
    weights = sorted({(c["column"], c["weight"]) for c in cs})
    wtext = ", ".join(f"{QUANTITY[k]} {g(w)}" for k, w in sorted(weights, key=lambda x: ORDER.index(x[0])))
    parts.append("## The distance\n")
    parts.append(
        f"Every cell c of the paper's Table I ({len(cs)} cells: 4 cases x 6 quantities) against the mean of ours over\n"
        f"seeds {t1['seeds']}, on a log scale:\n\n"
        "r_c = ln(max(ours_c, 0.001) / max(paper_c, 0.001)),  D = sqrt(Σ w_c r_c² / Σ w_c)\n\n"
        "The floor of 0.001 (m, s) guards the logarithm against zeros (our state-feedback tracker's minimum\n"
        "error is below 0.1 mm) and negatives; a cell whose runs all failed would count as r_c = 10. Weights:\n"
        f"{wtext}. The minimum tracking error weighs half: it is one sample's value, the least reproducible\n"
        "cell. exp(D) is the typical factor between ours and the paper's: D = 0.69 is a factor of two.\n")

    # The parameters.
    parts.append("## The fitted settings\n")
    parts.append(
        "The unstated settings searched, their bounds, today's default (where the search starts: evaluation 1\n"
        "is the distance of the defaults) and the fit (`scenarios/calibration/table1.yaml` says why each is\n"
        "there and why its bounds are where they are). Scales search the logarithm.\n")
    parts.append(parameters_table("table1") + "\n")
    bound = at_bound("table1")
    if bound:
        parts.append(
            "At a bound: " + ", ".join(bound) + ". The search would go further there; the bounds are what the\n"
            "settings can plausibly be (docs/model/settings.md's ranges), and the fit is the best within them.\n")
    same = all(abs(table_value("check_fitted", c["scenario"].split("/")[-1], c["column"] + "_mean") - num(c["best"]))
               <= 1e-9 * max(1.0, abs(num(c["best"]))) for c in cells("table1"))
    parts.append(
        "The fit as scenarios: `scenarios/paper-calibrated/` (the four cases of Table I and Table III's unicycle\n"
        "rows, with the fitted keys written out; written by `scripts/calibration-scenarios.py` from `best.csv`).\n"
        "The defaults of obs_track do not change. "
        + ("Run by `obs_track table` over the same seeds, the four files give the fit's\n24 cells again, each "
           "to the printed digits (`checks/check_fitted.csv`).\n" if same else
           "**Run by `obs_track table`, the four files do not give the fit's cells again** (`checks/check_fitted.csv`).\n"))

    # The search.
    parts.append("## The search\n")
    rows_s = [("Subplex (sbplx), the study's", "table1")]
    if have("table1_bobyqa", "summary.csv"):
        rows_s.append(("BOBYQA", "table1_bobyqa"))
    if have("table1_neldermead", "summary.csv"):
        rows_s.append(("Nelder-Mead", "table1_neldermead"))
    out = ["| method | parameters | evaluations | stopped by | best at | D, defaults | D, best | factor | wall time |",
           "|---|---|---|---|---|---|---|---|---|"]
    for title, fit in rows_s:
        s = summary(fit)
        out.append(f"| {title} | {s['parameters']} | {s['evaluations']} | {s['stop_reason']} | {s['best_evaluation']} | "
                   f"{num(s['distance_start']):.4f} | **{num(s['distance_best']):.4f}** | "
                   f"{factor(s['distance_start']):.2f} → {factor(s['distance_best']):.2f} | {minutes(wall(fit))} |")
    parts.append(
        f"Each evaluation runs the 4 cases over seeds {t1['seeds']} "
        f"({int(num(t1['runs']) / num(t1['evaluations']))} runs) on the batch runner's threads. One took "
        f"{min(num(e['wall_time_s']) for e in evaluations('table1')):.1f} to "
        f"{max(num(e['wall_time_s']) for e in evaluations('table1')):.1f} s here "
        f"(median {sorted(num(e['wall_time_s']) for e in evaluations('table1'))[len(evaluations('table1')) // 2]:.1f} s) "
        "on a machine shared with other work, so the budget was sized at 400 evaluations.\n")
    parts.append("\n".join(out) + "\n")
    parts.append("The least distance found by each evaluation count:\n")
    parts.append(convergence([(t, f) for t, f in rows_s]) + "\n")
    compare = []
    sb = [num(e["distance"]) for e in evaluations("table1")]
    for title, fit in rows_s[1:]:
        s_ = summary(fit)
        n = int(s_["evaluations"])
        how = ("stopped by itself" if s_["stop_reason"] != "max_evaluations" else "used its budget")
        compare.append(f"{title} {how} after {n} evaluations at D = {num(s_['distance_best']):.3f}, where Subplex "
                       f"had {min(sb[:n]):.3f}")
    parts.append(
        "Subplex is the method of the study because the distance is a mean over seeds of outcomes that change\n"
        "character as the settings move (on a seed, output feedback without the barrier runs away or not), so\n"
        "it jumps and has no gradient; Subplex (Nelder-Mead on a sequence of small subspaces) was designed for\n"
        "such objectives, BOBYQA's quadratic model for smooth ones. The other two, run from the same start for\n"
        "the comparison: " + "; ".join(compare) + ". None of the three draws random numbers, so each\n"
        "line is reproduced to the bit by `scripts/calibrate.sh`.\n")

    # Table I.
    parts.append("## Table I: the paper, today's defaults, the fit\n")
    parts.append(
        f"Means over seeds {t1['seeds']}; ln is r_c = ln(ours/paper) (with the floor), 0 where ours is the paper's,\n"
        "± 0.69 a factor of two. D for the defaults: "
        f"**{num(t1['distance_start']):.4f}**; for the fit: **{num(t1['distance_best']):.4f}** "
        f"(evaluation {t1['best_evaluation']} of {t1['evaluations']}).\n")
    parts.append(cells_table("table1") + "\n")
    per_case = ["| case | D, defaults | D, fit |", "|---|---|---|"]
    for suffix in ("state_nocbf", "output_nocbf", "state_cbf", "output_cbf"):
        per_case.append(f"| {case_name(suffix)} | {partial_distance('table1', suffix, 'start'):.3f} | "
                        f"{partial_distance('table1', suffix, 'best'):.3f} |")
    parts.append("Per case (the same formula over each case's six cells):\n")
    parts.append("\n".join(per_case) + "\n")

    if have("table1_calibrated_seeds21-40", "summary.csv"):
        d, c = summary("table1_defaults_seeds21-40"), summary("table1_calibrated_seeds21-40")
        parts.append("### On other seeds\n")
        parts.append(
            "The fit chose its settings on seeds 1-20. The same two scenario sets over seeds 21-40, which the\n"
            "search never saw (`scenarios/calibration/table1_{defaults,calibrated}_seeds21-40.yaml`): D = "
            f"{num(d['distance_start']):.4f} for the defaults and **{num(c['distance_start']):.4f}** for the fit "
            f"(on seeds 1-20: {num(t1['distance_start']):.4f} and {num(t1['distance_best']):.4f}). On new seeds the fit "
            f"lowers D by {num(d['distance_start']) - num(c['distance_start']):.3f} instead of "
            f"{num(t1['distance_start']) - num(t1['distance_best']):.3f}: it keeps "
            f"{100 * (num(d['distance_start']) - num(c['distance_start'])) / (num(t1['distance_start']) - num(t1['distance_best'])):.0f} % "
            "of its gain, the rest was a fit to the noise of seeds 1-20.\n")
    parts.append(far_section())
    parts.append(out_of_sample_section())
    parts.append(glider_section(i))
    parts.append(missing_section(i))
    return "\n".join(parts)


def far_section():
    far = far_cells("table1")
    far_keys = {(c["scenario"].split("/")[-1], c["column"]) for c in far}
    text = ["## What stays far, and why\n",
            "The cells still off by more than a factor of 1.5 (|ln| > 0.4) at the fit:\n"]
    text.append("| case | quantity | paper | fit | ln |\n|---|---|---|---|---|")
    for c in sorted(far, key=lambda c: -abs(num(c["log_ratio_best"]))):
        text.append(f"| {case_name(c['scenario'])} | {QUANTITY[c['column']]} | {g(c['paper'], 4)} | {g(c['best'], 4)} | "
                    f"{r2(c['log_ratio_best'])} |")
    text.append("")
    explained = set()
    for key, explain in MECHANISMS:
        covered = [k for k in key if k in far_keys]
        if covered:
            text.append(explain())
            explained.update(covered)
    unexplained = far_keys - explained
    if unexplained:
        raise RenderError("cells far from the paper without an explanation on the page: " +
                          ", ".join(f"{s}:{c}" for s, c in sorted(unexplained)) +
                          " (the study's result changed: write their mechanism into scripts/render-calibration.py)")
    return "\n".join(text) + "\n"


def median(values):
    v = sorted(values)
    return v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])


def claims_count(name, claim):
    rs = rows("checks", name + "_claims.csv")
    return sum(int(r[claim]) for r in rs), len(rs)


def fitted_best_of(fit, key):
    for p in rows(fit, "best.csv"):
        if p["key"] == key or p["name"] == key:
            return num(p["best"])
    raise RenderError(f"{fit}/best.csv: no parameter {key}")


def fitted_best(key):
    for p in rows("table1", "best.csv"):
        if p["key"] == key or p["name"] == key:
            return num(p["best"])
    raise RenderError(f"table1/best.csv: no parameter {key}")


def explain_minimum():
    out = ["**The minimum tracking errors** (every case). A minimum is one sample of 1251: how close the tracker\n"
           "came to the target once, on that seed's noise. The paper's table is one run; ours is the mean over\n"
           "20 seeds. The check is the spread over the seeds of the fitted set (`checks/check_fitted.csv`, the\n"
           "fitted scenarios run by `obs_track table`, which also gives the fit's cells again):\n",
           "| case | paper | ours, mean | ours, least and largest over the seeds | the paper's within them |",
           "|---|---|---|---|---|"]
    inside = 0
    for suffix in ("state_nocbf", "output_nocbf", "state_cbf", "output_cbf"):
        lo = table_value("check_fitted", suffix, "track_err_min_m_min")
        hi = table_value("check_fitted", suffix, "track_err_min_m_max")
        m = table_value("check_fitted", suffix, "track_err_min_m_mean")
        paper = cell("table1", suffix, "track_err_min_m", "paper")
        ok = lo <= paper <= hi
        inside += ok
        out.append(f"| {case_name(suffix)} | {g(paper, 4)} | {g(m, 4)} | {g(lo, 3)} to {g(hi, 3)} | "
                   f"{'yes' if ok else 'no'} |")
    out.append("")
    sn_hi = table_value("check_fitted", "state_nocbf", "track_err_min_m_max")
    sn_paper = cell("table1", "state_nocbf", "track_err_min_m", "paper")
    out.append(f"The paper's minimum lies within the range of our seeds in {inside} of the 4 cases: a single run's\n"
               "minimum is as far from the mean over seeds as these cells are, and no setting can match one draw\n"
               "of the noise. Their weight is half for this reason."
               + (f" Where it does not (SN), ours comes closer to the target on every\nseed than the paper's did "
                  "at its closest: the tighter tracking of the next paragraph." if sn_hi < sn_paper else "") + "\n")
    return "\n".join(out)


def explain_state_feedback():
    sn = rows("checks", "sn_after_approach.csv")
    whole = sum(num(r["track_err_mean_m"]) for r in sn) / len(sn)
    after = sum(num(r["track_err_mean_after_30s_m"]) for r in sn) / len(sn)
    first = median([num(r["first_within_0.1m_s"]) for r in sn])
    ev = evaluations("table1")
    col_t, col_s = "table1/state_nocbf:track_err_mean_m", "table1/state_nocbf:obs_score_s"
    loosest = max(ev, key=lambda e: num(e[col_t]))
    paper_t = cell("table1", "state_nocbf", "track_err_mean_m", "paper")
    paper_s = cell("table1", "state_nocbf", "obs_score_s", "paper")
    default_t = num(ev[0][col_t])
    looser = [e for e in ev if num(e[col_t]) >= 2 * default_t]
    low_score = min((num(e[col_s]) for e in looser), default=math.nan)
    half = [e for e in ev if num(e[col_t]) >= 0.5 * paper_t]
    speed = fitted_best("noise.speed_std")
    accel = fitted_best("vehicle.accel_max")
    return "\n".join([
        "**The state-feedback tracker without the barrier: its mean error and its score.** Our one-step MPC,\n"
        "given the true position, drives onto the target and stays there: over the 20 seeds of the fitted\n"
        f"set it first comes within 0.1 m of the target after {first:.1f} s (median), its mean error over the\n"
        f"whole run is {whole:.3f} m and from t = 30 s on {after:.3f} m (`checks/sn_after_approach.csv`, each\n"
        "seed's timeseries). The mean is mostly the approach; the paper's "
        f"{g(paper_t, 4)} m needs, with an approach like ours, an error of about {g(paper_t - (whole - after), 2)} m\n"
        "all along, a tracker that never settles on the target. The settings in the search that loosen ours\n"
        "are the noise on the heading and speed it steers by and the acceleration bound; the fit put the speed\n"
        f"noise at its upper bound ({g(speed)} m/s) and the acceleration bound down to {g(accel)} m/s², and it\n"
        f"is still {g(cell('table1', 'state_nocbf', 'track_err_mean_m'), 3)} m; "
        + (f"none of the {len(ev)} evaluations brought it to half the paper's" if not half else
           f"{len(half)} of the {len(ev)} evaluations brought it to half the paper's or more")
        + f" (the loosest,\nevaluation {loosest['evaluation']}: {g(loosest[col_t], 3)} m). Loosening it raises its score as well: the "
        f"{len(looser)} evaluations\nwhose tracker's mean error was at least twice the defaults' ({g(2 * default_t, 3)} m) all "
        f"scored {g(low_score, 3)} s or more,\nagainst the defaults' {g(ev[0][col_s], 3)} s and the paper's {g(paper_s, 4)} s "
        "(the log, `table1/evaluations.csv`). A jittery tracker sweeps the line of sight;\n"
        "the paper's is loose without being observable, which none of these settings reproduces.\n"])


def explain_estimation():
    off = rows("table1", "best.csv")
    offset = [num(x) for x in next(p for p in off if p["key"] == "initial.estimate_offset")["set"].strip("[]").split(",")]
    size = math.hypot(*offset)
    c1_fit, n1 = claims_count("check_fitted", "C1")
    c1_half, n2 = claims_count("check_offset_half", "C1")
    c5_fit, n5 = claims_count("check_fitted", "C5")
    paper_max = [cell("table1", x, "est_err_max_m", "paper") for x in ("state_nocbf", "state_cbf", "output_cbf")]
    rows_out = ["| | fit (initial error " + f"{size:.2f} m) | initial error 0.50 m | paper |", "|---|---|---|---|"]
    for suffix, column in (("state_nocbf", "est_err_max_m"), ("state_cbf", "est_err_max_m"),
                           ("output_cbf", "est_err_max_m"), ("output_nocbf", "est_err_max_m"),
                           ("output_nocbf", "track_err_mean_m")):
        rows_out.append(f"| {case_name(suffix)}: {QUANTITY[column]} | "
                        f"{g(table_value('check_fitted', suffix, column + '_mean'), 3)} | "
                        f"{g(table_value('check_offset_half', suffix, column + '_mean'), 3)} | "
                        f"{g(cell('table1', suffix, column, 'paper'), 4)} |")
    rows_out.append(f"| ON runs away (claim C1), seeds | {c1_fit}/{n1} | {c1_half}/{n2} | its one run |")
    return "\n".join([
        "**The estimation errors of the cases that track.** Their maximum is the initial estimate's error,\n"
        f"{size:.2f} m at the fit (the offset scaled by {g(fitted_best('offset_scale'), 3)}); the paper's "
        f"{g(min(paper_max), 2)}-{g(max(paper_max), 2)} m ask for about\n"
        "0.5 m. But output feedback without the barrier runs away only when the initial error is large enough\n"
        "(docs/model/settings.md, \"Why these values\"), and the paper's failed column is a runaway of 52 m.\n"
        "The check, the fitted set with the initial error at 0.50 m (`checks/check_offset_half.csv`):\n",
        "\n".join(rows_out) + "\n",
        "The fit trades the tracking cases' maxima against the failed column: at 0.5 m the maxima come near the\n"
        "paper's, and ON runs away on fewer seeds, so its mean errors fall further below the paper's.\n"
        f"The state-feedback case's mean estimation error stays below the paper's for another reason, the\n"
        "one behind claim C5 ([table1.md](table1.md)): sitting on the target, a range sensor is informative in\n"
        "every direction, so the EKF does better there than on the barrier's orbit. The paper's OC estimate is\n"
        f"better than its SN's; ours is on {c5_fit} of {n5} seeds (C5 in `checks/check_fitted_claims.csv`).\n"])


def explain_failed_score():
    claims = {r["seed"]: r["C1"] for r in rows("checks", "check_fitted_claims.csv")}
    on = run_rows("check_fitted", "output_nocbf")
    ran = [num(r["obs_score_s"]) for r in on if claims.get(r["seed"]) == "1"]
    held = [num(r["obs_score_s"]) for r in on if claims.get(r["seed"]) == "0"]
    ran_t = [num(r["track_err_mean_m"]) for r in on if claims.get(r["seed"]) == "1"]
    paper = cell("table1", "output_nocbf", "obs_score_s", "paper")
    return "\n".join([
        "**The failed column's observability score.** The paper's column is one run, and it ran away; ours\n"
        f"averages 20 seeds, on {len(ran)} of which it runs away (claim C1). Split by that (`checks/check_fitted_runs.csv`\n"
        "and `checks/check_fitted_claims.csv`): the runs that run away score "
        f"{sum(ran) / len(ran):.2f} s on average (mean tracking\nerror {sum(ran_t) / len(ran_t):.2f} m), "
        f"those that do not {sum(held) / len(held) if held else math.nan:.2f} s, against the paper's {g(paper, 4)} s. "
        "The cell is a mixture of\ntwo behaviours, and the paper's run is one of the first kind.\n"])


# (cells it explains, function writing the paragraph from the data). Every far cell must be here.
MECHANISMS = [
    ({(s, "track_err_min_m") for s in ("state_nocbf", "output_nocbf", "state_cbf", "output_cbf")}, explain_minimum),
    ({("state_nocbf", "track_err_mean_m"), ("state_nocbf", "obs_score_s")}, explain_state_feedback),
    ({(s, "est_err_max_m") for s in ("state_nocbf", "state_cbf", "output_cbf")} | {("state_nocbf", "est_err_mean_m")},
     explain_estimation),
    ({("output_nocbf", "obs_score_s")}, explain_failed_score),
]


def out_of_sample_section():
    d, c = summary("table3_unicycle_defaults"), summary("table3_unicycle_calibrated")
    return "\n".join([
        "## Out of sample: Table III's unicycle rows\n",
        "Table III compares the observability MPC (the paper's Eq. 23, `controller.nominal: observability_mpc`)\n"
        "with the barrier, both under output feedback. Neither the MPC's own settings nor its cells were in the\n"
        "fit; the barrier's row is the paper's Table I output-feedback CBF column again (the same numbers in\n"
        "the paper), so only the MPC's six cells are new. Both rows run once with today's defaults\n"
        "(`scenarios/paper/table3/`) and once with the settings fitted to Table I\n"
        f"(`scenarios/paper-calibrated/table3/`), over seeds {d['seeds']}.\n",
        out_of_sample_table("table3_unicycle_defaults", "table3_unicycle_calibrated") + "\n",
        "| | D, defaults | D, fitted settings |\n|---|---|---|",
        f"| both rows | {num(d['distance_start']):.4f} | **{num(c['distance_start']):.4f}** |",
        f"| observability MPC only (out of sample) | {partial_distance('table3_unicycle_defaults', 'unicycle_optimize'):.4f} | "
        f"**{partial_distance('table3_unicycle_calibrated', 'unicycle_optimize'):.4f}** |",
        f"| CBF only (in the fit as Table I's OC) | {partial_distance('table3_unicycle_defaults', 'unicycle_cbf'):.4f} | "
        f"**{partial_distance('table3_unicycle_calibrated', 'unicycle_cbf'):.4f}** |\n",
        OUT_OF_SAMPLE_READING(),
    ])


def OUT_OF_SAMPLE_READING():
    d = partial_distance("table3_unicycle_defaults", "unicycle_optimize")
    c = partial_distance("table3_unicycle_calibrated", "unicycle_optimize")
    speed, q = fitted_best("noise.speed_std"), fitted_best("ekf_q_scale")

    def r(name, column):
        for row in rows("checks", name + ".csv"):
            return num(row[column + "_mean"])

    paper = [cell("table3_unicycle_defaults", "unicycle_optimize", k, "paper") for k in
             ("track_err_max_m", "track_err_mean_m", "est_err_max_m", "obs_score_s")]
    back = [r("mpc_fit_minus_both", k) for k in ("track_err_max_m", "track_err_mean_m", "est_err_max_m", "obs_score_s")]
    lines = ["| observability MPC, seeds 1-20 | max ‖τ_e‖ (m) | mean ‖τ_e‖ (m) | max ‖κ_e‖ (m) | score (s) |",
             "|---|---|---|---|---|"]
    for title, name in (("today's defaults", None),
                        (f"defaults + the fit's speed noise ({g(speed)} m/s)", "mpc_defaults_plus_speed_noise"),
                        (f"defaults + the fit's Q (x {g(q, 3)})", "mpc_defaults_plus_q"),
                        ("the fit", None),
                        ("the fit with speed noise and Q at the defaults", "mpc_fit_minus_both")):
        if name is None:
            fit = "table3_unicycle_defaults" if title.startswith("today") else "table3_unicycle_calibrated"
            vals = [cell(fit, "unicycle_optimize", k, "start") for k in
                    ("track_err_max_m", "track_err_mean_m", "est_err_max_m", "obs_score_s")]
        else:
            vals = [r(name, k) for k in ("track_err_max_m", "track_err_mean_m", "est_err_max_m", "obs_score_s")]
        lines.append(f"| {title} | " + " | ".join(g(v, 3) for v in vals) + " |")
    lines.append("| paper | " + " | ".join(g(v, 4) for v in paper) + " |")
    verdict = "nearer to" if c < d else "farther from"
    return "\n".join([
        f"The fit does not carry over to the observability MPC: its row moves {verdict} the paper's (D {d:.3f} → {c:.3f}).\n"
        "Under the fitted settings it loses the target on some seeds (its maximum tracking error jumps), while\n"
        f"the paper's MPC tracks with a maximum of {g(paper[0], 3)} m. Two of the fitted settings each do it alone, the speed\n"
        "noise and the EKF's Q, both raised by the fit: the MPC predicts its horizon from the measured speed and\n"
        "steers by the estimate, and the one-step MPC with the barrier tolerates both where it does not. The\n"
        "check, the MPC's row with one or two settings changed (`checks/mpc_*.csv`):\n",
        "\n".join(lines) + "\n",
        "With the speed noise and Q back at the defaults and the rest of the fit kept, the MPC tracks again, more\n"
        f"tightly than the paper's (mean {g(back[1], 3)} m against {g(paper[1], 4)} m), and its score is "
        f"{g(back[3], 3)} s against the paper's {g(paper[3], 4)} s. Table I alone does not pin the speed noise and Q: the search raised them for the\n"
        "state-feedback cases' looseness and the estimation errors, which the MPC's row contradicts. A fit to\n"
        "Tables I and III together (one calibration file with all six scenarios) would have to trade the two.\n"])


def glider_section(i):
    if not have("table2", "summary.csv"):
        return ("## The glider\n\nNot run in this set (`GLIDER=0`): the glider's fit (Table II, "
                "`scenarios/calibration/table2.yaml`) and its Table III rows are left for a later run.\n")
    s = summary("table2")
    parts = ["## The glider: Table II fitted, Table III's glider rows out of sample\n",
             f"The same study for the gliding robotic fish: `scenarios/calibration/table2.yaml`, "
             f"{s['parameters']} parameters, {s['algorithm']}, {s['evaluations']} evaluations (stopped by "
             f"{s['stop_reason']}"
             + (f", capped at {i['glider_evaluations']} of the file's 150 for run time: `GLIDER_EVALUATIONS`"
                if i.get("glider_evaluations") else "")
             + f"), seeds {s['seeds']}, {minutes(wall('table2'))} of evaluations "
             f"(one took {median([num(e['wall_time_s']) for e in evaluations('table2')]):.1f} s, the median, on the "
             f"shared machine). Runs that failed: {s['runs_failed']} of {s['runs']}, left out of their cells' means.\n",
             parameters_table("table2") + "\n"]
    bound = at_bound("table2")
    if bound:
        parts.append("At a bound: " + ", ".join(bound) + ".\n")
    parts.append(f"D for the defaults: **{num(s['distance_start']):.4f}**; for the fit: **{num(s['distance_best']):.4f}** "
                 f"(evaluation {s['best_evaluation']}).\n")
    parts.append(cells_table("table2") + "\n")
    parts.append(GLIDER_READING())
    if have("table3_glider_calibrated", "summary.csv"):
        d, c = summary("table3_glider_defaults"), summary("table3_glider_calibrated")
        parts += ["### Table III's glider rows\n",
                  out_of_sample_table("table3_glider_defaults", "table3_glider_calibrated") + "\n",
                  "| | D, defaults | D, fitted settings |\n|---|---|---|",
                  f"| both rows | {num(d['distance_start']):.4f} | **{num(c['distance_start']):.4f}** |",
                  f"| observability MPC only (out of sample) | "
                  f"{partial_distance('table3_glider_defaults', 'glider_optimize'):.4f} | "
                  f"**{partial_distance('table3_glider_calibrated', 'glider_optimize'):.4f}** |\n",
                  GLIDER_OUT_OF_SAMPLE_READING()]
    return "\n".join(parts)


def GLIDER_READING():
    per_case = ["| case | D, defaults | D, fit |", "|---|---|---|"]
    for suffix in ("state_nocbf", "output_nocbf", "state_cbf", "output_cbf"):
        per_case.append(f"| {case_name(suffix)} | {partial_distance('table2', suffix, 'start'):.3f} | "
                        f"{partial_distance('table2', suffix, 'best'):.3f} |")
    on_max = cell("table2", "output_nocbf", "est_err_max_m")
    on_paper = cell("table2", "output_nocbf", "est_err_max_m", "paper")
    out = ["Per case:\n", "\n".join(per_case) + "\n"]
    s2, s1 = summary("table2"), summary("table1")
    drop2 = 1 - num(s2["distance_best"]) / num(s2["distance_start"])
    drop1 = 1 - num(s1["distance_best"]) / num(s1["distance_start"])
    ratios = [cell("table2", "output_nocbf", k, "paper") / cell("table2", "output_nocbf", k)
              for k in ("est_err_max_m", "est_err_mean_m", "track_err_max_m", "track_err_mean_m")]
    est_max = [cell("table2", x, "est_err_max_m") for x in ("state_nocbf", "state_cbf", "output_cbf")]
    paper_max = [cell("table2", x, "est_err_max_m", "paper") for x in ("state_nocbf", "state_cbf", "output_cbf")]
    text = (f"The fit lowers the glider's distance by {100 * drop2:.0f} % (the unicycle's: {100 * drop1:.0f} %), and "
            "not by making the failed\ncolumn fail: output feedback without the barrier has a maximum estimation "
            f"error of {g(on_max, 3)} m at the fit against the\npaper's {g(on_paper, 4)} m, and its four error cells "
            f"stay a factor of {min(ratios):.1f} to {max(ratios):.1f} below the paper's. The search pushed the\n"
            f"range noise to {g(fitted_best_of('table2', 'noise.range_std'), 3)} m and the initial error to "
            f"{g(fitted_best_of('table2', 'offset_scale'), 3)} times today's, towards a runaway, and\npaid with the "
            f"estimation maxima of the cases that track ({g(min(est_max), 3)} to {g(max(est_max), 3)} m against the "
            f"paper's {g(min(paper_max), 3)}-{g(max(paper_max), 3)} m),\nthe unicycle's trade-off again. "
            "docs/model/settings.md (\"Reference values\") found why the glider does not run\naway when the "
            "settings were fixed: it cannot stop on the target, each pass overshoots and swings the\nline of sight "
            "by about 180°, and the range-only EKF converges within one pass.")
    if have("table2_brisk_point", "summary.csv"):
        b = summary("table2_brisk_point")
        text += (" The brisk-tracker variant\n(`scenarios/paper/table2_brisk/`: lookahead 1 m, course gain 0.8, range "
                 "noise 0.5 m, twice the initial error,\nγ = 1), which does run away on some seeds, is a point of the "
                 "same space; evaluated as one\n(`scenarios/calibration/table2_brisk_point.yaml`) its distance is "
                 f"{num(b['distance_start']):.4f}, against the fit's {num(summary('table2')['distance_best']):.4f}: "
                 + ("a runaway on some seeds\ncosts the other cells more than it gains in the failed column." if
                    num(b["distance_start"]) > num(summary("table2")["distance_best"]) else
                    "better than the fit, which the local search from the\ndefaults did not reach within its budget."))
    text += (" The glider's far cells were not checked by runs of their own\nin this study; the model and the "
             "baseline controller are our reconstructions (docs/model/glider.md), and the\nsearch could not "
             "reach what they leave out.\n")
    out.append(text)
    return "\n".join(out)


def GLIDER_OUT_OF_SAMPLE_READING():
    d = partial_distance("table3_glider_defaults", "glider_optimize")
    c = partial_distance("table3_glider_calibrated", "glider_optimize")
    return (f"The glider's observability MPC (out of sample) moves {'nearer to' if c < d else 'farther from'} the "
            f"paper's row under the fitted settings (D {d:.3f} → {c:.3f}).\n")


def missing_section(i):
    return "\n".join(["## What this does not do\n", MISSING()])


def MISSING():
    i = info()
    heading = fitted_best("noise.heading_std")
    start_heading = next(num(p["start"]) for p in rows("table1", "best.csv") if p["key"] == "noise.heading_std")
    items = [
        "- **A local search from the defaults.** Subplex found a better point, not the best one: the distance\n"
        "  was still falling slowly at the end of the budget (the convergence table), and a rough objective has\n"
        "  other minima. Restarts from other points, or a global method, were not tried.",
        "- **Settings not searched.** The target's shape and size (its amplitudes; only its period was searched),\n"
        "  the initial relative position (fixed by the paper's √10 m maximum tracking error), the one-step\n"
        "  MPC's numerical settings (its grid, tolerance and line search decide only how exactly its optimum is\n"
        "  found), the observability MPC's horizon and β (Table III is out of sample), and for the glider the\n"
        "  model's own parameters and every gain of the baseline controller but the two horizontal ones.",
        "- **Twenty seeds.** Each point is a mean over seeds 1-20, so the fit is partly a fit to their noise; the\n"
        "  check on seeds 21-40 above measures how much.",
    ]
    if heading == start_heading:
        items.append(
            f"- **The heading noise never moved** from its start ({g(heading)} rad): the search's steps along it did\n"
            "  not lower the distance, and Subplex spent its budget on the other coordinates.")
    if i.get("glider", "1") != "1" or not have("table2", "summary.csv"):
        items.append("- **The glider was not fitted in this run** (`GLIDER=0`).")
    elif i.get("glider_evaluations"):
        ev = [num(e["distance"]) for e in evaluations("table2")]
        last = min(ev) - min(ev[:-20]) if len(ev) > 20 else math.nan
        items.append(
            f"- **The glider's fit was cut short** at {len(ev)} of its file's 150 evaluations for run time; over its\n"
            f"  last 20 the least distance fell by {-last:.3f}"
            + (", so a longer search would likely find more" if -last > 1e-3 else ", it had stalled")
            + " (`calibrate --resume` continues it from its log).")
    if have("table2", "summary.csv") and not have("table3_glider_calibrated", "summary.csv"):
        items.append("- **Table III's glider rows were not evaluated in this run.**")
    items.append(
        "- **The paper's table is one run per case; ours are means over seeds.** Where one run's value is far from\n"
        "  the mean over seeds (the minima, the failed column), no setting can bring the mean to it.")
    return "\n".join(items) + "\n"


def main():
    check = "--check" in sys.argv[1:]
    try:
        text = render()
    except RenderError as e:
        print(f"render-calibration: {e}", file=sys.stderr)
        sys.exit(1)
    old = open(PAGE, encoding="utf-8").read() if os.path.exists(PAGE) else None
    if old == text:
        return
    if check:
        print("render-calibration: docs/results/calibration.md is out of date (run scripts/render-calibration.py)",
              file=sys.stderr)
        sys.exit(1)
    with open(PAGE + ".tmp", "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(PAGE + ".tmp", PAGE)
    print("wrote docs/results/calibration.md")


if __name__ == "__main__":
    main()
