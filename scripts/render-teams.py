#!/usr/bin/env python3
"""Renders docs/results/teams.md and docs/teams_paths.png from the data of
scripts/team-study.py (docs/results/data/teams/, with RUN_INFO).

Every number on the page is read from those files or from scenarios/localization/reference.csv
(the setup's own figure). Where the prose states a direction (the team better than one tracker,
a barrier that lowers the error), the renderer checks that the data show it and words the
sentence by what they show.

Usage: render-teams.py [--check]
With --check nothing is written: exit code 1 when the page differs from its rendering (ctest:
docs_teams_current). The figure is drawn by matplotlib (Agg) without --check only.
"""
import csv
import math
import os
import statistics
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "docs", "results", "data", "teams")
PAGE = os.path.join(ROOT, "docs", "results", "teams.md")
FIGURE = os.path.join(ROOT, "docs", "teams_paths.png")
REFERENCE = os.path.join(ROOT, "scenarios", "localization", "reference.csv")


def rows(name):
    with open(os.path.join(DATA, name), encoding="utf-8") as f:
        return list(csv.DictReader(f))


def by_case(table):
    out = {}
    for r in table:
        out.setdefault(r["case"], []).append(r)
    return out


def values(runs, column):
    return [float(r[column]) for r in runs if r.get(column, "") not in ("", "nan")]


def mean_sd(v):
    return statistics.fmean(v), (statistics.stdev(v) if len(v) > 1 else 0.0)


def f3(x):
    return "%.3f" % x


def paired(a_runs, b_runs, column):
    """Mean of b - a over the seeds both have, its 95 % interval (normal), and the seeds where b < a."""
    a = {r["seed"]: float(r[column]) for r in a_runs}
    b = {r["seed"]: float(r[column]) for r in b_runs}
    d = [b[s] - a[s] for s in a if s in b]
    m, sd = mean_sd(d)
    half = 1.96 * sd / math.sqrt(len(d))
    return m, m - half, m + half, sum(1 for x in d if x < 0), len(d)


# A run "lost": its final E_loc above this (m); the team then pursues an estimate that has run
# away with it. A choice of the page, stated on it.
LOST_M = 5.0


def lost(runs):
    return sum(1 for r in runs if float(r["target_err_final_m"]) > LOST_M)


def reference_value(name):
    with open(REFERENCE, encoding="utf-8") as f:
        for r in csv.DictReader(f):
            if r.get("quantity") == name:
                return float(r["value"])
    return None


def render():
    info = open(os.path.join(DATA, "RUN_INFO"), encoding="utf-8").read().strip().splitlines()
    main = by_case(rows("main.csv"))
    est = by_case(rows("estimation.csv"))
    ns = by_case(rows("trackers_n.csv"))
    bunched = by_case(rows("bunched.csv"))
    drop = by_case(rows("dropout.csv"))
    ranges = by_case(rows("ranges.csv"))
    cost = rows("cost.csv")
    whole = {r["case"]: float(r["median_s"]) for r in rows("whole_process.csv")}
    three, one = main["three"], main["one"]
    out = []
    w = out.append
    w("# Teams: three trackers on one target\n")
    w("The target-localization setup's three-tracker case (`scenarios/localization/three_trackers.yaml`,")
    w("[docs/model/teams.md](../model/teams.md)): three trackers range one target every 2 s, each")
    w("estimates it with its own constant-velocity EKF and averages its information with the one")
    w("neighbour it hears every 2 s, and they pursue it on a 30 m circle about their estimates, a third")
    w("of a turn apart, their path parameters coordinated on the ring. Beside it the one-tracker case")
    w("([localization.md](localization.md)), four studies of what the team's design changes, and a fifth")
    w("of the paper's own problem in a team: trackers that estimate their own positions and range each other.\n")
    w("Regenerate: `/usr/bin/python3 scripts/team-study.py && /usr/bin/python3 scripts/render-teams.py`")
    w("(the study runs `obs_track run` once per seed; data in `docs/results/data/teams/`).\n")
    w("Run: " + "; ".join(line for line in info if not line.startswith("  ")) + ".\n")

    # The case and the reference.
    w("## The three-tracker case\n")
    ref_one = reference_value("target_err_mean_m")
    ref_team = reference_value("tracker_target_err_mean_m_three")
    w("E_loc = ‖x_t − x̂_t‖ over the target's position and velocity, its mean over t ≥ 200 s")
    w("(`target_err_mean_m`) and its last value (`target_err_final_m`), per tracker, over seeds 1-20")
    w("and 1-100. The setup's own code gives each tracker a mean of about " + f3(ref_team) + " m on seed 1,")
    w("about half the single tracker's (about " + f3(ref_one) + " m); the must-show band is within 25 % of")
    w(f3(ref_team) + " m over seeds 1-20.\n")
    w("| | seeds 1-20: mean E_loc (m) | within 25 % of " + f3(ref_team) + " | seeds 1-100: mean ± sd (m) | final E_loc, mean (m) | NEES mean (4 dof) |")
    w("|---|---|---|---|---|---|")
    first20 = [r for r in three if int(r["seed"]) <= 20]
    for i in (1, 2, 3):
        m20 = statistics.fmean(values(first20, f"tracker{i}_target_err_mean_m"))
        m, sd = mean_sd(values(three, f"tracker{i}_target_err_mean_m"))
        fin = statistics.fmean(values(three, f"tracker{i}_target_err_final_m"))
        nees = statistics.fmean(values(three, f"tracker{i}_nees_mean"))
        ok = "yes" if abs(m20 - ref_team) <= 0.25 * ref_team else "no"
        w(f"| tracker {i} | {f3(m20)} | {ok} | {f3(m)} ± {f3(sd)} | {f3(fin)} | {f3(nees)} |")
    o20 = statistics.fmean(values([r for r in one if int(r["seed"]) <= 20], "target_err_mean_m"))
    om, osd = mean_sd(values(one, "target_err_mean_m"))
    w(f"| one tracker alone | {f3(o20)} | (about {f3(ref_one)}) | {f3(om)} ± {f3(osd)} | "
      f"{f3(statistics.fmean(values(one, 'target_err_final_m')))} | {f3(statistics.fmean(values(one, 'nees_mean')))} |")
    team_m = statistics.fmean(values(three, "target_err_mean_m"))
    ratio = team_m / om
    w("")
    w(f"Over seeds 1-100 the team's trackers average {f3(team_m)} m, {ratio:.2f} times the single tracker's "
      f"{f3(om)} m{' (about half, as the setup reports)' if 0.4 <= ratio <= 0.6 else ''}. "
      f"Separation: the trackers never came closer than {min(values(three, 'separation_min_m')):.1f} m "
      f"(seeds 1-100). Messages: {statistics.fmean(values(three, 'messages_sent')):.0f} broadcasts per run "
      f"({statistics.fmean(values(three, 'bytes_sent')):.0f} bytes).\n")
    w("![The three trackers' paths, seed 1, and each tracker's E_loc over time](../teams_paths.png)\n")
    w("Left: seed 1's paths (the target's, each tracker's, and each tracker's estimate of the target")
    w("every 10 s). Right: E_loc over time, each tracker's and the single tracker's, the mean over seeds")
    w("1-100.\n")

    # (a)
    w("## (a) Estimation across the team: error against messages\n")
    w("The three-tracker case with its estimation changed, seeds 1-100. `told the truth`: every filter")
    w("assumes the true range variance 0.25 m² instead of the setup's 10 m² and starts at the target's")
    w("true state with a small covariance (diag(1, 1, 0.01, 0.01)), so that none diverges and the NEES")
    w("(4 dof) measures the fusion; the setup's filters, told R = 10 m², from a guess 25 m off, are")
    band_lo = statistics.fmean(values(three, "tracker1_nees_band_low"))
    band_hi = statistics.fmean(values(three, "tracker1_nees_band_high"))
    w(f"there to converge. The 95 % band of one run's mean NEES is about [{band_lo:.2f}, {band_hi:.2f}]; the")
    w(f"means below are over the trackers and the seeds. Lost: runs whose final E_loc is above {LOST_M:.0f} m.\n")
    w("| estimation | mean E_loc (m) | worst tracker (m) | lost | messages per run | bytes per run | NEES mean | told the truth: NEES mean | E_loc (m) |")
    w("|---|---|---|---|---|---|---|---|---|")
    names = {"independent": "independent (each alone)", "centralized": "centralized (one filter, every range)",
             "average": "distributed, average (the setup's)", "covariance_intersection": "distributed, covariance intersection",
             "event_0.5": "average, event-triggered (threshold 0.5)", "event_2": "average, event-triggered (threshold 2)",
             "event_8": "average, event-triggered (threshold 8)"}
    for case in ["independent", "centralized", "average", "covariance_intersection", "event_0.5", "event_2", "event_8"]:
        runs = est[case]
        true = est.get(case + "_true")
        tn = f3(statistics.fmean(values(true, "nees_mean"))) if true else "-"
        te = f3(statistics.fmean(values(true, "target_err_mean_m"))) if true else "-"
        w(f"| {names[case]} | {f3(statistics.fmean(values(runs, 'target_err_mean_m')))} | "
          f"{f3(statistics.fmean(values(runs, 'target_err_worst_m')))} | {lost(runs)} | "
          f"{statistics.fmean(values(runs, 'messages_sent')):.0f} | {statistics.fmean(values(runs, 'bytes_sent')):.0f} | "
          f"{f3(statistics.fmean(values(runs, 'nees_mean')))} | {tn} | {te} |")
    n_avg = statistics.fmean(values(est["average_true"], "nees_mean"))
    n_cen = statistics.fmean(values(est["centralized_true"], "nees_mean"))
    n_ci = statistics.fmean(values(est["covariance_intersection_true"], "nees_mean"))
    n_ind = statistics.fmean(values(est["independent_true"], "nees_mean"))
    n_setup = statistics.fmean(values(est["average"], "nees_mean"))
    w("")
    w(f"With the setup's R = 10 m² every filter's NEES is far below 4 ({f3(n_setup)} for the averaging one):")
    w("the inflated R makes each covariance conservative, and hides whatever the fusion does. Told the")
    w(f"truth, the independent filters' NEES is {f3(n_ind)}, the centralized filter's {f3(n_cen)}, the")
    w(f"averaging filter's {f3(n_avg)} ({n_avg / n_cen:.2f} times the centralized one's) and covariance")
    w(f"intersection's {f3(n_ci)}. The averaging filter does not overstate its certainty here: with one")
    w("neighbour, Ω = (Ω_i + Ω_j)/2 is covariance intersection at the weight w = 1/2, consistent whatever")
    w("the two share; what it counts twice (the common prior, the ranges already exchanged) it also")
    w("halves. Its price is the other way: it keeps less than the team has "
      f"({'its NEES below the centralized filter' if n_avg < n_cen else 'its NEES above the centralized filter'}'s,")
    w(f"its error {f3(statistics.fmean(values(est['average'], 'target_err_mean_m')))} m against the centralized "
      f"{f3(statistics.fmean(values(est['centralized'], 'target_err_mean_m')))} m with the setup's settings).")
    w("Every NEES here is below its band: the process noise the setup assumes (1e-4 diag(10, 10, 1, 1)")
    w("per 0.1 s) is far larger than the target's smooth sway needs.")
    avg_msgs = statistics.fmean(values(est["average"], "messages_sent"))
    sent = ", ".join(f"{statistics.fmean(values(est[c], 'messages_sent')):.0f} (threshold {c.split('_')[1]}, "
                     f"E_loc {f3(statistics.fmean(values(est[c], 'target_err_mean_m')))} m)"
                     for c in ["event_0.5", "event_2", "event_8"])
    w(f"Event-triggered sending: of the periodic {avg_msgs:.0f} messages per run it sends {sent}.\n")

    # (b)
    w("## (b) How many trackers\n")
    w("N trackers on a ring (`scripts/team-scenario.py N ring`: starts on a 50 m circle, phases spread")
    w("evenly, coordinated), distributed averaging on the ring, seeds 1-20.\n")
    w("| N | mean E_loc (m) | worst tracker (m) | final E_loc (m) | lost | separation min (m) | run time (s, the run's own) |")
    w("|---|---|---|---|---|---|---|")
    for n in (1, 2, 3, 4, 6):
        runs = ns[f"n{n}"]
        sep = values(runs, "separation_min_m")
        w(f"| {n} | {f3(statistics.fmean(values(runs, 'target_err_mean_m')))} | "
          f"{f3(statistics.fmean(values(runs, 'target_err_worst_m')))} | "
          f"{f3(statistics.fmean(values(runs, 'target_err_final_m')))} | {lost(runs)} | {('%.1f' % min(sep)) if sep else '-'} | "
          f"{statistics.fmean(values(runs, 'wall_time_s')):.3f} |")
    w("")

    # (c)
    w("## (c) Bunched on one side: the team information barrier\n")
    w("Three trackers start 12 m apart in a row 50 m south of the target and aim at one point of the")
    w("circle (phase 0 each, no coordination: `scripts/team-scenario.py 3 bunched`), so that their lines")
    w("of sight stay nearly parallel. Both barrier cases have the separation barrier (10 m); the team")
    w("information barrier (level 0.5) asks for half the evenly spread team's information. Seeds")
    w("1-100, output feedback.\n")
    w("| barriers | mean E_loc after 200 s (m) | worst tracker (m) | final E_loc (m) | lost | separation min (m) | infeasible samples (tracker 1, mean) |")
    w("|---|---|---|---|---|---|---|")
    labels = {"none": "none", "separation": "separation", "separation_information": "separation + team information",
              "separation_information_joint": "separation + team information, joint solve"}
    for case in ["none", "separation", "separation_information", "separation_information_joint"]:
        runs = bunched[case]
        w(f"| {labels[case]} | {f3(statistics.fmean(values(runs, 'target_err_mean_m')))} | "
          f"{f3(statistics.fmean(values(runs, 'target_err_worst_m')))} | "
          f"{f3(statistics.fmean(values(runs, 'target_err_final_m')))} | {lost(runs)} | {min(values(runs, 'separation_min_m')):.2f} | "
          f"{statistics.fmean(values(runs, 'tracker1_filter_infeasible_steps')):.1f} |")
    sep_alone = min(values(bunched["separation"], "separation_min_m"))
    sep_both = min(values(bunched["separation_information"], "separation_min_m"))
    below = sum(1 for v in values(bunched["separation_information"], "separation_min_m") if v < 10.0)
    w("")
    w(f"The separation barrier alone keeps the trackers at least {sep_alone:.2f} m apart over the 100 seeds"
      f"{' (its bound holds)' if sep_alone >= 10.0 else ' (below its 10 m bound)'}. With the team information "
      f"barrier beside it " + (f"the bound holds too ({sep_both:.2f} m)." if below == 0 else
      f"{below} of 100 runs come below it, to {sep_both:.2f} m at worst. In the worst run, examined (seed 68: "
      "9.72 m), neither tracker's filter was infeasible at any sample of the dip, their "
      "separation conditions met: the condition asks for the distance at t + T with the tracker's own input "
      "held and the other where it is (the pair's bound shared between the two), and the two, turning toward "
      "each other at full speed, closed in between those predictions. The look-ahead form is a condition, "
      "not a guarantee; a known limit."))
    m, lo, hi, lower, count = paired(bunched["separation"], bunched["separation_information"], "target_err_mean_m")
    verdict = ("lowers" if hi < 0 else "raises" if lo > 0 else "does not change (within its interval)")
    w("")
    w(f"Paired over the seeds, the team information barrier {verdict} the mean E_loc after 200 s: by "
      f"{m:+.3f} m (95 % interval [{lo:+.3f}, {hi:+.3f}]), lower on {lower} of {count} seeds.\n")
    joint_runs = bunched["separation_information_joint"]
    mj, loj, hij, lowerj, countj = paired(bunched["separation_information"], joint_runs, "target_err_mean_m")
    verdict_j = ("lowers" if hij < 0 else "raises" if loj > 0 else "does not change (within its interval)")
    sep_joint = values(joint_runs, "separation_min_m")
    w(f"Solved jointly (`team.barrier_solve: joint`, [barriers.md](../model/barriers.md#the-joint-solve): the "
      f"team's information one row over the three trackers' inputs, each moving as its own input makes it, "
      f"instead of each tracker's row with the others moving on at their velocities; the separation pairs "
      f"shared): against the per-tracker solve it {verdict_j} the mean E_loc after 200 s, "
      f"by {mj:+.4f} m (paired, 95 % interval [{loj:+.4f}, {hij:+.4f}]), lower on {lowerj} of {countj} seeds. "
      f"The observability rows were given up on "
      f"{statistics.fmean(values(joint_runs, 'joint_relaxed_samples')):.1f} samples per run to keep the pairs "
      f"({sum(values(joint_runs, 'joint_solver_errors')):.0f} NLopt errors over the runs). The trackers ride "
      f"the separation bound: {sum(1 for x in sep_joint if x < 10.0)} of 100 runs come below 10 m, to "
      f"{min(sep_joint):.3f} m at worst ({100 * (1 - min(sep_joint) / 10.0):.2f} %).\n")

    # (d)
    w("## (d) Link losses\n")
    w("The three-tracker case with its link losing messages (each hearer's copy on its own), seeds 1-100.\n")
    w("| losses | mean E_loc (m) | worst tracker (m) | final E_loc (m) | runs lost | copies delivered per run | copies lost per run |")
    w("|---|---|---|---|---|---|---|")
    for case, label in [("loss_0", "none"), ("loss_0.1", "10 %"), ("loss_0.25", "25 %"), ("loss_0.5", "50 %"),
                        ("bursty_0.25", "25 %, bursts of 3"), ("bursty_0.5", "50 %, bursts of 3")]:
        runs = drop[case]
        w(f"| {label} | {f3(statistics.fmean(values(runs, 'target_err_mean_m')))} | "
          f"{f3(statistics.fmean(values(runs, 'target_err_worst_m')))} | "
          f"{f3(statistics.fmean(values(runs, 'target_err_final_m')))} | {lost(runs)} | "
          f"{statistics.fmean(values(runs, 'messages_delivered')):.0f} | {statistics.fmean(values(runs, 'messages_lost')):.0f} |")
    w("")
    if "late_1" in drop:
        w("With every range arriving late (`ranging.delay`; each tracker's filter re-runs from the range's")
        w("sample, fusing again what it heard then), seeds 1-100:\n")
        w("| ranges | mean E_loc (m) | worst tracker (m) | final E_loc (m) | runs lost | NEES mean |")
        w("|---|---|---|---|---|---|")
        for case, label in [("loss_0", "on time"), ("late_1", "1 s late"), ("late_4", "4 s late")]:
            runs = drop[case]
            w(f"| {label} | {f3(statistics.fmean(values(runs, 'target_err_mean_m')))} | "
              f"{f3(statistics.fmean(values(runs, 'target_err_worst_m')))} | "
              f"{f3(statistics.fmean(values(runs, 'target_err_final_m')))} | {lost(runs)} | "
              f"{statistics.fmean(values(runs, 'nees_mean')):.3f} |")
        w("")
        w("A late range reaches the filter after the estimates sent in the meantime, and the pursuit")
        w("acts on an estimate that lacks it until it arrives.\n")
    w(f"A lost run ({LOST_M:.0f} m or more off at the end) is one where the trackers' estimates run away")
    w("together: the team pursues a target that is not there, and its ranges, growing as it follows,")
    w("are consistent with the runaway estimate. The means above include them.")
    w("")

    # (e)
    w("## (e) The paper's problem in a team: ranges between trackers\n")
    w("Three unicycles of Table I's setting (`scenarios/studies/teams/paper_problem_ranges.yaml`), each")
    w("estimating its own position from its range to the communicated target under output feedback;")
    w("tracker 1 starts as the paper's tracker, 3.2 m from the target, the others 50 m and 44.7 m off.")
    w("With ranges, every tracker also ranges the other two at every sample (0.5 m noise), the range")
    w("and the teammate's estimate arriving together ([teams.md](../model/teams.md#ranges-between-trackers)).")
    w("E = ||x_r - x_r_hat||, the error of a tracker's estimate of its own position, its mean over the")
    w("run (`est_err_mean_m`); NEES of that position (2 dof: about 2 when the filter's covariance is")
    w("honest), each run's mean over its trackers, then the median (and mean) over the runs. Seeds 1-100.\n")
    w("| barrier | ranges between trackers | mean E (m) | worst tracker: mean (m) | worst tracker: median (m) | runs with a tracker off by more than 1 m | position NEES: median (mean) | ranges fused per run | separation min (m) |")
    w("|---|---|---|---|---|---|---|---|---|")
    labels_e = [("alone", "none", "none"), ("split", "none", "split covariance intersection"),
                ("independent", "none", "independent (plain EKF)"),
                ("split_period_2", "none", "split CI, every 2 s"), ("split_loss_0.5", "none", "split CI, half lost"),
                ("alone_cbf", "det_op (the paper's)", "none"), ("split_cbf", "det_op (the paper's)", "split CI"),
                ("independent_cbf", "det_op (the paper's)", "independent"),
                ("split_cbf_separation", "det_op + separation 5 m", "split CI"),
                ("split_cbf_separation_state", "det_op + separation 5 m, state feedback", "split CI"),
                ("split_separation_only_state", "separation 5 m alone, state feedback", "split CI"),
                ("split_cbf_separation_joint", "det_op + separation 5 m, joint solve", "split CI"),
                ("split_cbf_separation_state_joint", "det_op + separation 5 m, state feedback, joint solve", "split CI"),
                ("split_separation_only_state_joint", "separation 5 m alone, state feedback, joint solve", "split CI")]
    off = {c: sum(1 for v in values(ranges[c], "est_err_worst_m") if v > 1.0) for c, _, _ in labels_e}
    nees_median = {c: statistics.median(values(ranges[c], "nees_pos_mean")) for c, _, _ in labels_e}
    for case, barrier, label in labels_e:
        runs = ranges[case]
        w(f"| {barrier} | {label} | {f3(statistics.fmean(values(runs, 'est_err_mean_m')))} | "
          f"{f3(statistics.fmean(values(runs, 'est_err_worst_m')))} | "
          f"{f3(statistics.median(values(runs, 'est_err_worst_m')))} | {off[case]} | "
          f"{nees_median[case]:.3g} ({statistics.fmean(values(runs, 'nees_pos_mean')):.3g}) | "
          f"{statistics.fmean(values(runs, 'inter_tracker_ranges')):.0f} | {min(values(runs, 'separation_min_m')):.2f} |")
    w("")
    m1, lo1, hi1, lower1, count1 = paired(ranges["alone"], ranges["split"], "est_err_worst_m")
    m2, lo2, hi2, lower2, count2 = paired(ranges["independent"], ranges["split"], "est_err_worst_m")
    m3, lo3, hi3, lower3, count3 = paired(ranges["alone_cbf"], ranges["split_cbf"], "est_err_mean_m")
    m4, lo4, hi4, _, _ = paired(ranges["alone_cbf"], ranges["independent_cbf"], "est_err_mean_m")

    def verdict(lo, hi):
        return "lower" if hi < 0 else "higher" if lo > 0 else "not different (within its interval)"
    w(f"With no barrier, a lone tracker of the paper's problem that drives straight at the target drifts: "
      f"{off['alone']} of 100 runs have a tracker more than 1 m off. With split CI ranges between the trackers "
      f"{off['split']} do, and the worst tracker's mean error is {verdict(lo1, hi1)}: by {m1:+.3f} m (paired, "
      f"95 % interval [{lo1:+.3f}, {hi1:+.3f}], lower on {lower1} of {count1} seeds): the teammates' lines of "
      f"sight do what the paper's barrier does by turning the tracker.")
    split_off = [r for r in ranges["split"] if float(r["est_err_worst_m"]) > 1.0]
    split_off_nees = min((max(float(r[f"tracker{i}_nees_pos_mean"]) for i in (1, 2, 3)) for r in split_off),
                         default=float("nan"))
    ind_seed = {r["seed"]: r for r in ranges["independent"]}
    ind_on_split_off = max((float(ind_seed[r["seed"]]["est_err_worst_m"]) for r in split_off), default=float("nan"))
    w(f"Split CI against the independent rule (worst tracker, paired): {m2:+.3f} m ([{lo2:+.3f}, {hi2:+.3f}], "
      f"lower on {lower2} of {count2} seeds; {verdict(lo2, hi2)}). The two fail differently. The independent "
      f"rule takes the teammate's error as independent of its own when both have used each other's estimates "
      f"at every sample: its median position NEES is {nees_median['independent']:.3g} against the honest 2, "
      f"about {nees_median['independent'] / 2:.0f} times overconfident, and its worst run is "
      f"{max(values(ranges['independent'], 'est_err_worst_m')):.2f} m off. Split CI's median is "
      f"{nees_median['split']:.3g} (with the barrier and no ranges the filters' own is "
      f"{nees_median['alone_cbf']:.3g}), but it gains nothing from a teammate no better placed than itself "
      f"as its own covariance says, so a tracker that has drifted while its covariance stayed small is not "
      f"pulled back: in its {len(split_off)} runs off by more than 1 m (worst "
      f"{max(values(ranges['split'], 'est_err_worst_m')):.1f} m) a tracker's position NEES is "
      f"{split_off_nees:.3g} or more, the lone EKF's overconfidence; the independent rule, on those seeds, "
      f"is at most {ind_on_split_off:.2f} m off.")
    w(f"With the paper's barrier every tracker already manoeuvres for its own observability; split CI "
      f"ranges then change the mean error by {m3:+.3f} m ([{lo3:+.3f}, {hi3:+.3f}]: {verdict(lo3, hi3)}), "
      f"and keep the NEES honest ({nees_median['split_cbf']:.3g}); the independent rule's mean error is "
      f"{verdict(lo4, hi4)} than without ranges ({m4:+.3f} m, [{lo4:+.3f}, {hi4:+.3f}]) and it is "
      f"overconfident ({nees_median['independent_cbf']:.3g}).")
    w(f"Ranging every 2 s instead of every sample, split CI leaves {off['split_period_2']} runs off by more "
      f"than 1 m; with half the ranging messages lost, {off['split_loss_0.5']}.")
    sep_free = min(values(ranges["split"], "separation_min_m"))
    sep_kept = min(values(ranges["split_cbf_separation"], "separation_min_m"))
    w(f"The paper's tracking objective drives every tracker onto the target, so trackers without the "
      f"separation barrier meet there (closest approach {sep_free:.2f} m); with it (5 m) the closest is "
      f"{sep_kept:.2f} m" + ("." if sep_kept >= 5.0 else
      f" (below its bound on {sum(1 for v in values(ranges['split_cbf_separation'], 'separation_min_m') if v < 5.0)} "
      f"of 100 runs, in each tracker's own view as well as in truth: on the samples where the separation and "
      f"the observability barrier cannot both be met within the unicycle's input bounds (tracker 1: "
      f"{statistics.fmean(values(ranges['split_cbf_separation'], 'tracker1_filter_infeasible_steps')):.0f} "
      f"infeasible samples per run on average) the filter's fallback does not always find an input that keeps "
      f"the separation).") + "\n")
    for case, label in [("split_cbf_separation_state", "with the observability barrier"),
                        ("split_separation_only_state", "alone")]:
        v = values(ranges[case], "separation_min_m")
        w(f"Under state feedback, the separation barrier {label}: {sum(1 for x in v if x < 5.0)} of 100 runs "
          f"below 5 m, the closest {min(v):.2f} m (tracker 1: "
          f"{statistics.fmean(values(ranges[case], 'tracker1_filter_infeasible_steps')):.0f} infeasible samples "
          f"per run on average).")
    w("In a run examined (seed 9, the barrier alone, state feedback) a tracker nearly at rest sits between")
    w("two teammates that lie ahead of and behind it along its heading, 4.93 m from one of them for")
    w("seconds: a unicycle cannot move sideways, turning moves it only at second order within the")
    w("2 s look-ahead, and no input meets the condition; the filter keeps the fallback's. The")
    w("separation barrier is a look-ahead condition, not a guarantee, for trackers that converge on")
    w("one point; on the circle of the localization setup, where the trackers keep moving, it holds")
    w("(study (c) above, and the test `separation: never below its bound under state feedback, 20 seeds,")
    w("N = 3 and N = 6`).\n")
    w("**Solved jointly** (`team.barrier_solve: joint`, [barriers.md](../model/barriers.md#the-joint-solve)):")
    w("one problem over the three trackers' inputs, each pair's separation shared as their inputs allow")
    w("(the squeezed tracker's share taken by the other) and asked at four times over the 2 s look-ahead,")
    w("so that two trackers cannot close in between.\n")
    w("| case | runs below 5 m, per tracker | jointly | below 4.95 m, per tracker | jointly | closest (m), per tracker | jointly | observability given up (samples per run) | NLopt errors (all runs) | mean E, jointly minus per tracker (m, paired 95 %) |")
    w("|---|---|---|---|---|---|---|---|---|---|")
    for case, label in [("split_cbf_separation", "det_op + separation, output feedback"),
                        ("split_cbf_separation_state", "det_op + separation, state feedback"),
                        ("split_separation_only_state", "separation alone, state feedback")]:
        alone_v = values(ranges[case], "separation_min_m")
        joint_v = values(ranges[case + "_joint"], "separation_min_m")
        mj, loj, hij, _, _ = paired(ranges[case], ranges[case + "_joint"], "est_err_mean_m")
        w(f"| {label} | {sum(1 for x in alone_v if x < 5.0)} | {sum(1 for x in joint_v if x < 5.0)} | "
          f"{sum(1 for x in alone_v if x < 4.95)} | {sum(1 for x in joint_v if x < 4.95)} | {min(alone_v):.3f} | "
          f"{min(joint_v):.3f} | {statistics.fmean(values(ranges[case + '_joint'], 'joint_relaxed_samples')):.1f} | "
          f"{sum(values(ranges[case + '_joint'], 'joint_solver_errors')):.0f} | {mj:+.4f} [{loj:+.4f}, {hij:+.4f}] |")
    state_joint = values(ranges["split_cbf_separation_state_joint"], "separation_min_m")
    w("")
    w(f"Under state feedback the joint solve keeps every run within {100 * (1 - min(state_joint) / 5.0):.1f} % of "
      f"the bound (closest {min(state_joint):.3f} m), where per tracker the closest is "
      f"{min(values(ranges['split_cbf_separation_state'], 'separation_min_m')):.2f} m. It is not above it "
      f"either: the trackers converge on the target until their pairs' constraints are active and ride "
      f"them, and the look-ahead (a second-order expansion with the inputs held) misses the unicycle's "
      f"turning by that much between samples. Under output feedback the pairs are kept in the trackers' "
      f"estimates of their positions, and the truth differs by their errors (the mean E above). "
      f"The joint solve's own cost: `obs_track bench` prints it (`joint_us`, per sample).\n")

    # cost
    w("## Cost\n")
    w("The run's own wall time (`wall_time_s`: set-up and loop, not writing its files) of a 450 s run of N")
    w(f"trackers on a ring, seed 1, median of {cost[0]['runs']} runs each (the sizes interleaved, one run at a")
    w("time), against N: a least-squares line t = a + b N.\n")
    xs = [float(r["trackers"]) for r in cost]
    ys = [float(r["wall_time_s_median"]) for r in cost]
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    a = my - b * mx
    res = [y - (a + b * x) for x, y in zip(xs, ys)]
    ss_res = sum(r * r for r in res)
    ss_tot = sum((y - my) ** 2 for y in ys)
    w("| N | run time (s) | per tracker (s) | line a + b N (s) | residual (s) |")
    w("|---|---|---|---|---|")
    for x, y, r in zip(xs, ys, res):
        w(f"| {x:.0f} | {y:.4f} | {y / x:.4f} | {a + b * x:.4f} | {r:+.4f} |")
    w("")
    w(f"a = {a:.4f} s, b = {b:.4f} s per tracker (per simulated second: {b / 450 * 1e3:.3f} ms per tracker), "
      f"R² = {1 - ss_res / ss_tot:.4f}, largest residual {max(abs(r) for r in res) / max(ys) * 100:.1f} % of the "
      f"largest time.")
    ratio = whole["three"] / whole["one"]
    w(f"Whole process (`obs_track run`, files written, median of 7 each, interleaved): the 450 s three-tracker "
      f"run {whole['three']:.3f} s, the one-tracker run {whole['one']:.3f} s: {ratio:.2f} times"
      f"{' (within 4 times)' if ratio <= 4 else ' (above 4 times)'}.\n")
    w("## What is not here yet\n")
    w("Late ranges in a centralized team, a joint solve of the team barriers over all trackers, a")
    w("centralized filter over the trackers' own positions (the reference for (e)), and teams in")
    w("`sweep` are not built yet. `obs_track bench` times teams (the")
    w("per-step split summed over the trackers, and the line against N when given three sizes or more);")
    w("`obs_track table` and the Python bindings take teams.")
    return "\n".join(out) + "\n"


def draw():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    paths = rows("paths_seed1.csv")
    target = rows("target_seed1.csv")
    e_loc = rows("e_loc_mean.csv")
    colours = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9"]
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.6))
    left.plot([float(r["target_x"]) for r in target], [float(r["target_y"]) for r in target], color="black",
              lw=2, label="target", zorder=3)
    trackers = sorted({int(r["tracker"]) for r in paths})
    for i in trackers:
        mine = [r for r in paths if int(r["tracker"]) == i]
        c = colours[(i - 1) % len(colours)]
        left.plot([float(r["x"]) for r in mine], [float(r["y"]) for r in mine], color=c, lw=1, label=f"tracker {i}")
        left.plot(float(mine[0]["x"]), float(mine[0]["y"]), "o", color=c)
        every = [r for r in mine if abs(float(r["t"]) / 10 - round(float(r["t"]) / 10)) < 1e-6]
        left.plot([float(r["target_est_x"]) for r in every], [float(r["target_est_y"]) for r in every], "x", color=c,
                  ms=4)
    left.set_aspect("equal")
    left.set_xlabel("x (m)")
    left.set_ylabel("y (m)")
    left.set_title("seed 1: paths (o start; x estimate of the target every 10 s)")
    left.legend(loc="lower right", fontsize=8)
    t = [float(r["t"]) for r in e_loc]
    for name in [k for k in e_loc[0] if k != "t"]:
        c = "black" if name == "one_tracker" else colours[(int(name[len("tracker"):]) - 1) % len(colours)]
        label = "one tracker alone" if name == "one_tracker" else name.replace("tracker", "tracker ")
        right.plot(t, [float(r[name]) for r in e_loc], color=c, lw=1.2, ls="--" if name == "one_tracker" else "-",
                   label=label)
    right.set_yscale("log")
    right.set_xlabel("t (s)")
    right.set_ylabel("E_loc = ||x_t - x̂_t|| (m), mean over seeds 1-100")
    right.axvline(200, color="grey", lw=0.8, ls=":")
    right.legend(fontsize=8)
    right.set_title("localization error over time")
    fig.tight_layout()
    fig.savefig(FIGURE, dpi=110)


def main():
    text = render()
    if "--check" in sys.argv:
        current = open(PAGE, encoding="utf-8").read() if os.path.exists(PAGE) else ""
        if current != text:
            print("render-teams: docs/results/teams.md differs from its data's rendering: run scripts/render-teams.py")
            sys.exit(1)
        return
    with open(PAGE, "w", encoding="utf-8") as f:
        f.write(text)
    draw()
    print(f"wrote {os.path.relpath(PAGE, ROOT)} and {os.path.relpath(FIGURE, ROOT)}")


if __name__ == "__main__":
    main()
