#!/usr/bin/env python3
"""The statistical guards of the seed-1 goldens (docs/guide/testing.md, "Golden values and
re-baselining"); scripts/rebaseline.sh runs the program and calls this for the logic.

A seed-1 golden file is a bit-level guard: any change that reorders floating-point work moves
it. What must not move is the statistics: over seeds 1-100, per table,
  - every claim's pass count ("N of 100 seeds") and every case's count of failed runs stays
    within 3 seeds of the baseline (the binomial spread at 75 % over 100 seeds is about 4);
  - every Monte Carlo mean of the tables' metrics stays within 2 % of the baseline's mean, or
    inside the simultaneous 95 % interval of the difference of the two means:
    |after - before| <= z_M sqrt(std_b^2 / n_b + std_a^2 / n_a), z_M the two-sided normal
    quantile at 0.05 / M for the baseline's M mean guards (Bonferroni; 3.81 for M = 360).
    Why not the baseline's own interval (mean +- 1.96 std / sqrt(n)): the closed loop is
    chaotic in some metrics, so a change of one ulp re-draws them; the "after" mean is then a
    second sample, not the baseline's, and with hundreds of guards some always fall outside
    one-at-a-time intervals. Measured: one ulp added to the det_op barrier's drift on the
    unchanged code failed 10 of 360 means that way (docs/guide/testing.md). The one-sample
    verdict is still counted and printed, for information.

Usage:
  guards.py compute DIR -o FILE --commit C --date D --seeds S
        the guards from the `obs_track table` outputs in DIR (<name>_mc.csv, <name>_claims.csv)
  guards.py compare BEFORE AFTER [--all]
        the guard table (failures only, or every guard with --all); exit 1 if any fails
  guards.py moved BEFORE AFTER
        which guard numbers moved, before -> after (for the commit message)
  guards.py markdown BEFORE AFTER
        the claim counts, failed runs and the means that moved over 2 %, as Markdown tables
"""
import csv
import math
import os
import sys
from statistics import NormalDist

# The golden sets the guards stand behind: tests/golden/<name>_seed1.csv. The first three have
# per-seed claims (`obs_track table --claims`); the barrier study has none.
TABLES = ["table1", "table2", "table3", "barriers"]
CLAIM_TABLES = {"table1", "table2", "table3"}

# The tables' metrics (the rows of the paper's tables and of the barrier study's pages).
METRICS = ["est_err_max_m", "est_err_mean_m", "track_err_min_m", "track_err_max_m", "track_err_mean_m",
           "obs_score_s", "obs_score_est_s", "obs_score_full_s", "filter_infeasible_steps"]
BARRIER_METRICS = ["obs_score_gramian_s", "ekf_pos_var_max_integral_m2s", "range_min_m"]

COUNT_TOLERANCE = 3      # seeds
MEAN_RELATIVE = 0.02     # 2 %
Z95 = 1.959963984540054  # two-sided 95 % normal quantile

FIELDS = ["kind", "table", "case", "name", "value", "std", "n", "half_width"]


class GuardError(Exception):
    pass


def guard_key(g):
    return (g["kind"], g["table"], g["case"], g["name"])


def short_case(path):
    return os.path.splitext(os.path.basename(path))[0] if path else ""


def guard_label(g):
    parts = [g["table"], short_case(g["case"]), g["name"]]
    return " ".join(p for p in parts if p)


def _num(text):
    return float("nan") if text in ("", "nan", "-nan") else float(text)


def guards_from_outputs(directory):
    """The guards of one run: a list of dicts with the FIELDS."""
    out = []
    for table in TABLES:
        mc = os.path.join(directory, table + "_mc.csv")
        if not os.path.exists(mc):
            raise GuardError(f"{mc}: no such file")
        with open(mc, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        metrics = METRICS + (BARRIER_METRICS if table == "barriers" else [])
        for r in rows:
            failed = int(float(r["runs_failed"]))
            first, last = (int(x) for x in r["seeds"].split("-")) if "-" in r["seeds"] else (int(r["seeds"]),) * 2
            n = last - first + 1 - failed
            out.append({"kind": "failed", "table": table, "case": r["scenario"], "name": "runs_failed",
                        "value": failed, "std": "", "n": last - first + 1, "half_width": ""})
            for m in metrics:
                if m + "_mean" not in r:
                    raise GuardError(f"{mc}: no column {m}_mean")
                mean, std = _num(r[m + "_mean"]), _num(r[m + "_std"])
                if math.isnan(mean):
                    continue  # a barrier the scenario does not have
                half = Z95 * std / math.sqrt(n) if n > 0 else float("inf")
                out.append({"kind": "mean", "table": table, "case": r["scenario"], "name": m, "value": mean,
                            "std": std, "n": n, "half_width": half})
        if table in CLAIM_TABLES:
            path = os.path.join(directory, table + "_claims.csv")
            if not os.path.exists(path):
                raise GuardError(f"{path}: no such file")
            with open(path, newline="", encoding="utf-8") as f:
                reader = csv.DictReader(f)
                counts, seeds = {}, {}
                for r in reader:
                    prefix = r["vehicle"] + ":" if "vehicle" in r else ""
                    for name, v in r.items():
                        if name in ("seed", "vehicle"):
                            continue
                        counts[prefix + name] = counts.get(prefix + name, 0) + int(v)
                        seeds[prefix + name] = seeds.get(prefix + name, 0) + 1
            for name in counts:
                out.append({"kind": "claim", "table": table, "case": "", "name": name, "value": counts[name],
                            "std": "", "n": seeds[name], "half_width": ""})
    return out


def write_guards(path, guards, header):
    with open(path, "w", newline="", encoding="utf-8") as f:
        for line in header:
            f.write("# " + line + "\n")
        w = csv.DictWriter(f, fieldnames=FIELDS, lineterminator="\n")
        w.writeheader()
        for g in guards:
            w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in g.items()})


def read_guards(path):
    """(header lines, guards) of a guards file."""
    header, body = [], []
    with open(path, encoding="utf-8") as f:
        for line in f:
            (header if line.startswith("#") else body).append(line[2:].rstrip("\n") if line.startswith("#") else line)
    guards = []
    for r in csv.DictReader(body):
        g = dict(r)
        if g["kind"] == "mean":
            for k in ("value", "std", "half_width"):
                g[k] = _num(g[k])
        else:
            g["value"] = int(g["value"])
        g["n"] = int(g["n"])
        guards.append(g)
    return header, guards


def simultaneous_z(guards):
    """The two-sided normal quantile that makes the baseline's mean guards a simultaneous 95 %
    family (Bonferroni over the M means that have a value)."""
    m = sum(1 for g in guards if g["kind"] == "mean" and not math.isnan(g["value"]))
    return NormalDist().inv_cdf(1.0 - 0.05 / (2 * max(m, 1)))


def difference_half_width(before, after, z):
    """z times the standard error of the difference of two independent means."""
    if before["n"] <= 0 or after["n"] <= 0 or math.isnan(before["std"]) or math.isnan(after["std"]):
        return float("inf")
    return z * math.sqrt(before["std"] ** 2 / before["n"] + after["std"] ** 2 / after["n"])


def inside_one_sample_interval(before, after):
    """The baseline's own 95 % interval of its mean (informational only, see the module text)."""
    b, a = before["value"], after["value"]
    return abs(a - b) <= MEAN_RELATIVE * abs(b) or abs(a - b) <= before["half_width"]


def check_guard(before, after, z):
    """(passed, allowed) of one guard: after against before; z from simultaneous_z(baseline)."""
    if before["kind"] == "mean":
        b, a = before["value"], after["value"]
        half = difference_half_width(before, after, z)
        allowed = f"±2 % or ±{half:.4g} (simultaneous 95 %)"
        if math.isnan(b) or math.isnan(a):
            return math.isnan(b) and math.isnan(a), allowed
        diff = abs(a - b)
        return diff <= MEAN_RELATIVE * abs(b) or diff <= half, allowed
    return abs(after["value"] - before["value"]) <= COUNT_TOLERANCE, f"±{COUNT_TOLERANCE} seeds"


def fmt(g):
    if g is None:
        return "(missing)"
    if g["kind"] == "mean":
        return f"{g['value']:.6g}"
    return f"{g['value']}/{g['n']}"


def compare(before, after):
    """Rows (label, before, after, allowed, passed) for every guard of before; a guard that is gone
    fails. Guards only in after are new results and pass."""
    index = {guard_key(g): g for g in after}
    z = simultaneous_z(before)
    rows = []
    for b in before:
        a = index.get(guard_key(b))
        if a is None:
            rows.append((guard_label(b), fmt(b), fmt(None), "present", False))
            continue
        ok, allowed = check_guard(b, a, z)
        rows.append((guard_label(b), fmt(b), fmt(a), allowed, ok))
    return rows


def moved(before, after):
    """Lines 'label: before -> after' for every guard whose number changed."""
    index = {guard_key(g): g for g in after}
    lines = []
    for b in before:
        a = index.get(guard_key(b))
        if a is None:
            lines.append(f"{guard_label(b)}: {fmt(b)} -> (gone)")
        elif b["kind"] == "mean":
            same = (math.isnan(b["value"]) and math.isnan(a["value"])) or a["value"] == b["value"]
            if not same:
                rel = (a["value"] - b["value"]) / abs(b["value"]) * 100 if b["value"] else float("inf")
                lines.append(f"{guard_label(b)}: {fmt(b)} -> {fmt(a)} ({rel:+.2f} %)")
        elif a["value"] != b["value"]:
            lines.append(f"{guard_label(b)}: {fmt(b)} -> {fmt(a)}")
    known = {guard_key(b) for b in before}
    lines += [f"{guard_label(a)}: new, {fmt(a)}" for a in after if guard_key(a) not in known]
    return lines


def markdown(before, after):
    """Markdown tables for a results page: every claim count and every nonzero failed-run count,
    before and after, then the means that moved by more than 2 %, with their verdict."""
    index = {guard_key(g): g for g in after}
    lines = ["| claim | before | after |", "|---|---|---|"]
    lines += [f"| {b['table']} {b['name']} | {fmt(b)} | {fmt(index.get(guard_key(b)))} |"
              for b in before if b["kind"] == "claim"]
    lines += ["", "| runs failed | before | after |", "|---|---|---|"]
    for b in before:
        a = index.get(guard_key(b))
        if b["kind"] == "failed" and (b["value"] or (a and a["value"])):
            lines.append(f"| {b['table']} {short_case(b['case'])} | {fmt(b)} | {fmt(a)} |")
    lines += ["", "| mean moved by more than 2 % | before | after | change | allowed (simultaneous 95 %) | guard |",
              "|---|---|---|---|---|---|"]
    z = simultaneous_z(before)
    for b in before:
        a = index.get(guard_key(b))
        if b["kind"] != "mean" or a is None or math.isnan(b["value"]) or math.isnan(a["value"]):
            continue
        if abs(a["value"] - b["value"]) > MEAN_RELATIVE * abs(b["value"]):
            rel = (a["value"] - b["value"]) / abs(b["value"]) * 100 if b["value"] else float("inf")
            ok, _ = check_guard(b, a, z)
            lines.append(f"| {guard_label(b)} | {b['value']:.4g} | {a['value']:.4g} | {rel:+.1f} % | "
                         f"±{difference_half_width(b, a, z):.2g} | {'inside' if ok else 'FAIL'} |")
    return lines


def print_table(rows, out=sys.stdout):
    widths = [max(len(str(r[i])) for r in rows + [("guard", "before", "after", "allowed")]) for i in range(4)]
    line = "  ".join(f"{{:<{w}}}" for w in widths) + "  {}"
    print(line.format("guard", "before", "after", "allowed", "verdict"), file=out)
    for r in rows:
        print(line.format(r[0], r[1], r[2], r[3], "ok" if r[4] else "FAIL"), file=out)


def main(argv):
    if len(argv) < 2 or argv[1] not in ("compute", "compare", "moved", "markdown"):
        print(__doc__, file=sys.stderr)
        return 2
    try:
        if argv[1] == "compute":
            args = dict(zip(argv[3::2], argv[4::2]))
            if len(argv) != 11 or set(args) != {"-o", "--commit", "--date", "--seeds"}:
                print(__doc__, file=sys.stderr)
                return 2
            guards = guards_from_outputs(argv[2])
            write_guards(args["-o"], guards, [
                "Statistical guards of the seed-1 goldens (docs/guide/testing.md), written by scripts/rebaseline.sh",
                f"commit={args['--commit']} date={args['--date']} seeds={args['--seeds']}"])
            return 0
        if len(argv) not in (4, 5):
            print(__doc__, file=sys.stderr)
            return 2
        hb, before = read_guards(argv[2])
        ha, after = read_guards(argv[3])
        seeds = [next((w for l in h for w in l.split() if w.startswith("seeds=")), None) for h in (hb, ha)]
        if seeds[0] != seeds[1]:
            print(f"guards.py: the baseline has {seeds[0]}, this run {seeds[1]}: not comparable", file=sys.stderr)
            return 1
        if argv[1] == "markdown":
            print("\n".join(markdown(before, after)))
            return 0
        if argv[1] == "moved":
            lines = moved(before, after)
            print("\n".join(lines) if lines else "no guard number moved")
            return 0
        rows = compare(before, after)
        failed = [r for r in rows if not r[4]]
        shown = rows if "--all" in argv[4:] else failed
        if shown:
            print_table(shown)
        index = {guard_key(g): g for g in after}
        outside = [b for b in before if b["kind"] == "mean" and guard_key(b) in index
                   and not math.isnan(b["value"]) and not math.isnan(index[guard_key(b)]["value"])
                   and not inside_one_sample_interval(b, index[guard_key(b)])]
        print(f"{len(rows) - len(failed)} of {len(rows)} guards hold"
              + (f"; {len(failed)} FAIL" if failed else "") + f" (baseline: {' '.join(hb[1:])})")
        print(f"for information: {len(outside)} means outside the baseline's own 95 % interval "
              f"({', '.join(guard_label(b) for b in outside) or 'none'}); "
              f"the guard uses the simultaneous interval of the difference, z = {simultaneous_z(before):.3f}")
        return 1 if failed else 0
    except (GuardError, OSError, KeyError, ValueError) as e:
        print(f"guards.py: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
