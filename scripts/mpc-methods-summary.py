#!/usr/bin/env python3
"""Summarise the per-sample comparison of the observability MPC's methods.

Input: the CSV the hidden test "[.mpc_methods_study]" writes (OBS_TRACK_MPC_CSV), one row per
sample: both methods' costs at the same feedback, and their SLSQP evaluations. Output: a
Markdown table per scenario and driving method (whose closed loop made the states): the
distribution of candidate - reference (absolute, and relative to |reference|), how many samples
each way, and the mean evaluations.

Usage: python3 scripts/mpc-methods-summary.py mpc_methods.csv
"""
import collections
import csv
import statistics
import sys


def main(path):
    groups = collections.defaultdict(list)
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            groups[(row["scenario"], row["driven_by"])].append(row)
    print("| scenario | states from | seeds | samples | median new - old | max new - old | max (new - old) / abs(old) "
          "| new lower / equal / higher | over tolerance | evaluations old / new |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (scenario, driver), rows in groups.items():
        old = [float(r["reference_cost"]) for r in rows]
        new = [float(r["candidate_cost"]) for r in rows]
        d = [n - o for n, o in zip(new, old)]
        rel = [(n - o) / abs(o) if o != 0 else 0.0 for n, o in zip(new, old)]
        over = sum(1 for n, o in zip(new, old) if n > o + 1e-12 + 1e-9 * abs(o))
        seeds = len({r["seed"] for r in rows})
        ev_old = statistics.mean(int(r["reference_evaluations"]) for r in rows)
        ev_new = statistics.mean(int(r["candidate_evaluations"]) for r in rows)
        print(f"| {scenario} | {driver} | {seeds} | {len(rows)} | {statistics.median(d):.3g} | {max(d):.3g} | "
              f"{max(rel):.3g} | {sum(x < 0 for x in d)} / {sum(x == 0 for x in d)} / {sum(x > 0 for x in d)} | "
              f"{over} | {ev_old:.1f} / {ev_new:.1f} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
