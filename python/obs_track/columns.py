"""The output columns' units and meanings, from the list obs_track's reference is generated
from (docs/reference/src/columns.txt, installed beside this module as columns.txt; the reference
page is docs/reference/output-columns.md). ``units(column)`` also knows the statistics of a column
that ``obs_track table`` and ``sweep`` write (``est_err_mean_m_mean``: m) and the per-barrier
columns (``barrier_det_op_min``). Every reader puts ``frame.attrs["units"]`` on its DataFrame."""

import functools
import os
import re

_STATS = ("_mean", "_std", "_min", "_max", "_ci95_lo", "_ci95_hi")


def _columns_file():
    here = os.path.dirname(os.path.abspath(__file__))
    for candidate in (os.path.join(here, "columns.txt"),
                      os.path.join(here, "..", "..", "docs", "reference", "src", "columns.txt")):
        if os.path.isfile(candidate):
            return candidate
    return None


@functools.lru_cache(maxsize=1)
def _table():
    """[(file, name pattern (regex), unit, meaning)] in the file's order."""
    path = _columns_file()
    rows = []
    if path is None:
        return rows
    with open(path, encoding="utf-8") as f:
        for line in f:
            if not line.strip() or line.startswith("#"):
                continue
            parts = [p.strip() for p in line.split("|", 3)]
            if len(parts) != 4:
                continue
            kind, name, unit, meaning = parts
            pattern = re.compile("^" + re.escape(name).replace(re.escape("<kind>"), "[a-z_]+?") + "$")
            rows.append((kind, pattern, unit, meaning))
    return rows


def describe(column, file=None):
    """(unit, meaning) of a column of summary.csv or timeseries.csv (``file``: "summary" or
    "timeseries" to choose between the two; default either), or of a table's or sweep's
    statistic of one; None when unknown. A unit "-" is a pure number or a text."""
    candidates = [column]
    for suffix in _STATS:
        if column.endswith(suffix):
            candidates.append(column[: -len(suffix)])
    for name in candidates:
        for kind, pattern, unit, meaning in _table():
            if file is not None and not kind.startswith(file):
                continue
            if pattern.match(name):
                if name != column and column.endswith("_std"):
                    meaning = "standard deviation over the runs of: " + meaning
                elif name != column:
                    meaning = column[len(name) + 1:].replace("_", " ") + " over the runs of: " + meaning
                return unit, meaning
    return None


def units(columns, file=None):
    """{column: unit} for the columns whose unit is known."""
    if isinstance(columns, str):
        found = describe(columns, file)
        return found[0] if found else None
    out = {}
    for c in columns:
        found = describe(c, file)
        if found:
            out[c] = found[0]
    return out


def attach_units(frame, file=None):
    frame.attrs["units"] = units(list(frame.columns), file)
    return frame
