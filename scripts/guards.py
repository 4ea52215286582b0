#!/usr/bin/env python3
"""The statistical guards of the seed-1 goldens (docs/guide/testing.md, "Golden values and
re-baselining"); scripts/rebaseline.sh runs the program and calls this for the logic.

A seed-1 golden file is a bit-level guard: any change that reorders floating-point work moves
it. What must not move is the statistics: over seeds 1-100 (the same seeds before and after),
per table,
  - every claim's per-seed verdicts: McNemar's exact paired test. Over the seeds evaluated in
    both runs, b seeds flip pass -> fail and c seeds fail -> pass; the two-sided p-value is
    p = min(1, 2 sum_{k <= min(b, c)} C(b + c, k) / 2^(b + c)) (p = 1 when b + c = 0), and the
    claim holds when p >= 0.05: the move is not significant at 5 %. The baseline keeps each
    claim's verdicts as a string, one character per seed ('1' pass, '0' fail, '-' not evaluated
    because a run of that seed failed);
  - every case's count of failed runs stays within 3 of the baseline. Not McNemar: a lost run
    is rare, and the exact test cannot reach 5 % below 6 one-way flips (0 -> 5 lost runs gives
    p = 0.0625), so it would allow more than the count does; the lost seeds are kept and printed;
  - every Monte Carlo mean of the tables' metrics stays within 2 % of the baseline's mean, or
    inside the simultaneous 95 % interval of the paired difference: over the n seeds where both
    runs have the metric, d_s = after_s - before_s, and |mean(d)| <= z_M std(d) / sqrt(n), z_M
    the two-sided normal quantile at 0.05 / M for the baseline's M mean guards (Bonferroni;
    3.81 for M = 360). The per-seed values are the baseline's guards_runs.csv beside
    guards.csv. Why simultaneous: the closed loop is chaotic in some metrics, so a change of one
    ulp re-draws them, and with hundreds of guards some always fall outside one-at-a-time
    intervals (one ulp added to the det_op barrier's drift failed 10 of 360 means that way,
    docs/guide/testing.md). Why paired: the seeds are the same, so a metric that a change does
    not re-draw differs seed by seed by far less than the seeds differ from each other. The
    baseline's own interval (mean +- 1.96 std / sqrt(n)) is still counted and printed, for
    information.

Usage:
  guards.py compute DIR -o FILE --commit C --date D --seeds S
        the guards from the `obs_track table` outputs in DIR (<name>_mc.csv, <name>_claims.csv,
        <name>_runs.csv), into FILE and, per seed, FILE's sibling <FILE without .csv>_runs.csv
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
from statistics import NormalDist, mean as _mean, stdev as _stdev

# The golden sets the guards stand behind: tests/golden/<name>_seed1.csv. The first three have
# per-seed claims (`obs_track table --claims`); the barrier study has none; "teams" is the team
# golden's (tests/golden/team_seed1.csv: three_trackers.yaml, a team's table, no claims).
TABLES = ["table1", "table2", "table3", "barriers", "teams"]
CLAIM_TABLES = {"table1", "table2", "table3"}

# The tables' metrics (the rows of the paper's tables and of the barrier study's pages).
METRICS = ["est_err_max_m", "est_err_mean_m", "track_err_min_m", "track_err_max_m", "track_err_mean_m",
           "obs_score_s", "obs_score_est_s", "obs_score_full_s", "filter_infeasible_steps"]
BARRIER_METRICS = ["obs_score_gramian_s", "ekf_pos_var_max_integral_m2s", "range_min_m"]
# A team's own summary columns (docs/model/teams.md, "Outputs") that its guards hold.
TEAM_METRICS = ["target_err_mean_m", "target_err_final_m", "target_err_worst_m", "pursuit_err_mean_m", "nees_mean",
                "messages_sent", "messages_delivered", "bytes_sent", "separation_min_m"]


def metrics_of(table):
    """The metrics a table's mean guards hold."""
    if table == "teams":
        return TEAM_METRICS
    return METRICS + (BARRIER_METRICS if table == "barriers" else [])


COUNT_TOLERANCE = 3      # failed runs
CLAIM_ALPHA = 0.05       # McNemar's exact test, two-sided
MEAN_RELATIVE = 0.02     # 2 %
Z95 = 1.959963984540054  # two-sided 95 % normal quantile

# per_seed: a claim's verdicts, one character a seed from the first ('1', '0', '-': not
# evaluated); a failed-run guard's lost seeds, space-separated; empty for a mean (its per-seed
# values are in the runs file beside the guards file: RUNS_FIELDS).
FIELDS = ["kind", "table", "case", "name", "value", "std", "n", "half_width", "per_seed"]
RUNS_FIELDS = ["table", "case", "seed"] + METRICS + BARRIER_METRICS + TEAM_METRICS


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


def _seed_range(text):
    first, last = (int(x) for x in text.split("-")) if "-" in text else (int(text),) * 2
    return first, last


def _round9(value):
    """A per-seed value as the runs file keeps it (9 significant digits; before and after alike)."""
    return float(f"{value:.9g}")


def guards_from_outputs(directory):
    """The guards of one run: a list of dicts with the FIELDS, each mean guard also holding its
    per-seed values (key "runs": {seed: value}, the seeds where the metric is a number)."""
    out = []
    for table in TABLES:
        mc = os.path.join(directory, table + "_mc.csv")
        runs_path = os.path.join(directory, table + "_runs.csv")
        for path in (mc, runs_path):
            if not os.path.exists(path):
                raise GuardError(f"{path}: no such file")
        with open(mc, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        with open(runs_path, newline="", encoding="utf-8") as f:
            per_run = list(csv.DictReader(f))
        metrics = metrics_of(table)
        first = last = None
        for r in rows:
            failed = int(float(r["runs_failed"]))
            first, last = _seed_range(r["seeds"])
            n = last - first + 1 - failed
            runs = [x for x in per_run if x["scenario"] == r["scenario"]]
            if len(runs) != last - first + 1:
                raise GuardError(f"{runs_path}: {len(runs)} rows of {r['scenario']}, expected {last - first + 1}")
            lost = [x["seed"] for x in runs if x[metrics[0]] == ""]
            if len(lost) != failed:
                raise GuardError(f"{runs_path}: {len(lost)} failed runs of {r['scenario']}, {mc} says {failed}")
            out.append({"kind": "failed", "table": table, "case": r["scenario"], "name": "runs_failed",
                        "value": failed, "std": "", "n": last - first + 1, "half_width": "", "per_seed": " ".join(lost)})
            for m in metrics:
                if m + "_mean" not in r:
                    raise GuardError(f"{mc}: no column {m}_mean")
                mean, std = _num(r[m + "_mean"]), _num(r[m + "_std"])
                if math.isnan(mean):
                    continue  # a barrier the scenario does not have
                half = Z95 * std / math.sqrt(n) if n > 0 else float("inf")
                values = {int(x["seed"]): _round9(_num(x[m])) for x in runs if x[m] != ""}
                out.append({"kind": "mean", "table": table, "case": r["scenario"], "name": m, "value": mean,
                            "std": std, "n": n, "half_width": half, "per_seed": "",
                            "runs": {k: v for k, v in values.items() if not math.isnan(v)}})
        if table in CLAIM_TABLES:
            path = os.path.join(directory, table + "_claims.csv")
            if not os.path.exists(path):
                raise GuardError(f"{path}: no such file")
            with open(path, newline="", encoding="utf-8") as f:
                reader = csv.DictReader(f)
                verdicts = {}
                for r in reader:
                    prefix = r["vehicle"] + ":" if "vehicle" in r else ""
                    for name, v in r.items():
                        if name in ("seed", "vehicle"):
                            continue
                        verdicts.setdefault(prefix + name, {})[int(r["seed"])] = int(v)
            for name, by_seed in verdicts.items():
                lo = first if first is not None else min(by_seed)
                hi = last if last is not None else max(by_seed)
                vector = "".join("-" if s not in by_seed else "1" if by_seed[s] else "0" for s in range(lo, hi + 1))
                out.append({"kind": "claim", "table": table, "case": "", "name": name, "value": sum(by_seed.values()),
                            "std": "", "n": len(by_seed), "half_width": "", "per_seed": vector})
    return out


def runs_file(path):
    """The per-seed values' file beside a guards file: guards.csv -> guards_runs.csv."""
    root, ext = os.path.splitext(path)
    return root + "_runs" + (ext or ".csv")


def write_guards(path, guards, header):
    """The guards file and, beside it (runs_file), the mean guards' per-seed values: one row per
    table, case and seed, a column per metric (empty: the run failed or has no such metric)."""
    with open(path, "w", newline="", encoding="utf-8") as f:
        for line in header:
            f.write("# " + line + "\n")
        w = csv.DictWriter(f, fieldnames=FIELDS, lineterminator="\n")
        w.writeheader()
        for g in guards:
            w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in g.items() if k in FIELDS})
    rows = {}
    for g in guards:
        if g["kind"] != "mean":
            continue
        for seed, v in g.get("runs", {}).items():
            rows.setdefault((g["table"], g["case"], seed), {})[g["name"]] = f"{v:.9g}"
    order = {}
    for g in guards:
        order.setdefault((g["table"], g["case"]), len(order))
    with open(runs_file(path), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(RUNS_FIELDS)
        for (table, case, seed) in sorted(rows, key=lambda k: (order[k[:2]], k[2])):
            values = rows[(table, case, seed)]
            w.writerow([table, case, seed] + [values.get(m, "") for m in RUNS_FIELDS[3:]])


def read_guards(path):
    """(header lines, guards) of a guards file, each mean guard with its per-seed values ("runs")
    from the runs file beside it (empty when there is none: a baseline from before the paired rule)."""
    header, body = [], []
    with open(path, encoding="utf-8") as f:
        for line in f:
            (header if line.startswith("#") else body).append(line[2:].rstrip("\n") if line.startswith("#") else line)
    per_seed = {}
    if os.path.exists(runs_file(path)):
        with open(runs_file(path), newline="", encoding="utf-8") as f:
            for r in csv.DictReader(f):
                for m in RUNS_FIELDS[3:]:
                    if r.get(m, "") != "" and not math.isnan(_num(r[m])):
                        per_seed.setdefault((r["table"], r["case"], m), {})[int(r["seed"])] = _num(r[m])
    guards = []
    for r in csv.DictReader(body):
        g = dict(r)
        g.setdefault("per_seed", "")
        g["per_seed"] = g["per_seed"] or ""
        if g["kind"] == "mean":
            for k in ("value", "std", "half_width"):
                g[k] = _num(g[k])
            g["runs"] = per_seed.get((g["table"], g["case"], g["name"]), {})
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


def mcnemar_p(b, c):
    """McNemar's exact two-sided p-value for b flips one way and c the other:
    min(1, 2 sum_{k <= min(b, c)} C(b + c, k) / 2^(b + c)); 1 when b + c = 0."""
    n = b + c
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, k) for k in range(min(b, c) + 1))
    return min(1.0, 2 * tail / 2 ** n)


def mcnemar_passes(b, c):
    """p >= 0.05, decided in integers (2 tail / 2^n >= 1 / 20 <=> 40 tail >= 2^n)."""
    n = b + c
    tail = sum(math.comb(n, k) for k in range(min(b, c) + 1))
    return n == 0 or 40 * tail >= 2 ** n


def claim_flips(before, after):
    """(b, c): the seeds evaluated in both where the claim goes pass -> fail and fail -> pass."""
    v, w = before["per_seed"], after["per_seed"]
    if not v or not w or len(v) != len(w):
        raise GuardError(f"{guard_label(before)}: no per-seed verdicts of the same seeds to pair "
                         f"({len(v)} and {len(w)} seeds)")
    b = sum(1 for x, y in zip(v, w) if x == "1" and y == "0")
    c = sum(1 for x, y in zip(v, w) if x == "0" and y == "1")
    return b, c


def paired_difference(before, after):
    """(mean, std, n) of after - before over the seeds where both have the metric."""
    common = sorted(set(before.get("runs", {})) & set(after.get("runs", {})))
    d = [after["runs"][s] - before["runs"][s] for s in common]
    if len(d) < 2:
        return (d[0] if d else float("nan")), float("nan"), len(d)
    return _mean(d), _stdev(d), len(d)


def difference_half_width(before, after, z):
    """z times the standard error of the paired difference's mean (infinite below two pairs)."""
    _, std, n = paired_difference(before, after)
    if n < 2 or math.isnan(std):
        return float("inf")
    return z * std / math.sqrt(n)


def inside_one_sample_interval(before, after):
    """The baseline's own 95 % interval of its mean (informational only, see the module text)."""
    b, a = before["value"], after["value"]
    return abs(a - b) <= MEAN_RELATIVE * abs(b) or abs(a - b) <= before["half_width"]


def check_guard(before, after, z):
    """(passed, allowed) of one guard: after against before; z from simultaneous_z(baseline)."""
    if before["kind"] == "mean":
        b, a = before["value"], after["value"]
        if math.isnan(b) or math.isnan(a):
            return math.isnan(b) and math.isnan(a), "both nan"
        if not before.get("runs") or not after.get("runs"):
            return False, "per-seed values of both runs (none in one: re-baseline with --init)"
        d, _, n = paired_difference(before, after)
        half = difference_half_width(before, after, z)
        allowed = f"±2 % or paired mean(d) {d:+.4g} within ±{half:.4g} (simultaneous 95 %, {n} seeds)"
        return abs(a - b) <= MEAN_RELATIVE * abs(b) or abs(d) <= half, allowed
    if before["kind"] == "claim":
        try:
            b, c = claim_flips(before, after)
        except GuardError as e:
            return False, str(e)
        return mcnemar_passes(b, c), f"McNemar b={b} c={c} p={mcnemar_p(b, c):.4g} >= {CLAIM_ALPHA}"
    return abs(after["value"] - before["value"]) <= COUNT_TOLERANCE, f"±{COUNT_TOLERANCE} runs"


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
        elif b["kind"] == "claim" and (a["value"] != b["value"] or (b["per_seed"] and a["per_seed"] != b["per_seed"])):
            try:
                fb, fc = claim_flips(b, a)
                flips = f" (b={fb} pass->fail, c={fc} fail->pass, McNemar p={mcnemar_p(fb, fc):.4g})"
            except GuardError:
                flips = ""
            lines.append(f"{guard_label(b)}: {fmt(b)} -> {fmt(a)}{flips}")
        elif b["kind"] == "failed" and (a["value"] != b["value"] or (b["per_seed"] and a["per_seed"] != b["per_seed"])):
            lines.append(f"{guard_label(b)}: {fmt(b)} -> {fmt(a)} (lost seeds: {b['per_seed'] or 'none'} -> "
                         f"{a['per_seed'] or 'none'})")
    known = {guard_key(b) for b in before}
    lines += [f"{guard_label(a)}: new, {fmt(a)}" for a in after if guard_key(a) not in known]
    return lines


def markdown(before, after):
    """Markdown tables for a results page: every claim count and every nonzero failed-run count,
    before and after, then the means that moved by more than 2 %, with their verdict."""
    index = {guard_key(g): g for g in after}
    lines = ["| claim | before | after | pass -> fail (b) | fail -> pass (c) | McNemar p | guard |",
             "|---|---|---|---|---|---|---|"]
    for b in before:
        if b["kind"] != "claim":
            continue
        a = index.get(guard_key(b))
        try:
            fb, fc = claim_flips(b, a) if a else (None, None)
        except GuardError:
            fb = fc = None
        flips = (f"{fb} | {fc} | {mcnemar_p(fb, fc):.4g} | {'holds' if mcnemar_passes(fb, fc) else 'FAIL'}"
                 if fb is not None else "- | - | - | FAIL")
        lines.append(f"| {b['table']} {b['name']} | {fmt(b)} | {fmt(a)} | {flips} |")
    lines += ["", "| runs failed | before | after |", "|---|---|---|"]
    for b in before:
        a = index.get(guard_key(b))
        if b["kind"] == "failed" and (b["value"] or (a and a["value"])):
            lines.append(f"| {b['table']} {short_case(b['case'])} | {fmt(b)} | {fmt(a)} |")
    lines += ["", "| mean moved by more than 2 % | before | after | change | paired mean difference | "
              "allowed (simultaneous 95 %) | guard |", "|---|---|---|---|---|---|---|"]
    z = simultaneous_z(before)
    for b in before:
        a = index.get(guard_key(b))
        if b["kind"] != "mean" or a is None or math.isnan(b["value"]) or math.isnan(a["value"]):
            continue
        if abs(a["value"] - b["value"]) > MEAN_RELATIVE * abs(b["value"]):
            rel = (a["value"] - b["value"]) / abs(b["value"]) * 100 if b["value"] else float("inf")
            ok, _ = check_guard(b, a, z)
            d = paired_difference(b, a)[0]
            lines.append(f"| {guard_label(b)} | {b['value']:.4g} | {a['value']:.4g} | {rel:+.1f} % | {d:+.3g} | "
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
              f"the guard uses the simultaneous interval of the paired difference, z = {simultaneous_z(before):.3f}; "
              f"claims: McNemar's exact test, p >= {CLAIM_ALPHA}")
        return 1 if failed else 0
    except (GuardError, OSError, KeyError, ValueError) as e:
        print(f"guards.py: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
