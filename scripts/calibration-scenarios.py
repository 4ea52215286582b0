#!/usr/bin/env python3
"""Writes scenarios/paper-calibrated/ from the fitted settings of a calibration.

For each fit (Table I for the unicycle, Table II for the glider) the best evaluation's settings
(best.csv of `obs_track calibrate`, copied to docs/results/data/calibration/FIT/) are written as
explicit keys into copies of the paper's scenarios: the four cases of the table and the vehicle's
two rows of Table III, with a header comment saying where the values came from. The scenarios'
names stay the paper's (table1/state_nocbf, ...), so the paper's CSVs in scenarios/paper/ match
them. The defaults of obs_track do not change.

Usage: calibration-scenarios.py [--check]
With --check nothing is written: exit code 1 when a file differs from what would be written.
"""
import csv
import os
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "docs", "results", "data", "calibration")
PAPER = os.path.join(ROOT, "scenarios", "paper")
OUT = os.path.join(ROOT, "scenarios", "paper-calibrated")

# fit -> (the paper's table it was fitted to, the scenarios that get its settings)
FITS = {
    "table1": ("Table I", ["table1/state_nocbf", "table1/output_nocbf", "table1/state_cbf", "table1/output_cbf",
                           "table3/unicycle_optimize", "table3/unicycle_cbf"]),
    "table2": ("Table II", ["table2/state_nocbf", "table2/output_nocbf", "table2/state_cbf", "table2/output_cbf",
                            "table3/glider_optimize", "table3/glider_cbf"]),
}


def fitted(fit):
    path = os.path.join(DATA, fit, "best.csv")
    if not os.path.exists(path):
        return None
    with open(path, newline="", encoding="utf-8") as f:
        return [(r["key"], yaml.safe_load(r["set"]), r["name"]) for r in csv.DictReader(f)]


def run_info(fit):
    path = os.path.join(DATA, fit, "summary.csv")
    with open(path, newline="", encoding="utf-8") as f:
        return next(csv.DictReader(f))


class Dumper(yaml.SafeDumper):
    """Maps in block style, as the paper's scenarios are written; lists in flow style ([a, b])."""


Dumper.add_representer(list, lambda d, v: d.represent_sequence("tag:yaml.org,2002:seq", v, flow_style=True))


def merge(tree, dotted, value):
    node = tree
    parts = dotted.split(".")
    for p in parts[:-1]:
        node = node.setdefault(p, {})
    node[parts[-1]] = value


def render(fit, table, scenario, settings):
    src = os.path.join(PAPER, scenario + ".yaml")
    text = open(src, encoding="utf-8").read()
    comments = [l for l in text.splitlines() if l.startswith("#")]
    tree = yaml.safe_load(text)
    for key, value, _ in settings:
        merge(tree, key, value)
    s = run_info(fit)
    head = [
        f"# Calibrated: scenarios/paper/{scenario}.yaml with the settings fitted to the paper's {table}",
        f"# by `obs_track calibrate scenarios/calibration/{fit}.yaml` (best of {s['evaluations']} evaluations,",
        f"# distance {float(s['distance_best']):.4f} against {float(s['distance_start']):.4f} for the defaults; seeds {s['seeds']}),",
        "# written by scripts/calibration-scenarios.py from docs/results/data/calibration/" + fit + "/best.csv;",
        "# the study: docs/results/calibration.md. The fitted keys: " + ", ".join(k for k, _, _ in settings) + ".",
        "# The paper's values for this case: the paper.csv beside scenarios/paper/" + scenario + ".yaml.",
        "# Original header:",
    ] + comments
    body = yaml.dump(tree, Dumper=Dumper, sort_keys=False, default_flow_style=False, width=120)
    return "\n".join(head) + "\n" + body


def main():
    check = "--check" in sys.argv[1:]
    stale = []
    for fit, (table, scenarios) in FITS.items():
        settings = fitted(fit)
        if settings is None:
            continue
        for scenario in scenarios:
            path = os.path.join(OUT, scenario + ".yaml")
            text = render(fit, table, scenario, settings)
            old = open(path, encoding="utf-8").read() if os.path.exists(path) else None
            if old == text:
                continue
            if check:
                stale.append(os.path.relpath(path, ROOT))
                continue
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            print("wrote", os.path.relpath(path, ROOT))
    if stale:
        print("calibration-scenarios: out of date (run scripts/calibration-scenarios.py): " + ", ".join(stale), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
