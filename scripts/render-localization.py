#!/usr/bin/env python3
"""Renders docs/results/localization.md and docs/localization_paths.png from the data of
scripts/localization-study.sh.

Every number on the page is read from docs/results/data/localization/ (the files `obs_track
table`, `run` and `bench` wrote, reduced there by scripts/localization-study.sh, with RUN_INFO:
date, commit, machine, load) or from scenarios/localization/reference.csv (the setup's own
figure). The prose that explains a result was written for the result it explains: where it
states a mechanism or a direction (a claim that falls, a gate that rejects true ranges), the
renderer checks that the data still show it and refuses to render otherwise, so a rerun that
changes the picture asks for new prose instead of printing stale reasons.

Usage: render-localization.py [--check]
With --check nothing is written: exit code 1 when the page differs from its rendering or the
figure is missing (ctest: docs_localization_current). The figure is drawn by matplotlib (Agg)
without --check only; its bytes depend on the matplotlib version, so the check does not compare
them.
"""
import csv
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "docs", "results", "data", "localization")
PAGE = os.path.join(ROOT, "docs", "results", "localization.md")
FIGURE = os.path.join(ROOT, "docs", "localization_paths.png")
REFERENCE = os.path.join(ROOT, "scenarios", "localization", "reference.csv")

# A run that "never converges": its E_loc at the end of the run above this (m). A choice of the
# page, stated on it; the largest final error is printed beside the count.
NOT_CONVERGED_M = 5.0
# A run "lost for good": its final E_loc above this (m), the scale of the arena (the target swims
# about 135 m in a run); the failures below it end a few metres off.
LOST_M = 100.0
CASES = ["state_nocbf", "output_nocbf", "state_cbf", "output_cbf"]
CASE_SHORT = {"state_nocbf": "SN", "output_nocbf": "ON", "state_cbf": "SC", "output_cbf": "OC"}
CLAIMS = ["C1", "C2", "C3", "C4", "C5"]


class RenderError(Exception):
    pass


def path(name):
    p = os.path.join(DATA, name)
    if not os.path.exists(p):
        raise RenderError(f"docs/results/data/localization/{name}: no such file (run scripts/localization-study.sh)")
    return p


def rows(name):
    with open(path(name), newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def text(name):
    with open(path(name), encoding="utf-8") as f:
        return f.read()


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


def mean(v):
    return sum(v) / len(v)


def std(v):
    m = mean(v)
    return math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))


def percentile(v, q):
    """Linear interpolation between order statistics (numpy's default)."""
    s = sorted(v)
    h = (len(s) - 1) * q / 100
    lo = math.floor(h)
    hi = min(lo + 1, len(s) - 1)
    return s[lo] + (h - lo) * (s[hi] - s[lo])


def median(v):
    return percentile(v, 50)


def minutes(seconds):
    seconds = int(round(seconds))
    return f"{seconds // 60} min {seconds % 60:02d} s"


def f3(x):
    return f"{x:.3f}"


def fnum(x):
    """A setting as written: 2 rather than 2.0."""
    x = num(x)
    return f"{x:g}"


def settings():
    out = {}
    for r in rows("settings.csv"):
        out[(r["case"], r["key"])] = r["value"]
    return out


def setting(s, case, key):
    if (case, key) not in s:
        raise RenderError(f"settings.csv: no {case} {key}")
    return s[(case, key)]


def reference():
    with open(REFERENCE, newline="", encoding="utf-8") as f:
        for r in csv.DictReader(f):
            if r["quantity"] == "target_err_mean_m":
                return num(r["value"]), r["source"]
    raise RenderError("scenarios/localization/reference.csv: no row target_err_mean_m")


def one_runs():
    rs = rows("one_tracker_runs.csv")
    if [int(r["seed"]) for r in rs] != list(range(1, 101)):
        raise RenderError("one_tracker_runs.csv: not one row per seed 1-100")
    return rs


def column(rs, key):
    return [num(r[key]) for r in rs]


# ---------------------------------------------------------------------------------------------
# The one-tracker case.

def statistics_table(rs):
    out = ["| quantity | mean | std | 5 % | 50 % | 95 % | min | max |", "|---|---|---|---|---|---|---|---|"]
    label = {
        "target_err_mean_m": "mean E_loc over t ≥ settle time, `target_err_mean_m` (m)",
        "target_err_final_m": "final E_loc, `target_err_final_m` (m)",
        "pursuit_err_mean_m": "mean pursuit error, `pursuit_err_mean_m` (m)",
    }
    for key, name in label.items():
        v = column(rs, key)
        out.append(f"| {name} | **{f3(mean(v))}** | {f3(std(v))} | {f3(percentile(v, 5))} | {f3(median(v))} | "
                   f"{f3(percentile(v, 95))} | {f3(min(v))} | {f3(max(v))} |")
    return "\n".join(out)


def cross_check(rs):
    """The per-run rows against the table's own statistics, and seed 1's run against its row."""
    table = rows("one_tracker.csv")[0]
    for key in ("target_err_mean_m", "target_err_final_m", "pursuit_err_mean_m"):
        v = column(rs, key)
        for stat, ours in (("mean", mean(v)), ("std", std(v)), ("min", min(v)), ("max", max(v))):
            theirs = num(table[f"{key}_{stat}"])
            if abs(ours - theirs) > 1e-9 * max(1.0, abs(theirs)):
                raise RenderError(f"one_tracker.csv: {key}_{stat} {theirs} but the runs give {ours}")
    s1 = rows("seed1_summary.csv")[0]
    for key in ("target_err_mean_m", "target_err_final_m", "pursuit_err_mean_m"):
        if num(s1[key]) != num(rs[0][key]):
            raise RenderError(f"seed1_summary.csv: {key} differs from the table's seed 1")
    # The stored series (3 significant digits) end at each run's final error.
    series = load_series()
    for seed, r in enumerate(rs, 1):
        last, final = series["seeds"][seed - 1][-1], num(r["target_err_final_m"])
        if abs(last - final) > 5e-3 * max(abs(final), 1e-3):
            raise RenderError(f"target_err_series.csv: seed {seed} ends at {last}, its run's final error is {final}")


def load_series():
    with open(path("target_err_series.csv"), newline="", encoding="utf-8") as f:
        reader = csv.reader(f)
        head = next(reader)
        body = [[num(x) for x in r] for r in reader]
    if head[1:] != [f"seed_{s}" for s in range(1, 101)]:
        raise RenderError("target_err_series.csv: not one column per seed 1-100")
    t = [r[0] for r in body]
    seeds = [[r[k] for r in body] for k in range(1, len(head))]
    return {"t": t, "seeds": seeds}


def draw_figure(settle):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    p = rows("seed1_paths.csv")
    series = load_series()
    t = series["t"]
    per_t = list(zip(*series["seeds"]))
    m = [mean(v) for v in per_t]
    lo = [percentile(v, 5) for v in per_t]
    hi = [percentile(v, 95) for v in per_t]

    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 5.2), gridspec_kw={"width_ratios": [1, 1.25]})
    x, y = column(p, "x"), column(p, "y")
    tx, ty = column(p, "target_x"), column(p, "target_y")
    ex, ey = column(p, "est_q_x"), column(p, "est_q_y")
    a.plot(x, y, color="tab:blue", lw=1.0, label="tracker")
    a.plot(tx, ty, color="black", lw=1.6, label="target (true)")
    a.plot(ex, ey, color="tab:red", lw=1.0, ls="--", label="target (estimated)")
    for (px, py), c in (((x[0], y[0]), "tab:blue"), ((tx[0], ty[0]), "black"), ((ex[0], ey[0]), "tab:red")):
        a.plot([px], [py], "o", color=c, ms=5)
    a.set_aspect("equal", adjustable="datalim")
    a.set_xlabel("x (m)")
    a.set_ylabel("y (m)")
    a.set_title("Seed 1: paths (dots: t = 0, after the first ping)")
    a.grid(alpha=0.3)
    a.legend(loc="lower right", fontsize=9)

    b.fill_between(t, lo, hi, color="tab:red", alpha=0.25, lw=0, label="5-95 % over 100 seeds")
    b.plot(t, m, color="tab:red", lw=1.6, label="mean over 100 seeds")
    b.plot(t, series["seeds"][0], color="black", lw=0.7, alpha=0.7, label="seed 1")
    b.axvline(settle, color="gray", ls=":", lw=1.2)
    b.set_yscale("log")
    floor = min(min(lo), min(series["seeds"][0])) / 2.5
    b.set_ylim(bottom=floor)
    b.text(settle + 4, floor * 1.15, f"t = {settle:g} s: E_loc averaged from here on", fontsize=9, color="dimgray",
           va="bottom")
    b.set_xlabel("t (s)")
    b.set_ylabel("E_loc = ‖x_t − x̂_t‖ (m, position and velocity)")
    b.set_title("Localization error over time")
    b.grid(alpha=0.3, which="both")
    b.legend(loc="upper right", fontsize=9)
    fig.suptitle("One tracker localizing and pursuing a target from range (scenarios/localization/one_tracker.yaml)",
                 fontsize=11)
    fig.tight_layout()
    fig.savefig(FIGURE + ".tmp.png", dpi=110, metadata={"Software": None})
    plt.close(fig)
    os.replace(FIGURE + ".tmp.png", FIGURE)


def one_tracker_section(s, rs):
    ref, source = reference()
    te = column(rs, "target_err_mean_m")
    final = column(rs, "target_err_final_m")
    s1 = te[0]
    m20 = mean(te[:20])
    rank = sum(1 for v in te if v < s1)
    settle = num(setting(s, "one_tracker", "scores.settle_time"))
    nis, nees = column(rs, "nis_mean"), column(rs, "nees_mean")
    r_ratio = num(setting(s, "one_tracker", "estimation.target_cv.range_variance")) / \
        num(setting(s, "one_tracker", "noise.range_std")) ** 2
    not_conv = sum(1 for v in final if v > NOT_CONVERGED_M)
    out = ["## The one-tracker case over 100 seeds\n",
           f"Seeds 1-100 (`obs_track table ... --seeds 1-100 --runs`; `one_tracker_runs.csv`). The 5/50/95 % columns "
           "are percentiles over\nthe 100 runs (linear interpolation); std is the sample standard deviation.\n",
           statistics_table(rs) + "\n"]
    text = (f"**Orientation.** {source[:1].upper() + source[1:]} gives a mean E_loc of about **{ref:g} m**. Ours: seed "
            f"1 gives **{f3(s1)} m**, seeds 1-20 a mean of **{f3(m20)} m** ({100 * (m20 / ref - 1):+.0f} % from "
            f"{ref:g} m), seeds 1-100 **{f3(mean(te))} ± {f3(std(te))} m** ({100 * (mean(te) / ref - 1):+.0f} %). "
            f"Our seed 1 lies above {rank} of the 100 seeds; the two codes\ndraw different noise for their \"seed 1\", "
            "so only the distributions compare. ")
    text += (f"{'No' if not_conv == 0 else not_conv} run{'' if not_conv <= 1 else 's'} ended with an E_loc above "
             f"{NOT_CONVERGED_M:g} m; the largest final error is {f3(max(final))} m.\n")
    out.append(text)
    nees_lo, nees_hi = num(rs[0]["nees_band_low"]), num(rs[0]["nees_band_high"])
    honest = ("below its band: P is pessimistic, larger than the error it describes, as an inflated R makes it"
              if mean(nees) < nees_lo else
              "above its band: P is optimistic, smaller than the error it describes" if mean(nees) > nees_hi else
              "within its band: P describes the error honestly")
    out.append(
        f"**Consistency.** The filter assumes a range variance {r_ratio:g} times the true one, so its NIS sits far "
        f"below its band by\ndesign: mean NIS {f3(mean(nis))} over the runs against [{f3(num(rs[0]['nis_band_low']))}, "
        f"{f3(num(rs[0]['nis_band_high']))}] (seed 1's band; every run has\n{fnum(rs[0]['range_pings'])} pings). "
        f"The NEES of the 4-dimensional state, {f3(mean(nees))} on average against [{f3(nees_lo)}, {f3(nees_hi)}], "
        f"is\n{honest}.\n")
    out.append("![One tracker: seed 1's paths and E_loc over 100 seeds](../localization_paths.png)\n")
    series = load_series()
    at_settle = [v[series["t"].index(settle)] for v in series["seeds"]]
    out.append(
        f"*Figure (`docs/localization_paths.png`): left, seed 1: the tracker's path, the target's and the estimated "
        f"target's, from\nthe initial guess to a circle of {fnum(setting(s, 'one_tracker', 'controller.pursuit_circle.radius'))} "
        "m about the estimate. Right: E_loc over time, the mean and the 5-95 % band over\nthe 100 seeds (sampled "
        f"every second) and seed 1; at t = {settle:g} s, where `target_err_mean_m`'s average starts, the band spans\n"
        f"{percentile(at_settle, 5):.2f}-{percentile(at_settle, 95):.2f} m.*\n")
    return "\n".join(out)


# ---------------------------------------------------------------------------------------------
# Study (a): Table I's claims as the link degrades.

def study_a_conditions():
    """The conditions in the script's order: (condition, family, value, model)."""
    seen = []
    for r in rows("study_a_cases.csv"):
        key = (r["condition"], r["family"], r["value"], r["dropout_model"], r["burst_length"])
        if key not in seen:
            seen.append(key)
    return seen


def claims_of(condition):
    rs = [r for r in rows("study_a_claims.csv") if r["condition"] == condition]
    return {c: sum(int(r[c]) for r in rs) for c in CLAIMS}, len(rs), {r["seed"]: tuple(r[c] for c in CLAIMS) for r in rs}


def case_row(condition, case):
    for r in rows("study_a_cases.csv"):
        if r["condition"] == condition and r["case"] == case:
            return r
    raise RenderError(f"study_a_cases.csv: no {condition} {case}")


def condition_label(family, value, model, burst, s):
    if family == "period":
        dt = num(setting(s, "table1_output_cbf", "simulation.dt"))
        return f"range every {fnum(value)} s" + (" (every sample)" if abs(num(value) - dt) < 1e-12 else "")
    return f"loss {fnum(value)}, {model}" + (f" (mean burst {fnum(burst)})" if model == "bursty" else "")


def ranges_kept(condition):
    r = case_row(condition, "output_cbf")
    return num(r["range_pings_mean"]) - num(r["range_dropped_mean"])


def study_a_section(s):
    conds = study_a_conditions()
    out = ["## Study (a): the paper's claims as the ranges thin out\n"]
    bursts = sorted({c[4] for c in conds if c[3] == "bursty"})
    if len(bursts) != 1:
        raise RenderError("study (a): not one burst length")
    dt = num(setting(s, "table1_output_cbf", "simulation.dt"))
    dur = num(setting(s, "table1_output_cbf", "simulation.duration"))
    out.append(
        "The paper's problem (the tracker estimates its own position; [table1.md](table1.md)): Table I's four cases "
        f"(unicycle,\n{dur:g} s at dt {dt:g} s, a range every sample by default) over seeds 1-100, with the paper's "
        "claims C1-C5 checked per\nseed ([docs/model/claims.md](../model/claims.md): C1 output feedback without the "
        "barrier fails, C2 output feedback with\nthe barrier behaves like state feedback with it, C3 the barrier "
        "raises the observability score, C4 state feedback\nwithout the barrier tracks best, C5 OC estimates at "
        "least as well as SN), as the range period grows (`ranging.period`)\nand as pings are lost "
        f"(`ranging.dropout`, independent or bursty with `ranging.burst_length: {fnum(bursts[0])}`, at the default "
        "period).\n")
    head = "| link | ranges per run | " + " | ".join(CLAIMS) + " |"
    table = [head, "|---" * (2 + len(CLAIMS)) + "|"]
    counts = {}
    for cond, family, value, model, burst in conds:
        c, n, per_seed = claims_of(cond)
        counts[cond] = (c, n, per_seed)
        table.append(f"| {condition_label(family, value, model, burst, s)} | {ranges_kept(cond):.0f} | "
                     + " | ".join(f"{c[k]}/{n}" for k in CLAIMS) + " |")
    out.append("Claims passed, of the seeds on which all four cases ran (`study_a_claims.csv`); ranges per run: "
               "the mean number that\nreached the estimator (pings less losses):\n")
    out.append("\n".join(table) + "\n")
    table = ["| link | mean est. error SN / ON / SC / OC (m) | mean tracking error SN / ON / SC / OC (m) |",
             "|---|---|---|"]
    for cond, family, value, model, burst in conds:
        est = " / ".join(f"{num(case_row(cond, k)['est_err_mean_m_mean']):.3f}" for k in CASES)
        trk = " / ".join(f"{num(case_row(cond, k)['track_err_mean_m_mean']):.3f}" for k in CASES)
        table.append(f"| {condition_label(family, value, model, burst, s)} | {est} | {trk} |")
    out.append("The four cases' means over the seeds of `est_err_mean_m` and `track_err_mean_m` "
               "(`study_a_cases.csv`):\n")
    out.append("\n".join(table) + "\n")
    out.append(study_a_reading(s, conds, counts))
    return "\n".join(out)


def study_a_reading(s, conds, counts):
    periods = [c for c in conds if c[1] == "period"]
    drops = [c for c in conds if c[1] == "dropout"]
    default = next(c[0] for c in drops if num(c[2]) == 0 and c[3] == "independent")
    every = next(c[0] for c in periods if abs(num(c[2]) - num(setting(s, "table1_output_cbf", "simulation.dt"))) < 1e-12)
    sparse = max(periods, key=lambda c: num(c[2]))[0]
    sparse_p = max(num(c[2]) for c in periods)
    n = counts[default][1]
    checks = []
    # The sanity checks the reading rests on.
    if counts[every][2] != counts[default][2]:
        raise RenderError("study (a): a range every sample by its period gives other claims than the default")
    bursty0 = [c[0] for c in drops if num(c[2]) == 0 and c[3] == "bursty"]
    if bursty0 and counts[bursty0[0]][2] != counts[default][2]:
        raise RenderError("study (a): the bursty chain at loss 0 gives other claims than no loss")
    sn_track = {num(case_row(c[0], "state_nocbf")["track_err_mean_m_mean"]) for c in conds}
    sc_track = {num(case_row(c[0], "state_cbf")["track_err_mean_m_mean"]) for c in conds}
    if len(sn_track) != 1 or len(sc_track) != 1:
        raise RenderError("study (a): state feedback's tracking error moves with the link (the reading says it cannot)")
    checks.append(
        f"Three checks first: a period of one sample gives, seed by seed, the claims of the default (a range at "
        f"every\nsample); the bursty chain at loss 0 loses nothing; and state feedback's mean tracking error is the "
        f"same in every\nrow (SN {sn_track.pop():.3f} m, SC {sc_track.pop():.3f} m), since state feedback steers on "
        "the truth and the estimator only runs\nbeside it.\n")

    c_def, c_sp = counts[default][0], counts[sparse][0]
    on = lambda c, k: num(case_row(c, "output_nocbf")[k])
    oc = lambda c, k: num(case_row(c, "output_cbf")[k])
    sc = lambda c, k: num(case_row(c, "state_cbf")[k])
    # The reading below: C2 and C1 fall with the period, OC drifts from SC, ON's estimate errs less.
    if not (c_sp["C2"] < c_def["C2"] and c_sp["C1"] < c_def["C1"]):
        raise RenderError("study (a): C1 and C2 no longer fall as the period grows: rewrite the reading")
    oc_growth = oc(sparse, "est_err_mean_m_mean") / oc(default, "est_err_mean_m_mean")
    sc_growth = sc(sparse, "est_err_mean_m_mean") / sc(default, "est_err_mean_m_mean")
    if not oc_growth > sc_growth or not on(sparse, "est_err_mean_m_mean") < on(default, "est_err_mean_m_mean"):
        raise RenderError("study (a): OC's estimate no longer degrades faster than SC's, or ON's no longer improves")
    checks.append(
        f"**The period.** From a range every sample to one every {sparse_p:g} s "
        f"({ranges_kept(default):.0f} → {ranges_kept(sparse):.0f} ranges a run) C2 passes on "
        f"{c_def['C2']} → **{c_sp['C2']}** of {n} seeds and C1 on {c_def['C1']} → **{c_sp['C1']}**; C4 holds on "
        f"{c_def['C4']} → {c_sp['C4']}. C2 falls because output feedback\nsteers on an estimate that is now "
        f"corrected every {sparse_p:g} s, state feedback on the truth: OC's mean estimation error\ngrows "
        f"{oc_growth:.1f}-fold ({oc(default, 'est_err_mean_m_mean'):.3f} → {oc(sparse, 'est_err_mean_m_mean'):.3f} m), "
        f"SC's only {sc_growth:.1f}-fold, and OC's mean tracking error rises from "
        f"{oc(default, 'track_err_mean_m_mean'):.3f} to\n{oc(sparse, 'track_err_mean_m_mean'):.3f} m against SC's "
        f"{sc(default, 'track_err_mean_m_mean'):.3f} m, past C2's 1.5× on more seeds. C1 is the claim that output "
        "feedback *without* the\nbarrier fails, and it fails less with sparse ranges: ON's mean estimation error "
        f"falls from {on(default, 'est_err_mean_m_mean'):.2f}\nto {on(sparse, 'est_err_mean_m_mean'):.2f} m and its "
        f"mean tracking error from {on(default, 'track_err_mean_m_mean'):.2f} to "
        f"{on(sparse, 'track_err_mean_m_mean'):.2f} m. Why the unobservable approach\nruns away less when it is "
        "corrected less often is not measured here; one reading, untested, is that each range\nupdate taken while "
        "the estimate sits near the target pushes it along a line of sight the filter has wrong, and\nfewer updates "
        f"push it less. C3 (observability scores min(SC, OC) > SN > ON) falls with C1 ({c_def['C3']} → "
        f"{c_sp['C3']}); C5, expected\nto fail with a physical range sensor (claims.md), passes on at most "
        f"{max(counts[c[0]][0]['C5'] for c in periods)} of {n} in any period row.\n")

    # Losses.
    lossy = [c for c in drops if num(c[2]) > 0]
    top = max(num(c[2]) for c in lossy)
    c2 = [counts[c[0]][0]["C2"] for c in lossy]
    half = [c for c in lossy if num(c[2]) == top]
    p1 = [c for c in periods if num(c[2]) == 1]
    dev2 = max(abs(v - c_def["C2"]) for v in c2)
    sd = lambda k: math.sqrt(n * (c_def[k] / n) * (1 - c_def[k] / n))
    if dev2 > 2 * sd("C2") + 1:
        raise RenderError("study (a): the losses now move C2 beyond its seed noise: rewrite the reading")
    if not all(on(c[0], "est_err_mean_m_mean") < on(default, "est_err_mean_m_mean") for c in half):
        raise RenderError("study (a): ON's estimate no longer errs less with half the pings lost: rewrite the reading")
    kept_half = min(ranges_kept(c[0]) for c in half)
    dt = num(setting(s, "table1_output_cbf", "simulation.dt"))
    burst = num(next(c[4] for c in drops if c[3] == "bursty"))
    c1_half = ", ".join(f"{counts[c[0]][0]['C1']} ({c[3]})" for c in half)
    on_half = " and ".join(f"{on(c[0], 'est_err_mean_m_mean'):.2f} m ({c[3]})" for c in half)
    text = (f"**Losses.** Losing up to {top:g} of the pings, independently or in bursts, moves C2 by at most {dev2} "
            f"seed{'s' if dev2 != 1 else ''}\n(it passes on {min(c2)}-{max(c2)} of {n}; a binomial standard deviation "
            f"at its rate is {sd('C2'):.1f} seeds). C1 goes from {c_def['C1']} with no loss to\n{c1_half} with "
            f"{top:g} lost ({sd('C1'):.1f} seeds a standard deviation), the period's direction, smaller: ON's mean "
            f"estimation\nerror falls from {on(default, 'est_err_mean_m_mean'):.2f} to {on_half}. Half the pings "
            f"lost at dt {dt:g} s still leave about {kept_half:.0f} ranges a run")
    if p1:
        text += (f",\nmore than a {fnum(p1[0][2])} s period gives ({ranges_kept(p1[0][0]):.0f}, C2 on "
                 f"{counts[p1[0][0]][0]['C2']} of {n})")
    text += (f"; a burst of mean {burst:g} lost pings is a gap of about {burst * dt:g} s at this rate. "
             "Longer gaps are\nthe period rows' regime.\n")
    checks.append(text)
    return "\n".join(checks)


# ---------------------------------------------------------------------------------------------
# Study (b): multipath returns and the robust update, one tracker.

def study_b():
    out = {}
    for r in rows("study_b_runs.csv"):
        out.setdefault((r["outlier"], r["update"]), []).append(r)
    for key, rs in out.items():
        if len(rs) != 100:
            raise RenderError(f"study_b_runs.csv: {key}: {len(rs)} runs, not 100")
    return out


def update_labels():
    """The updates' names with their settings, from study_b_tables.csv; one setting per update."""
    labels = {}
    for r in rows("study_b_tables.csv"):
        gp, hk = num(r["gate_probability"]), num(r["huber_threshold"])
        name = " + ".join(([f"gate ({gp:g})"] if gp > 0 else []) + ([f"Huber ({hk:g})"] if hk > 0 else [])) or "plain"
        if labels.setdefault(r["update"], name) != name:
            raise RenderError(f"study_b_tables.csv: update {r['update']} with two settings")
        if r["runs_failed"] != "0":
            raise RenderError(f"study_b_tables.csv: {r['outlier']} {r['update']}: {r['runs_failed']} runs failed")
    return labels


def study_b_section(s, rs_one):
    b = study_b()
    labels = update_labels()
    gp = next(num(r["gate_probability"]) for r in rows("study_b_tables.csv") if r["update"] == "gate")
    hk = next(num(r["huber_threshold"]) for r in rows("study_b_tables.csv") if r["update"] == "gate_huber")
    outliers = list(dict.fromkeys(k[0] for k in b))
    bias = num(setting(s, "one_tracker", "ranging.outlier_bias"))
    model = setting(s, "one_tracker", "ranging.outlier_model")
    out = ["## Study (b): multipath returns and the robust update\n"]
    out.append(
        f"The one-tracker case, seeds 1-100, with a share `ranging.outlier` of the pings replaced by a multipath "
        f"return (the\ndefault `{model}` model: the true range plus an exponential excess path of mean {bias:g} m), "
        f"each with the plain update, the\nchi-square gate (`estimation.gate_probability: {gp:g}`) and the gate "
        f"plus the Huber weight\n(`estimation.huber_threshold: {hk:g}`) "
        "([estimation.md](../model/estimation.md#ranges-as-an-acoustic-link)). A run *never converges* when its\n"
        f"final E_loc is above {NOT_CONVERGED_M:g} m (`target_err_final_m`); the largest final error is beside the "
        f"count, and the runs *lost* for good (final E_loc above {LOST_M:g} m). Outliers and rejections are\nmeans per "
        "run (of the pings per run in the last column); a rejection "
        "is any range the gate left out, corrupted or not.\n")
    table = [f"| multipath share | update | mean E_loc (m) | median E_loc (m) | never converge (final > {NOT_CONVERGED_M:g} m) "
             f"| lost (final > {LOST_M:g} m) | largest final E_loc (m) | outliers per run | rejected per run | pings per run |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    stats = {}
    for key, rs in b.items():
        te, fin = column(rs, "target_err_mean_m"), column(rs, "target_err_final_m")
        st = {"mean": mean(te), "median": median(te), "nc": sum(1 for v in fin if v > NOT_CONVERGED_M),
              "lost": sum(1 for v in fin if v > LOST_M),
              "max_final": max(fin), "out": mean(column(rs, "range_outliers")),
              "rej": mean(column(rs, "range_rejected")), "pings": mean(column(rs, "range_pings")), "runs": rs}
        stats[key] = st
        table.append(f"| {fnum(key[0])} | {labels[key[1]]} | {st['mean']:.3f} | {st['median']:.3f} | "
                     f"**{st['nc']}**/100 | {st['lost']}/100 | {st['max_final']:.2f} | {st['out']:.2f} | {st['rej']:.2f} | "
                     f"{st['pings']:.0f} |")
    out.append("\n".join(table) + "\n")
    out.append(study_b_reading(stats, outliers, rs_one, s, labels))
    return "\n".join(out)


def study_b_reading(st, outliers, rs_one, s, labels):
    o0, olo, ohi = outliers[0], outliers[1], outliers[-1]
    if num(o0) != 0:
        raise RenderError("study (b): the first multipath share is not 0")
    clean_plain, clean_gate, clean_huber = st[(o0, "plain")], st[(o0, "gate")], st[(o0, "gate_huber")]
    # The clean rows against the one-tracker case's own runs.
    if column(clean_plain["runs"], "target_err_mean_m") != column(rs_one, "target_err_mean_m"):
        raise RenderError("study (b): the clean plain rows differ from the one-tracker case's runs")
    gate_same = column(clean_gate["runs"], "target_err_mean_m") == column(clean_plain["runs"], "target_err_mean_m")
    diff = max(abs(a - b) for a, b in zip(column(clean_huber["runs"], "target_err_mean_m"),
                                          column(clean_plain["runs"], "target_err_mean_m")))
    variance = num(setting(s, "one_tracker", "estimation.target_cv.range_variance"))
    r_ratio = variance / num(setting(s, "one_tracker", "noise.range_std")) ** 2
    bias = num(setting(s, "one_tracker", "ranging.outlier_bias"))
    parts = []
    text = f"**Clean ranges.** The gate rejects {clean_gate['rej']:.0f} ranges a run and "
    text += ("leaves every run, seed by seed, as the plain update leaves it" if gate_same else "changes some runs")
    text += (f"; the Huber weight on top moves a run's mean E_loc by at most {diff:.1g} m. With the range variance "
             f"assumed\n{r_ratio:g} times the true one, ")
    text += ("no true range fell outside the gate: the robust update costs nothing here.\n" if clean_gate["rej"] == 0
             else "a few true ranges fall outside the gate all the same.\n")
    parts.append(text)
    lo_plain, lo_gate, lo_huber = st[(olo, "plain")], st[(olo, "gate")], st[(olo, "gate_huber")]
    if not (lo_plain["nc"] > lo_gate["nc"] >= lo_huber["nc"] and lo_gate["mean"] < lo_plain["mean"]):
        raise RenderError("study (b): the gate no longer rescues the low multipath share: rewrite the reading")
    parts.append(
        f"**One return in {1 / num(olo):.0f}.** With the plain update **{lo_plain['nc']}** of 100 runs never converge "
        f"(mean E_loc {lo_plain['mean']:.1f} m, median\n{lo_plain['median']:.2f} m): it takes each return at full "
        f"weight, an excess of mean {bias:g} m against an assumed σ of {math.sqrt(variance):.1f} m. The gate\nrejects "
        f"{lo_gate['rej']:.1f} ranges a run of the {lo_gate['out']:.1f} corrupted (a short excess passes a 3 σ gate) "
        f"and brings the mean to {lo_gate['mean']:.3f} m,\n{lo_gate['nc']} run{'s' if lo_gate['nc'] != 1 else ''} "
        f"above {NOT_CONVERGED_M:g} m (largest final {lo_gate['max_final']:.2f} m); the Huber weight on top, which "
        f"shrinks the returns that pass,\nto {lo_huber['mean']:.3f} m with {lo_huber['nc']} (largest final "
        f"{lo_huber['max_final']:.2f} m). Clean, the mean is {clean_plain['mean']:.3f} m.\n")
    hi_plain, hi_gate, hi_huber = st[(ohi, "plain")], st[(ohi, "gate")], st[(ohi, "gate_huber")]
    gated = hi_gate["runs"] + hi_huber["runs"]
    fin = lambda r: num(r["target_err_final_m"])
    ratio = lambda r: num(r["range_rejected"]) / max(num(r["range_outliers"]), 1)
    off = [r for r in gated if NOT_CONVERGED_M < fin(r) <= LOST_M]
    lost = [r for r in gated if fin(r) > LOST_M]
    kept = [r for r in gated if fin(r) <= NOT_CONVERGED_M]
    locked = [r for r in lost if ratio(r) > 2]
    over_kept = sum(1 for r in kept if ratio(r) > 1)
    if not locked:
        raise RenderError("study (b): no lost gated run is a lock-out any more: rewrite the reading")
    text = (f"**One return in {1 / num(ohi):.0f}.** The plain update loses {hi_plain['nc']} of 100 runs "
            f"({hi_plain['lost']} beyond {LOST_M:g} m). The gate keeps {100 - hi_gate['nc']} within\n"
            f"{NOT_CONVERGED_M:g} m, the gate with Huber {100 - hi_huber['nc']}, and their medians ({hi_gate['median']:.2f} "
            f"and {hi_huber['median']:.2f} m) stay well above the clean {clean_plain['median']:.2f} m. Their\n"
            f"failures are of two kinds. {len(off)} of the {len(gated)} gated runs (both rows) end a few metres off (final "
            + (f"{min(map(fin, off)):.1f}-{max(map(fin, off)):.1f} m, mean E_loc\n"
               f"{min(num(r['target_err_mean_m']) for r in off):.1f}-{max(num(r['target_err_mean_m']) for r in off):.1f} m)"
               if off else "-")
            + f": degraded, not lost. {hi_gate['lost']} (gate) and {hi_huber['lost']} (gate + Huber) are lost for good "
            f"(final beyond\n{LOST_M:g} m); in {len(locked)} of these {len(lost)} the gate rejected "
            f"{min(map(ratio, locked)):.1f}-{max(map(ratio, locked)):.1f} times as many ranges as the link corrupted, "
            f"so it was\nrejecting true ones (of the {len(kept)} gated runs within {NOT_CONVERGED_M:g} m, {over_kept} "
            "rejected more than were corrupted). That\nis a lock-out: once returns have pulled the estimate away, the "
            "true range is the one that looks wrong, and a\ngate that trusts the estimate keeps it there; the gate "
            "here has no way back (a re-acquisition after a run of\nrejections, a robust re-initialisation).")
    rest = len(lost) - len(locked)
    if rest:
        text += (f" In the other {rest} lost run{'s' if rest != 1 else ''} the gate rejected fewer ranges than were "
                 "corrupted: the estimate was lost\nwith the ranges still taken, which this study does not explain.")
    parts.append(text + "\n")
    return "\n".join(parts)


# ---------------------------------------------------------------------------------------------
# Performance.

def study_c_section():
    """Study (c): the bearing-rate barrier on and off, and the second motion model."""
    by = {}
    for r in rows("study_c_runs.csv"):
        by.setdefault(r["case"], []).append(r)
    labels = [
        ("one_tracker", "the setup's pursuit (circling at 0.05 rad/s), no barrier"),
        ("one_tracker_bearing_rate", "the same with the bearing-rate barrier"),
        ("station_keeping", "the circle frozen (station keeping), no barrier"),
        ("station_keeping_bearing_rate", "station keeping with the bearing-rate barrier"),
        ("one_tracker_singer", "the setup's pursuit, the target's Singer-model EKF instead of the constant-velocity one"),
    ]
    out = ["## Study (c): the bearing-rate barrier, and a second motion model\n",
           "The bearing-rate barrier ([docs/model/barriers.md](../model/barriers.md#bearing-rate)) keeps the line of "
           "sight turning\n(|p_r x v_r| / ||p_r||^2 >= 0.02 rad/s, 3 s ahead). Its effect is measured where the "
           "nominal keeps the geometry\ninformative (the setup's pursuit) and where it does not (the circle frozen: "
           "the tracker holds a fixed bearing 30 m from the\nestimate). Seeds 1-100 each; \"diverged\": final E_loc "
           f"above {NOT_CONVERGED_M:g} m.\n",
           "| case | mean E_loc (m) | median E_loc (m) | diverged | filter active (median samples) | infeasible (median samples) |",
           "|---|---|---|---|---|---|"]
    stats = {}
    for case, label in labels:
        rs = by.get(case, [])
        if len(rs) != 100:
            raise RenderError(f"study_c_runs.csv: {case}: {len(rs)} runs, not 100")
        e = [num(r["target_err_mean_m"]) for r in rs]
        final = [num(r["target_err_final_m"]) for r in rs]
        diverged = sum(1 for f in final if f > NOT_CONVERGED_M)
        active = median([num(r["filter_active_steps"]) for r in rs])
        infeasible = median([num(r["filter_infeasible_steps"]) for r in rs])
        stats[case] = (mean(e), median(e), diverged)
        out.append(f"| {label} | {fnum(mean(e))} | {fnum(median(e))} | {diverged} of 100 | {active:.0f} | {infeasible:.0f} |")
    sk, skb = stats["station_keeping"], stats["station_keeping_bearing_rate"]
    one, oneb, singer = stats["one_tracker"], stats["one_tracker_bearing_rate"], stats["one_tracker_singer"]
    reading = ["", "**What it shows.**"]
    if skb[2] < sk[2]:
        reading.append(f"- With the circle frozen the target's velocity across the line of sight is unobservable, and "
                       f"{sk[2]} of 100 runs diverge; with the\n  barrier {skb[2]} do: it restores enough turning to "
                       f"localize the target in {100 - skb[2]} of 100 runs. It cannot be met on many samples\n  (the "
                       "heading, which decides whether any speed helps, moves only through the turn rate, and the "
                       "3 s\n  expansion of a turning path is only approximate), where the best-effort input is "
                       "applied, and where it\n  fails the run is as lost as without it.")
    else:
        raise RenderError("study (c): the barrier no longer lowers the station-keeping divergences; the prose needs a rewrite")
    reading.append(f"- On the setup's pursuit the barrier changes little (mean E_loc {fnum(one[0])} m without, "
                   f"{fnum(oneb[0])} m with): the circle already\n  turns the line of sight at 0.05 rad/s, above the "
                   "barrier's 0.02 rad/s.")
    if singer[0] >= one[0]:
        raise RenderError("study (c): the Singer model no longer beats the constant-velocity one; the prose needs a rewrite")
    reading.append(f"- The Singer model gives a lower mean E_loc than the constant-velocity model on the same runs "
                   f"({fnum(singer[0])} m against {fnum(one[0])} m):\n  the target's sway is a slowly varying "
                   "acceleration, which the Singer model carries and the constant-velocity model\n  absorbs as "
                   "process noise.")
    return "\n".join(out + reading) + "\n"


def bench_row(name):
    lines = [l for l in text(name).splitlines() if l.strip()]
    head = lines[0].split()
    for l in lines[1:]:
        f = l.split()
        if f and f[0].endswith(".yaml"):
            return dict(zip(head, f))
    raise RenderError(f"{name}: no row")


def performance_section(s, i):
    perf = rows("perf_runs.csv")
    cases = list(dict.fromkeys(p["case"] for p in perf))
    label = {"one_tracker": "one tracker", "table1_output_cbf": "Table I, output feedback with the barrier"}
    bench_file = {"one_tracker": "bench_one_tracker.txt", "table1_output_cbf": "bench_table1_output_cbf.txt"}
    out = ["## Performance\n"]
    runs = {c: [num(p["wall_s"]) for p in perf if p["case"] == c] for c in cases}
    if min(len(v) for v in runs.values()) < 5:
        raise RenderError("perf_runs.csv: fewer than 5 runs of a case")
    per_sim, per_sim_bench, per_sample = {}, {}, {}
    table = ["| case | scenario | simulated | dt | samples | whole process, median of runs | per simulated second "
             "| per sample | `bench` run, median of 5 | per simulated second |", "|---|---|---|---|---|---|---|---|---|---|"]
    for c in cases:
        p = [x for x in perf if x["case"] == c]
        dur, dt = num(p[0]["duration_s"]), num(p[0]["dt_s"])
        samples = round(dur / dt)
        med = median(runs[c])
        b = bench_row(bench_file[c])
        per_sim[c] = med / dur
        per_sample[c] = med / samples
        per_sim_bench[c] = num(b["run_ms"]) / 1000 / dur
        table.append(f"| {label.get(c, c)} | `{p[0]['scenario']}` | {dur:g} s | {dt:g} s | {samples} | "
                     f"{1000 * med:.1f} ms ({len(runs[c])} runs, {1000 * min(runs[c]):.1f}-{1000 * max(runs[c]):.1f}) | "
                     f"**{1e3 * per_sim[c]:.3f} ms** | {1e6 * per_sample[c]:.1f} µs | {num(b['run_ms']):.1f} ms | "
                     f"{1e3 * per_sim_bench[c]:.3f} ms |")
    ratio = per_sim["one_tracker"] / per_sim["table1_output_cbf"]
    ratio_bench = per_sim_bench["one_tracker"] / per_sim_bench["table1_output_cbf"]
    out.append(
        f"The whole process (`obs_track run SCENARIO -o DIR`, started and timed by bash's `EPOCHREALTIME`, the two "
        f"cases\ninterleaved, {i['perf_runs']} runs each), on the machine of this run at niceness {i['nice']} "
        f"(load average {i['load_before']} at the start of the study,\n{i['load_after']} at its end), beside "
        f"`obs_track bench SCENARIO --runs 5` (in-process, {i['bench']}; `bench_*.txt`). The\nwhole process "
        "includes starting the program, reading the scenario and writing its three files.\n")
    out.append("\n".join(table) + "\n")
    verdict = "within" if ratio <= 2 else "**not** within"
    b1, bt = bench_row(bench_file["one_tracker"]), bench_row(bench_file["table1_output_cbf"])
    sample_ratio = per_sample["one_tracker"] / per_sample["table1_output_cbf"]
    more = num(setting(s, "table1_output_cbf", "simulation.dt")) / num(setting(s, "one_tracker", "simulation.dt"))
    out.append(
        f"**The one-tracker run costs {ratio:.2f} times a Table I run per simulated second** (whole process; "
        f"{ratio_bench:.2f} by `bench`'s\nin-process medians): {verdict} the 2× asked of it. It takes {more:g} times "
        f"the samples per simulated second, each\n{sample_ratio:.2f} times as costly as a Table I sample: by `bench`, "
        f"{num(b1['cvode_st']):g} CVODE steps a sample against {num(bt['cvode_st']):g}, integration\n"
        f"{num(b1['integr_us']):g} µs against {num(bt['integr_us']):g} µs, control (nominal and filter) "
        f"{num(b1['control_us']):g} µs against {num(bt['control_us']):g} µs (no barrier, no one-step MPC).\n")
    for c in cases:
        out.append(f"`obs_track bench {bench_row(bench_file[c])['scenario']} --runs 5`:\n")
        out.append("```text\n" + text(bench_file[c]).rstrip("\n") + "\n```\n")
    return "\n".join(out)


# ---------------------------------------------------------------------------------------------

def golden(g):
    """RUN_INFO's seed-1 check against tests/golden/localization_seed1.csv, in words."""
    verdict, _, cols = g.partition(" in ")
    cols = ", ".join(f"`{c}`" for c in cols.split(", "))
    if verdict == "same":
        return (f"its seed 1 gives the {cols} of the commit's golden\n(`tests/golden/localization_seed1.csv`) to 1e-9 "
                "relative")
    return f"its seed 1 **differs** from the commit's golden (`tests/golden/localization_seed1.csv`) in {cols}"


def produced(i):
    where, _, version_sha = i["program"].partition(", ")
    given = where == "OBS_TRACK_BIN"
    how = "a prebuilt obs_track outside the tree, given by `OBS_TRACK_BIN`" if given else f"`{where}`"
    prefix = "OBS_TRACK_BIN=PATH/TO/obs_track " if given else (
        "" if where == "build/obs_track" else f"OBS_TRACK_BIN={where} ")
    return (
        f"Run of {i['date']} (commit `{i['commit']}`, {i['machine']}; load average {i['load_before']} at the start, "
        f"{i['load_after']} at the end,\nshared with other work), by `scripts/localization-study.sh` at niceness "
        f"{i['nice']} with `obs_track table -j {i['jobs']}`: {minutes(num(i['wall_time_s']))} of wall\ntime. The "
        f"program: {how} ({version_sha}); {golden(i['golden_seed1'])}. The data: `docs/results/data/localization/` "
        "(the one-tracker\ncase's table and per-run rows, E_loc every second per seed, seed 1's paths, the studies' "
        "per-seed claims and\nruns, the timings; `RUN_INFO`). To redo it, and to redraw this page and its figure "
        "from the data alone:\n\n```console\n"
        f"{prefix}JOBS={i['jobs']} nice -n {i['nice']} scripts/localization-study.sh\n"
        "/usr/bin/python3 scripts/render-localization.py\n```\n")


def case_section(s):
    g = lambda k: fnum(setting(s, "one_tracker", k))
    return (
        "The other side of range-only tracking ([docs/model/target-localization.md](../model/target-localization.md)): "
        "a tracker\nthat knows its own position ranges a target every "
        f"{g('ranging.period')} s (noise σ {g('noise.range_std')} m), estimates the target's position and\nvelocity "
        "with a constant-velocity EKF (`target_cv`, assumed range variance "
        f"{g('estimation.target_cv.range_variance')} m²) and pursues it on a\n{g('controller.pursuit_circle.radius')} m "
        "circle about the estimate (`pursuit_circle`): the Hung-Rego-Pascoal one-tracker setup,\n"
        f"`scenarios/localization/one_tracker.yaml`, {g('simulation.duration')} s at dt {g('simulation.dt')} s. "
        "E_loc = ‖x_t − x̂_t‖ over the target's position and\nvelocity; `target_err_mean_m` is its mean over t ≥ "
        f"{g('scores.settle_time')} s, the setup's figure of merit. Besides the case over 100 seeds,\nthis page holds "
        "two studies of the range link (`ranging`, [estimation.md](../model/estimation.md#ranges-as-an-acoustic-link)):\n"
        "(a) the paper's own Table I claims as the ranges thin out, (b) the one tracker under multipath returns with "
        "the\nrobust update; a study (c) of the bearing-rate barrier and of a second motion model; and the cost of a "
        "one-tracker run.\n")


def missing_section(s):
    bias = fnum(setting(s, "one_tracker", "ranging.outlier_bias"))
    return "\n".join([
        "## What this does not show\n",
        "- **The barrier's station-keeping case is a stress test**, not the setup's; a straight pursuit or a tracker "
        "that has\n  to stop would be others.",
        "- **Study (a) is the paper's problem, not the localization case.** The one tracker was not run at other "
        "periods or\n  loss rates here; its 2 s period is the setup's.",
        f"- **One multipath model** (`bias`, mean excess {bias} m) and one gate probability and Huber threshold; "
        "`uniform` returns,\n  other thresholds, and delays (`ranging.delay`) are not studied.",
        f"- **\"Never converges\" is a threshold** ({NOT_CONVERGED_M:g} m on the final E_loc) chosen for this page; "
        "the largest final error is\n  printed beside each count so that a run just across it shows.",
        "- **The setup's 0.6 m is one run of its authors' code**, not re-run here; its noise draws are not ours.",
        "- **100 seeds a condition**: a claim's count moves by a few seeds with the seeds alone (the binomial "
        "deviation in\n  study (a)).",
        "- **Timings are of a shared 2-core machine** at the load above; the ratio of the two cases, measured "
        "interleaved, is\n  steadier than either time.",
    ]) + "\n"


def render(draw):
    i = info()
    s = settings()
    rs = one_runs()
    cross_check(rs)
    settle = num(setting(s, "one_tracker", "scores.settle_time"))
    if draw:
        draw_figure(settle)
    parts = [
        "<!-- Generated by scripts/render-localization.py from docs/results/data/localization/ (the run of "
        f"{i['date']}); run scripts/localization-study.sh to redo the study, not this page. -->\n",
        "# Target localization and pursuit from range: one tracker\n",
        case_section(s),
        produced(i),
        one_tracker_section(s, rs),
        study_a_section(s),
        study_b_section(s, rs),
        study_c_section(),
        performance_section(s, i),
        missing_section(s),
    ]
    return "\n".join(parts)


def main():
    check = "--check" in sys.argv[1:]
    try:
        page = render(draw=not check)
    except RenderError as e:
        print(f"render-localization: {e}", file=sys.stderr)
        sys.exit(1)
    if check and not os.path.exists(FIGURE):
        print("render-localization: docs/localization_paths.png is missing (run scripts/render-localization.py)",
              file=sys.stderr)
        sys.exit(1)
    old = open(PAGE, encoding="utf-8").read() if os.path.exists(PAGE) else None
    if old == page:
        return
    if check:
        print("render-localization: docs/results/localization.md is out of date (run scripts/render-localization.py)",
              file=sys.stderr)
        sys.exit(1)
    with open(PAGE + ".tmp", "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(PAGE + ".tmp", PAGE)
    print("wrote docs/results/localization.md and docs/localization_paths.png")


if __name__ == "__main__":
    main()
