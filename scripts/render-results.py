#!/usr/bin/env python3
"""Renders docs/results/*.md from docs/results/src/*.md.in and the data of one reproduce run.

The numbers on a results page come from the CSV and Markdown files that `scripts/reproduce.sh`
copied into docs/results/data/ (with RUN_INFO: the date, commit and machine of that run). A
template is Markdown with directives in double braces, each replaced by text computed from the
data:

  {{table FILE}}                    the Markdown table of FILE (as `obs_track table --markdown` wrote it)
  {{claims FILE}}                   the claim pass rates that FILE lists, as a table
  {{text FILE}}                     FILE as it is (a command's printed output, inside a ```text block)
  {{value FILE ROW COLUMN FORMAT}}  one cell of a CSV: the row whose first column is ROW, e.g.
                                    {{value table1_mc.csv table1/output_cbf track_err_mean_m_mean .3f}}
  {{pm FILE ROW COLUMN FORMAT}}     COLUMN_mean ± COLUMN_std of a table CSV
  {{run date}}, {{run commit}}, ... a field of RUN_INFO
  {{py EXPRESSION}}                 a Python expression over the helpers below (pivot tables of sweeps)

Usage: render-results.py [--check]
       render-results.py --collect RESULTS_DIR   (scripts/reproduce.sh: copy the run's data, then render)
With --check nothing is written: exit code 1 when a page differs from its rendering, or a
template names data that does not exist (ctest: docs_results_current).
"""
import csv
import math
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "docs", "results")
SRC = os.path.join(RESULTS, "src")
DATA = os.path.join(RESULTS, "data")


class RenderError(Exception):
    pass


def data_path(name):
    path = os.path.join(DATA, name)
    if not os.path.exists(path):
        raise RenderError(f"docs/results/data/{name}: no such file (run scripts/reproduce.sh)")
    return path


_csv_cache = {}


def rows(name):
    """The rows of a CSV in data/, as dicts."""
    if name not in _csv_cache:
        with open(data_path(name), newline="", encoding="utf-8") as f:
            _csv_cache[name] = list(csv.DictReader(f))
    return _csv_cache[name]


def row(name, key):
    """The row whose first column is `key`, or a scenario path ending in /KEY.yaml (so that
    table1/output_cbf names scenarios/paper/table1/output_cbf.yaml)."""
    matches = [r for r in rows(name) if next(iter(r.values())) == key]
    if not matches:
        matches = [r for r in rows(name) if next(iter(r.values())).endswith("/" + key + ".yaml")]
    if len(matches) != 1:
        raise RenderError(f"docs/results/data/{name}: {'no' if not matches else 'more than one'} row '{key}'")
    return matches[0]


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def fmt(x, spec):
    if isinstance(x, str):
        x = number(x)
    if math.isnan(x):
        return "-"
    return format(x, spec)


def value(name, key, column, spec):
    r = row(name, key)
    if column not in r:
        raise RenderError(f"docs/results/data/{name}: no column '{column}'")
    return fmt(r[column], spec)


def pm(name, key, column, spec):
    return f"{value(name, key, column + '_mean', spec)} ± {value(name, key, column + '_std', spec)}"


def table(name):
    lines = [l for l in open(data_path(name), encoding="utf-8").read().splitlines() if l.startswith("|")]
    if not lines:
        raise RenderError(f"docs/results/data/{name}: no Markdown table")
    return "\n".join(lines)


def claims(name):
    """The claims block(s) that `obs_track table` appends to its Markdown: one table row per claim;
    with several blocks (Table III's "unicycle (T1):" and "glider (T2):") the block's name first."""
    found = []
    section = ""
    for line in open(data_path(name), encoding="utf-8"):
        line = line.rstrip("\n")
        head = re.match(r"^(\S.*\(T\d\)):$", line)
        if head:
            section = head.group(1)
            continue
        m = re.match(r"^\s+(\S+)\s+(\d+)/(\d+) \(\s*[\d.]+%\)\s+(.*)$", line)
        if m:
            found.append((section,) + m.groups())
    if not found:
        raise RenderError(f"docs/results/data/{name}: no claims")
    with_section = any(f[0] for f in found)
    out = ["| " + ("case | " if with_section else "") + "claim | holds on (seeds) | what is checked per seed |",
           "|---" * (4 if with_section else 3) + "|"]
    for sec, c, k, n, text in found:
        out.append("| " + (sec + " | " if with_section else "") + f"{c} | {k}/{n} | {text} |")
    return "\n".join(out)


def pivot(name, row_key, col_key, cell, row_title=None, col_titles=None, where=None):
    """A table of a sweep's runs.csv (or aggregate.csv): one row per value of row_key, one column
    per value of col_key (in order of appearance; either may be a function of the row), each
    cell cell(list of matching rows)."""
    def key_fn(k):
        return k if callable(k) else (lambda r: r[k])
    rk, ck = key_fn(row_key), key_fn(col_key)
    data = [r for r in rows(name) if where is None or where(r)]
    row_values = list(dict.fromkeys(rk(r) for r in data))
    col_values = list(dict.fromkeys(ck(r) for r in data))
    titles = col_titles or col_values
    if len(titles) != len(col_values):
        raise RenderError(f"docs/results/data/{name}: {len(col_values)} columns, {len(titles)} titles")
    out = ["| " + (row_title or str(row_key)) + " | " + " | ".join(titles) + " |",
           "|---" * (len(col_values) + 1) + "|"]
    for rv in row_values:
        cells = [cell([r for r in data if rk(r) == rv and ck(r) == cv]) for cv in col_values]
        out.append(f"| {rv} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def mean(values):
    values = [number(v) for v in values]
    return sum(values) / len(values) if values else math.nan


def agg_table(key, key_title, columns):
    """A table of sweeps' aggregate.csv files, one row per value of the varied key `key`:
    columns is a list of (title, file, column, format); a column shows COLUMN_mean ± COLUMN_std,
    or just COLUMN when it names a statistic (ends in _mean, _max, ...)."""
    keys = list(dict.fromkeys(r[key] for (_, f, _, _) in columns for r in rows(f)))
    out = ["| " + key_title + " | " + " | ".join(c[0] for c in columns) + " |", "|---" * (len(columns) + 1) + "|"]
    for k in keys:
        cells = []
        for title, f, column, spec in columns:
            match = [r for r in rows(f) if r[key] == k]
            if not match:
                cells.append("-")
                continue
            r = match[0]
            if column in r:
                cells.append(fmt(r[column], spec))
            elif column + "_mean" in r:
                cells.append(f"{fmt(r[column + '_mean'], spec)} ± {fmt(r[column + '_std'], spec)}")
            else:
                raise RenderError(f"docs/results/data/{f}: no column '{column}'")
        out.append(f"| {k} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def rows_table(name, row_specs, col_specs):
    """A table of chosen rows and computed columns of a table CSV: row_specs is a list of
    (title, scenario), col_specs a list of (title, function of the row's dict -> text)."""
    out = ["| | " + " | ".join(c[0] for c in col_specs) + " |", "|---" * (len(col_specs) + 1) + "|"]
    for title, key in row_specs:
        r = row(name, key)
        out.append(f"| {title} | " + " | ".join(f(r) for _, f in col_specs) + " |")
    return "\n".join(out)


def col(r, column, spec):
    if column not in r:
        raise RenderError(f"no column '{column}'")
    return fmt(r[column], spec)


def colpm(r, column, spec):
    return f"{col(r, column + '_mean', spec)} ± {col(r, column + '_std', spec)}"


OBSERVABILITY_KINDS = ("det_op", "inverse_condition", "covariance")


def left_set(r):
    """The observability barrier's left-set samples, mean per run (largest run); '-' without one."""
    for k in OBSERVABILITY_KINDS:
        c = f"barrier_{k}_left_set_steps"
        if c + "_mean" in r and not math.isnan(number(r[c + "_mean"])):
            return f"{fmt(r[c + '_mean'], '.1f')} (max {fmt(r[c + '_max'], '.0f')})"
    return "-"


def seeds_ok(r):
    a, _, b = r["seeds"].partition("-")
    return (int(b or a) - int(a) + 1) - number(r.get("runs_failed", "0"))


def total(r, column):
    """A column's sum over the completed runs of a table row (mean x runs), '-' when NaN."""
    m = number(r[column + "_mean"])
    return "-" if math.isnan(m) else f"{m * seeds_ok(r):.0f}"


def case_runs(name, case):
    """The per-run rows of one scenario in a table's --runs file (case: rov/output_nocbf)."""
    found = [r for r in rows(name) if r["scenario"].endswith("/" + case + ".yaml")]
    if not found:
        raise RenderError(f"docs/results/data/{name}: no runs of '{case}'")
    return found


def values(name, case, column, keep=lambda v: True):
    """A column of one scenario's runs (case_runs), as numbers, those that `keep` accepts."""
    return [v for v in (number(r[column]) for r in case_runs(name, case)) if keep(v)]


def md_rows(name):
    """The rows of a Markdown table in data/ (the first table of the file), as dicts by header."""
    lines = [l for l in open(data_path(name), encoding="utf-8").read().splitlines() if l.startswith("|")]
    if len(lines) < 3:
        raise RenderError(f"docs/results/data/{name}: no Markdown table")
    cells = lambda l: [c.strip() for c in l.strip().strip("|").split("|")]
    head = cells(lines[0])
    return [dict(zip(head, cells(l))) for l in lines[2:]]


def md_cell(name, match, column):
    """The cell `column` of the one row of a Markdown table whose cells equal `match` (a dict)."""
    found = [r for r in md_rows(name) if all(r.get(k) == v for k, v in match.items())]
    if len(found) != 1 or column not in found[0]:
        raise RenderError(f"docs/results/data/{name}: {'no' if not found else 'not one'} row {match} with '{column}'")
    return found[0][column]


def runaway(depth, noise, error, column):
    """A cell of the runaway study's table (glider_runaway_table.md): depth reference, range std
    and initial error as the table spells them."""
    return md_cell("glider_runaway_table.md", {"depth reference": depth, "range std (m)": noise,
                                                "initial estimation error (m)": error}, column)


def holds(name, claim):
    """On how many seeds a claim holds in a claims CSV (one row a seed, 1 where it holds)."""
    return sum(1 for r in rows(name) if r[claim] == "1")


def run_info():
    info = {}
    for line in open(data_path("RUN_INFO"), encoding="utf-8"):
        if "=" in line:
            k, v = line.rstrip("\n").split("=", 1)
            info[k] = v
    return info


HELPERS = {"rows": rows, "row": row, "value": value, "pm": pm, "fmt": fmt, "number": number,
           "table": table, "claims": claims, "pivot": pivot, "agg_table": agg_table, "rows_table": rows_table, "col": col, "colpm": colpm, "left_set": left_set,
           "total": total, "seeds_ok": seeds_ok, "math": math, "mean": mean, "case_runs": case_runs,
           "values": values, "holds": holds, "md_rows": md_rows, "md_cell": md_cell,
           "runaway": runaway}


def directive(text):
    words = text.split()
    kind, args = words[0], words[1:]
    if kind == "table":
        return table(*args)
    if kind == "claims":
        return claims(*args)
    if kind == "text":
        return open(data_path(args[0]), encoding="utf-8").read().rstrip("\n")
    if kind == "value":
        return value(*args)
    if kind == "pm":
        return pm(*args)
    if kind == "run":
        info = run_info()
        if args[0] not in info:
            raise RenderError(f"RUN_INFO has no '{args[0]}'")
        return info[args[0]]
    if kind == "py":
        return str(eval(text[len("py"):].strip(), dict(HELPERS)))
    raise RenderError(f"unknown directive '{kind}'")


def render(template_name):
    text = open(os.path.join(SRC, template_name), encoding="utf-8").read()
    page = template_name[:-len(".md.in")]

    def replace(m):
        try:
            return directive(m.group(1).strip())
        except RenderError as e:
            raise RenderError(f"docs/results/src/{template_name}: {{{{{m.group(1).strip()}}}}}: {e}")
    body = re.sub(r"\{\{(.*?)\}\}", replace, text, flags=re.S)
    info = run_info()
    head = (f"<!-- Generated by scripts/render-results.py from docs/results/src/{template_name} and the data of "
            f"the run of {info.get('date', '?')}; edit the template, not this page. -->\n\n")
    return page + ".md", head + body


# What a reproduce run leaves in results/ that the pages use: (file in results/, name in data/,
# the columns to keep of a large CSV or None for all).
DATA_FILES = [
    (f"{t}{suffix}", f"{t}{suffix}", None)
    for t in ("table1", "table2", "table2_brisk", "table2_current_depth", "table3", "auv", "rov")
    for suffix in (".csv", ".md", "_mc.csv", "_mc.md", "_claims.csv")
] + [
    ("rov_runs.csv", "rov_runs.csv", ["scenario", "seed", "est_err_mean_m", "track_err_mean_m", "obs_score_s"]),
    ("barriers_mc.csv", "barriers_mc.csv", None),
    ("barriers_glider_mc.csv", "barriers_glider_mc.csv", None),
    ("barriers_glider_depth3_mc.csv", "barriers_glider_depth3_mc.csv", None),
    ("beta_sweep_unicycle/aggregate.csv", "beta_sweep_unicycle_aggregate.csv", None),
    ("beta_sweep_glider/aggregate.csv", "beta_sweep_glider_aggregate.csv", None),
    ("study_noise_gain/runs.csv", "study_noise_gain_runs.csv",
     ["run", "status", "noise.range_std", "filter.type", "filter.gamma", "seed", "track_err_max_m",
      "track_err_mean_m", "est_err_mean_m", "obs_score_s"]),
    ("glider_claims_summary.md", "glider_claims_summary.md", None),
    ("glider_runaway_table.md", "glider_runaway_table.md", None),
    ("glider_runaway_turn_rate_table.md", "glider_runaway_turn_rate_table.md", None),
    ("runs/glider_runaway/nocbf/summary.csv", "glider_seed7_nocbf_summary.csv", None),
    ("runs/glider_runaway/cbf/summary.csv", "glider_seed7_cbf_summary.csv", None),
    ("bench_table3.txt", "bench_table3.txt", None),
    ("bench_paper.txt", "bench_paper.txt", None),
    ("bench_process.txt", "bench_process.txt", None),
    ("RUN_INFO", "RUN_INFO", None),
]
OPTIONAL_DATA = {"table2_brisk.csv", "table2_brisk.md", "table2_brisk_claims.csv"}


def collect(results):
    os.makedirs(DATA, exist_ok=True)
    for source, dest, columns in DATA_FILES:
        src = os.path.join(results, source)
        if not os.path.exists(src):
            if dest in OPTIONAL_DATA:
                continue
            print(f"render-results: {src}: no such file (did reproduce.sh finish?)", file=sys.stderr)
            sys.exit(1)
        tmp = os.path.join(DATA, "." + dest + ".tmp")
        if columns is None:
            with open(src, "rb") as f, open(tmp, "wb") as g:
                g.write(f.read())
        else:
            with open(src, newline="", encoding="utf-8") as f, open(tmp, "w", newline="", encoding="utf-8") as g:
                reader = csv.DictReader(f)
                writer = csv.DictWriter(g, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
                writer.writeheader()
                for r in reader:
                    writer.writerow(r)
        os.replace(tmp, os.path.join(DATA, dest))


def main():
    if sys.argv[1:2] == ["--collect"]:
        if len(sys.argv) != 3:
            print(__doc__, file=sys.stderr)
            sys.exit(2)
        collect(sys.argv[2])
    check = "--check" in sys.argv[1:]
    stale = []
    try:
        pages = [render(t) for t in sorted(os.listdir(SRC)) if t.endswith(".md.in")]
    except RenderError as e:
        print(f"render-results: {e}", file=sys.stderr)
        sys.exit(1)
    for name, text in pages:
        path = os.path.join(RESULTS, name)
        old = open(path, encoding="utf-8").read() if os.path.exists(path) else None
        if old == text:
            continue
        if check:
            stale.append(name)
            continue
        with open(path + ".tmp", "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(path + ".tmp", path)
        print(f"wrote docs/results/{name}")
    if stale:
        print("render-results: out of date (run scripts/render-results.py): " +
              ", ".join("docs/results/" + s for s in stale), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
