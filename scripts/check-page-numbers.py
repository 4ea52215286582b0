#!/usr/bin/env python3
"""A results page states no number that its data does not give (ctest: docs_numbers_from_data).

The numbers of a results page's tables and of its directives come from the run's data by
construction (render-results.py, render-localization.py, ...). What can drift is a number a
person typed into the prose around them: "3 of 49 runs lost" beside a table that now shows 5 of
50. This check reads what a person typed, and nothing else:

  - a template docs/results/src/<page>.md.in: its text outside the {{...}} directives;
  - a renderer (scripts/render-localization.py, render-teams.py, render-calibration.py): the
    constant parts of its string literals and f-strings (what it prints around the values);
  - a page with neither (a dated measurement record, written by hand): its prose, outside its
    tables and its quoted output blocks.

Each typed number must be one of:
  1. given by the page's data: equal, after rounding to the decimals typed, to a number in one
     of the page's data files (for a template, the files its directives name; for a renderer,
     its data folder; for a hand-written record, its own tables and quoted output blocks), or
     that number as a percentage;
  2. an input the page names: a number in a scenario, config or script file whose path the source
     names (a seed count, a time step, a threshold: the run's settings, not its results);
  3. structural: a label's number (Table II, Figure 3, Eq. 17, Section IV-B, step 2), a date or a
     clock time, or a whole number from 0 to 12 (too common in settings and prose to check by
     value: counts of runs must be rendered from the data, and a count typed below 13 is not
     caught by this check).

A dated record is the exception, and says so: a trace or a one-off measurement whose outputs were
not kept (a seed traced by hand, a timing of that day, a whole page that is a measurement
record) stands between `<!-- record YYYY-MM-DD: why -->` and `<!-- /record -->`. Its numbers are
quoted as measured then and counted (the summary line gives how many each source quotes); the
date must be one the page states where a reader sees it, and every record must be closed.

Numbers inside `code`, fenced blocks, link targets and Markdown tables are not typed prose and
are skipped. A finding names the source, its line and the number:

  docs/results/src/table1.md.in:36: states 92, which none of its data gives (data: table1.md, ...)

Usage: check-page-numbers.py [--list]   (--list: every typed number with how it was accounted for)
       check-page-numbers.py --self-test  (the check on constructed sources with known answers)
"""
import ast
import glob
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "docs", "results")
SRC = os.path.join(RESULTS, "src")
DATA = os.path.join(RESULTS, "data")

# Pages drawn by a renderer script from one data folder.
RENDERERS = {
    "localization.md": ("scripts/render-localization.py", "localization"),
    "teams.md": ("scripts/render-teams.py", "teams"),
    "calibration.md": ("scripts/render-calibration.py", "calibration"),
}

# A data file with more numbers than this is a trace (a path, a time series): almost any
# two-decimal number occurs in it, so matching against it would prove nothing.
MAX_NUMBERS_PER_FILE = 20000

NUMBER = re.compile(r"(?<![\w.\-−])([-−]?\d+(?:\.\d+)?)(?![\w]|\.\d)")
DATA_NUMBER = re.compile(r"[-−]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")
# Labels whose number is a name, not a quantity.
LABEL = re.compile(r"(?:Tables?|Figures?|Figs?\.|Eqs?\.|Equations?|Sections?|Sec\.|Items?|items?|steps?|Steps?|"
                   r"pass|round|stage|Stage|Case|case|Claim|claims?|columns?|rows?|line|lines|session|"
                   r"stop|Part|part|version|schema_version|Debian|C\+\+|CMake|Eigen|SUNDIALS|Catch2|yaml-cpp|"
                   r"Python|python3|Slurm|chapter|Chapter|level|Level)\s*\(?$")
DATE = re.compile(r"\d{4}-\d{2}-\d{2}(?:[ T]\d{2}:\d{2}(?::\d{2})?)?|\b\d{1,2}:\d{2}(?::\d{2})?\b")
INPUT_PATH = re.compile(r"((?:scenarios|configs|scripts)/[\w./{},-]*(?:\.(?:yaml|sh|csv|py)|/))")
# A dated record inside a rendered page: a trace or a one-off measurement of that date whose
# outputs were not kept, so its numbers are quoted as they were measured, not rendered.
RECORD_OPEN = re.compile(r"<!-- record (\d{4}-\d{2}-\d{2})\b[^>]*-->")
RECORD_CLOSE = re.compile(r"<!-- /record -->")
DATA_NAME = re.compile(r"([\w./-]+\.(?:csv|md|txt|json))")


def decimals(token):
    return len(token.split(".")[1]) if "." in token else 0


def as_float(token):
    return float(token.replace("−", "-"))


def numbers_in(text):
    """Every number of a data text, as floats."""
    found = set()
    for m in DATA_NUMBER.finditer(text):
        try:
            found.add(float(m.group(0).replace("−", "-")))
        except ValueError:
            pass
    return found


def prose_numbers(text):
    """(line number, token, text before it on the line) for every number of `text`'s prose."""
    out = []
    fenced = False
    record = None
    for n, line in enumerate(text.splitlines(), 1):
        opened = RECORD_OPEN.search(line)
        if opened:
            record = opened.group(1)
            continue
        if RECORD_CLOSE.search(line):
            record = None
            continue
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if fenced or line.lstrip().startswith("|"):
            continue
        line = re.sub(r"`[^`]*`", lambda m: " " * len(m.group(0)), line)
        line = re.sub(r"\]\([^)]*\)", lambda m: "]" + " " * (len(m.group(0)) - 1), line)
        line = re.sub(r"<!--.*?-->", lambda m: " " * len(m.group(0)), line)
        line = re.sub(r"https?://\S+", lambda m: " " * len(m.group(0)), line)
        line = DATE.sub(lambda m: " " * len(m.group(0)), line)
        for m in NUMBER.finditer(line):
            out.append((n, m.group(1), line[:m.start()], record, line[m.end():]))
    return out


def structural(token, before, after=""):
    value = as_float(token)
    if "." not in token and 0 <= value <= 12:
        return True
    if LABEL.search(before.rstrip()):
        return True
    # Geometry, not a result: a half or a whole turn, a right angle.
    if value in (90, 180, 360) and after.lstrip().startswith(("°", "deg")):
        return True
    # A range's or a list's second member after a label: "Tables I-III", "Eqs. 17-18".
    if re.search(r"(?:Eqs?\.|Tables?|Figures?|Sections?)\s*\(?[\dIVX]+[-–, and]+$", before.rstrip()):
        return True
    # Ordinals and the second member of a seed range ("seeds 1-100", "1-20") are settings of
    # the run that the data cannot give; a range's upper end is checked as an input below.
    return False


def given(token, pool):
    value = as_float(token)
    d = decimals(token)
    half = 0.5 * 10 ** (-d) * (1 + 1e-9)
    for v in (value, value / 100.0):
        # A typed number matches a data number that rounds to it at the typed decimals.
        for x in pool:
            if abs(x - v) <= half * (1 if v == value else 0.01):
                return True
    return False


class Pool:
    """The numbers of a set of files, read once."""

    cache = {}

    @classmethod
    def of(cls, path):
        if path not in cls.cache:
            try:
                text = open(path, encoding="utf-8", errors="replace").read()
            except OSError:
                cls.cache[path] = None
                return None
            found = numbers_in(text)
            cls.cache[path] = found if len(found) <= MAX_NUMBERS_PER_FILE else None
        return cls.cache[path]


def sorted_pool(paths):
    pool = set()
    used = []
    for p in paths:
        found = Pool.of(p)
        if found is not None:
            pool |= found
            used.append(os.path.relpath(p, ROOT))
    return sorted(pool), used


def expand_braces(path):
    m = re.search(r"\{([^{}]*)\}", path)
    if not m:
        return [path]
    return [x for alt in m.group(1).split(",") for x in expand_braces(path[:m.start()] + alt + path[m.end():])]


def input_files(text):
    files = []
    for m in INPUT_PATH.finditer(text):
        for p in expand_braces(m.group(1)):
            full = os.path.join(ROOT, p)
            if os.path.isfile(full):
                files.append(full)
            elif os.path.isdir(full):
                # A folder of scenarios named as a whole: its files are the inputs.
                files += sorted(glob.glob(os.path.join(full, "*.yaml")))
    return files


def template_source(page):
    path = os.path.join(SRC, page + ".in")
    text = open(path, encoding="utf-8").read()
    data = set()
    for d in re.findall(r"\{\{(.*?)\}\}", text, flags=re.S):
        for name in DATA_NAME.findall(d):
            full = os.path.join(DATA, name)
            if os.path.isfile(full):
                data.add(full)
    # A directive's text counts as data, not typed prose; blank it where it stood.
    typed = re.sub(r"\{\{.*?\}\}", lambda m: re.sub(r"[^\n]", " ", m.group(0)), text, flags=re.S)
    return path, typed, sorted(data) + input_files(text)


def renderer_source(page):
    script, folder = RENDERERS[page]
    path = os.path.join(ROOT, script)
    code = open(path, encoding="utf-8").read()
    tree = ast.parse(code)
    # The constant parts of strings, each on its own source line so that findings are located.
    lines = [""] * (code.count("\n") + 2)
    formatted = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.JoinedStr):
            for part in node.values:
                if isinstance(part, ast.FormattedValue):
                    formatted.add(id(part.value))
                    if isinstance(part.format_spec, ast.JoinedStr):
                        for spec in part.format_spec.values:
                            formatted.add(id(spec))
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in formatted:
            # Format specs (".3f") and dictionary keys are not prose; prose has a space or a word.
            if re.fullmatch(r"[\w.%+-]*", node.value):
                continue
            lines[node.lineno] += " " + node.value.replace("\n", " ")
    typed = "\n".join(lines[1:])
    folder_path = os.path.join(DATA, folder)
    data = [os.path.join(d, f) for d, _, fs in os.walk(folder_path) for f in fs]
    return path, typed, sorted(data) + input_files(code)


def quoted_pool(page):
    """The page's own tables and quoted output blocks (as rendered), as a pseudo data file."""
    text = open(os.path.join(RESULTS, page), encoding="utf-8").read()
    quoted = []
    fenced = False
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if fenced or line.lstrip().startswith("|"):
            quoted.append(line)
    own = os.path.join(DATA, "_quoted_" + page)
    Pool.cache[own] = numbers_in("\n".join(quoted))
    return own


def record_source(page):
    path = os.path.join(RESULTS, page)
    return path, open(path, encoding="utf-8").read(), input_files(open(path, encoding="utf-8").read())


def findings(rel, typed, visible, pool, used, records, listing=False):
    """The problems of one source: `typed` is what a person typed, `visible` the page a reader
    sees, `pool` the sorted numbers of its data (`used`: their files, for the message)."""
    problems = []
    # A record's date must be one the reader is told, not only a comment's.
    shown = re.sub(r"<!--.*?-->", "", visible, flags=re.S)
    for m in RECORD_OPEN.finditer(typed):
        if m.group(1) not in shown:
            problems.append(f"{rel}: a record of {m.group(1)}, a date its page does not state")
    opened, closed = len(RECORD_OPEN.findall(typed)), len(RECORD_CLOSE.findall(typed))
    if opened != closed:
        problems.append(f"{rel}: {opened} records opened, {closed} closed")
    for n, token, before, record, after in prose_numbers(typed):
        if record:
            how = f"record of {record}"
            records[rel] = records.get(rel, 0) + 1
        elif structural(token, before, after):
            how = "structural"
        elif given(token, pool):
            how = "given"
        else:
            how = None
            names = ", ".join(os.path.basename(u).replace("_quoted_", "quoted in ") for u in used) or "none"
            if len(names) > 160:
                names = names[:157] + "..."
            problems.append(f"{rel}:{n}: states {token}, which none of its data gives (data: {names})")
        if listing:
            print(f"{rel}:{n}: {token}: {how or 'NOT GIVEN'}")
    return problems


def check(listing=False, records=None):
    problems = []
    records = {} if records is None else records
    pages = sorted(os.path.basename(p) for p in glob.glob(os.path.join(RESULTS, "*.md")))
    defaults = sorted(glob.glob(os.path.join(ROOT, "configs", "*.yaml")))
    for page in pages:
        if os.path.exists(os.path.join(SRC, page + ".in")):
            path, typed, sources = template_source(page)
        elif page in RENDERERS:
            path, typed, sources = renderer_source(page)
        else:
            path, typed, sources = record_source(page)
        pool, used = sorted_pool([quoted_pool(page)] + sources + defaults)
        visible = open(os.path.join(RESULTS, page), encoding="utf-8").read()
        problems += findings(os.path.relpath(path, ROOT), typed, visible, pool, used, records, listing)
    return problems


def self_test():
    """The check on constructed sources with known answers, so that it cannot pass by accident."""
    pool = sorted({5.0, 50.0, 0.6455, 13.0105, 0.24})
    cases = [
        ("5 of 50 runs were lost.", 0),
        ("3 of 49 runs were lost.", 1),           # 49: the drift this check exists for
        ("mean 0.646 m, score 13.0 s, 13.01 s.", 0),
        ("mean 0.64 m.", 1),                      # 0.6455 gives 0.65 at two decimals, not 0.64
        ("score 12.7 s.", 1),
        ("on 24 % of the seeds.", 0),             # a share as a percentage
        ("Table 17, Eq. 23, step 2, 2026-12-15 12:30.", 0),
        ("swings the line of sight by 180°.", 0),
        ("`--seeds 1-777` in code, [a link](x/777.md).", 0),
        ("<!-- record 2026-12-15: x -->\n777 of 888\n<!-- /record -->\nmeasured 2026-12-15", 0),
        ("<!-- record 2026-12-15: x -->\n777 of 888\n<!-- /record -->", 1),   # a date not stated
        ("<!-- record 2026-12-15: x -->\n777 of 888, 2026-12-15", 1),          # never closed
        ("| 777 | 888 |", 0),                     # a table row is not prose
    ]
    failed = 0
    for text, expected in cases:
        got = findings("case", text, text, pool, ["data.csv"], {})
        if len(got) != expected:
            failed += 1
            print(f"self-test: {text!r}: {len(got)} findings, expected {expected}: {got}")
    # A real page with one number changed is caught: the claims of Table II's reading, rendered.
    page = "glider-paper-text.md"
    path, typed, sources = template_source(page)
    pool, used = sorted_pool([quoted_pool(page)] + sources)
    visible = open(os.path.join(RESULTS, page), encoding="utf-8").read()
    before = findings("page", typed, visible, pool, used, {})
    changed = typed.replace("at 3 m and 0.5 m of noise", "at 3 m and 0.5 m of noise (9137 runs)", 1)
    after = findings("page", changed, visible, pool, used, {})
    if before or len(after) != 1 or "9137" not in after[0]:
        failed += 1
        print(f"self-test: the glider page with a typed count added: {before} then {after}")
    print(f"check-page-numbers --self-test: {len(cases) + 1 - failed} of {len(cases) + 1} cases right")
    return 1 if failed else 0


def main():
    if "--self-test" in sys.argv[1:]:
        return self_test()
    records = {}
    problems = check(listing="--list" in sys.argv[1:], records=records)
    for p in problems:
        print(p)
    if problems:
        print(f"check-page-numbers: {len(problems)} typed numbers that no data gives", file=sys.stderr)
        return 1
    quoted = ", ".join(f"{k} {v}" for k, v in sorted(records.items())) or "none"
    print("check-page-numbers: every typed number of docs/results/ is given by its data, an input or a label;"
          f" quoted in dated records: {quoted}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
