"""Readers of obs_track's outputs into pandas, with the right dtypes and the units in
``frame.attrs["units"]`` (docs/reference/output-columns.md has every column's unit and meaning).

- load_run(DIR): what ``obs_track run -o DIR`` (or a sweep's run) wrote;
- load_table(CSV): the files of ``obs_track table`` (-o, --claims) and any other CSV it writes;
- load_sweep(DIR): a sweep's runs.csv, one row per run, each varied key a column;
- load_aggregate(DIR): a sweep's aggregate.csv, one row per grid point;
- load_trackers(DIR): a team's trackers.csv (``obs_track run`` of a scenario with ``trackers:``),
  one row per tracker per sample (docs/model/teams.md, "Outputs").

Dtypes: every number float64 (NaN where the command line prints nan or leaves a field empty),
``seed`` uint64, counts and indices (``run``, ``group``, ``replicate``, ``runs``, ``ok``,
``failed``, ``runs_failed``, ``nominal_evaluations``, ``barrier_*_active``) int64, a claim's
column (1 / 0 per seed) bool, names and statuses str (``filter_status`` and ``nominal_status``
categorical)."""

import csv
import os

from .columns import attach_units

TEXT_COLUMNS = {"scenario", "seeds", "vehicle", "controller", "filter", "feedback", "name", "status", "error"}
INTEGER_COLUMNS = {"run", "group", "replicate", "runs", "ok", "failed", "runs_failed", "nominal_evaluations"}
CATEGORY_COLUMNS = {"filter_status", "nominal_status"}
NAN_TEXTS = ["", "nan", "-nan", "NaN", "-NaN"]


class RunData:
    """A run directory read back: ``summary`` (one-row DataFrame), ``timeseries`` (DataFrame, or
    None when the run wrote none), ``scenario`` (the resolved scenario.yaml as a dict, or None),
    ``path``."""

    __slots__ = ("path", "summary", "timeseries", "scenario")

    def __init__(self, path, summary, timeseries, scenario):
        self.path, self.summary, self.timeseries, self.scenario = path, summary, timeseries, scenario

    def __repr__(self):
        rows = "no timeseries" if self.timeseries is None else f"{len(self.timeseries)} samples"
        return f"<obs_track.RunData {self.path}: {rows}>"

    @property
    def label(self):
        """The scenario's name (its ``name`` key), else the directory's name."""
        if isinstance(self.scenario, dict) and self.scenario.get("name"):
            return str(self.scenario["name"])
        return os.path.basename(os.path.normpath(self.path))


def _header(path):
    with open(path, newline="", encoding="utf-8") as f:
        row = next(csv.reader(f), None)
    if row is None:
        raise ValueError(f"{path}: empty file (expected a CSV header)")
    return row


def _is_active_column(name):
    return name.startswith("barrier_") and name.endswith("_active")


def _read(path, text=(), integer=(), boolean=(), category=(), unsigned=("seed",), names=None):
    """read_csv with each column's dtype decided by its name: the given sets, else float64.
    ``names``: the columns' names instead of the header's (as many)."""
    import pandas as pd

    header = names if names is not None else _header(path)
    dtypes, na = {}, {}
    for c in header:
        if c in text or c in category:
            dtypes[c] = str
        elif c in integer or c in boolean or c in unsigned:
            dtypes[c] = str  # converted below: an empty field (a missing run) stays visible
        else:
            dtypes[c] = "float64"
            na[c] = NAN_TEXTS
    frame = pd.read_csv(path, dtype=dtypes, keep_default_na=False, na_values=na, header=0,
                        names=names if names is not None else None)
    for c in header:
        if c in category:
            frame[c] = frame[c].astype("category")
        elif c in unsigned:
            frame[c] = _integers(frame[c], "uint64", path, c)
        elif c in integer:
            frame[c] = _integers(frame[c], "int64", path, c)
        elif c in boolean:
            values = frame[c]
            if not values.isin(["0", "1"]).all():
                raise ValueError(f"{path}: column {c}: expected 0 or 1 in every row")
            frame[c] = values == "1"
    return frame


def _integers(values, dtype, path, column):
    import pandas as pd

    if (values == "").any():  # a missing run's empty field: nullable
        nullable = {"uint64": "UInt64", "int64": "Int64"}[dtype]
        return pd.array([None if v == "" else int(v) for v in values], dtype=nullable)
    try:
        return values.astype(dtype)
    except (ValueError, OverflowError) as e:
        raise ValueError(f"{path}: column {column}: expected whole numbers ({e})") from None


def timeseries_dtypes(frame):
    """The dtypes of a timeseries DataFrame (load_run's; Run.timeseries_frame's)."""
    for c in frame.columns:
        if c in CATEGORY_COLUMNS:
            frame[c] = frame[c].astype("category")
        elif c == "nominal_evaluations" or _is_active_column(c):
            frame[c] = frame[c].astype("int64")
        else:
            frame[c] = frame[c].astype("float64")
    return attach_units(frame, "timeseries")


def load_timeseries(path):
    """A timeseries.csv."""
    header = _header(path)
    ints = {c for c in header if c == "nominal_evaluations" or _is_active_column(c)}
    return attach_units(_read(path, integer=ints, category=CATEGORY_COLUMNS), "timeseries")


def _team_text_columns(header):
    """A team's summary: its estimation and fusion, and each tracker's labels, are text."""
    labels = ("_vehicle", "_controller", "_filter", "_feedback")
    return {c for c in header if c in ("estimation", "fusion") or (c.startswith("tracker") and c.endswith(labels))}


def load_summary(path):
    """A summary.csv (one row per run; a team's: the team's columns, then tracker<i>_ ones)."""
    text = TEXT_COLUMNS | _team_text_columns(_header(path))
    return attach_units(_read(path, text=text), "summary")


# trackers.csv's units (docs/model/teams.md, "Outputs").
TRACKER_UNITS = {"t": "s", "tracker": "-", "x": "m", "y": "m", "heading": "rad", "u_0": "input", "u_1": "input",
                 "range": "m", "range_true": "m", "range_fresh": "1", "target_est_x": "m", "target_est_y": "m",
                 "target_err": "m", "pursuit_err": "m", "nis": "1", "nees": "1", "pos_var_max": "m^2", "est_err": "m",
                 "filter_status": "-"}


def load_trackers(directory):
    """A team's trackers.csv in long form: one row per tracker (``tracker``, from 1, int64) per
    sample, every number float64, ``filter_status`` categorical; units in ``frame.attrs["units"]``.
    ``frame.pivot(index="t", columns="tracker", values="target_err")`` gives one column per tracker."""
    directory = os.fspath(directory)
    path = os.path.join(directory, "trackers.csv")
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{directory}: no trackers.csv here (expected the directory of obs_track run -o DIR "
                                "for a team scenario, one with `trackers:`)")
    frame = _read(path, integer={"tracker"}, category={"filter_status"})
    frame.attrs["units"] = {c: TRACKER_UNITS.get(c, "") for c in frame.columns}
    return frame


def load_run(directory):
    """A run directory (``obs_track run -o DIR``, or a sweep's run): RunData with ``summary``,
    ``timeseries`` (None if the run wrote none: a sweep with ``timeseries: false``) and the
    resolved ``scenario`` (a dict; needs python3-yaml)."""
    directory = os.fspath(directory)
    summary_path = os.path.join(directory, "summary.csv")
    if not os.path.isfile(summary_path):
        raise FileNotFoundError(f"{directory}: no summary.csv here (expected the directory of obs_track run -o DIR)")
    series_path = os.path.join(directory, "timeseries.csv")
    series = load_timeseries(series_path) if os.path.isfile(series_path) else None
    scenario = None
    scenario_path = os.path.join(directory, "scenario.yaml")
    if os.path.isfile(scenario_path):
        import yaml

        with open(scenario_path, encoding="utf-8") as f:
            scenario = yaml.safe_load(f)
    return RunData(directory, load_summary(summary_path), series, scenario)


def _claim_columns(header):
    """The claims of a --claims CSV: every column after seed (and vehicle)."""
    lead = ["vehicle", "seed"] if header[:2] == ["vehicle", "seed"] else ["seed"]
    if header[: len(lead)] != lead:
        return None
    return header[len(lead):]


def load_table(path):
    """A CSV of ``obs_track table``: its -o file (one row per scenario: scenario, seeds, every
    summary column's _mean, _std, _min, _max, runs_failed), its --claims file (one row per seed,
    a bool column per claim), or any other CSV obs_track writes (summary.csv, runs.csv, ...)."""
    path = os.fspath(path)
    header = _header(path)
    claims = _claim_columns(header)
    if claims is not None and claims and all(not c.endswith(("_m", "_s")) for c in claims) and "scenario" not in header:
        return _read(path, text={"vehicle"}, boolean=set(claims))
    ints = INTEGER_COLUMNS | {c for c in header if _is_active_column(c)}
    return attach_units(_read(path, text=TEXT_COLUMNS, integer=ints, category=CATEGORY_COLUMNS))


def _axes(header):
    """The varied keys of runs.csv: the columns between error and replicate (or scenario)."""
    try:
        start = header.index("error") + 1
        end = header.index("scenario")
    except ValueError:
        return None
    axes = header[start:end]
    if axes and axes[-1] == "replicate":
        axes = axes[:-1]
    return axes


def _axis_values(column):
    """A varied key's values as written (text): numbers when every one is, bools when every one
    is true/false, else text."""
    import pandas as pd

    if column.isin(["true", "false"]).all():
        return column == "true"
    try:
        return pd.to_numeric(column, errors="raise")
    except (ValueError, TypeError):
        return column


def _axis_column(key, header):
    """A varied key's column: the key, or ``axis:KEY`` where a result column has its name (a team
    sweep varying ``trackers``, whose size is the result column ``trackers``)."""
    return f"axis:{key}" if header.count(key) > 1 else key


def _read_axes(path, header, axes, text):
    """A sweep's CSV with each varied key's column named by _axis_column and read by _axis_values;
    returns the frame and the varied columns' names."""
    columns, named = list(header), {}
    for key in axes:
        named[key] = _axis_column(key, header)
        columns[header.index(key)] = named[key]
    frame = _read(path, text=text | set(named.values()), integer=INTEGER_COLUMNS, names=columns)
    for column in named.values():
        frame[column] = _axis_values(frame[column])
    return frame, list(named.values())


def load_sweep(directory):
    """A sweep's runs.csv: one row per run, in run order: run, name, status (ok, failed, missing),
    error, each varied key (a column named as the key, e.g. ``noise.range_std``, numeric where
    its values are), replicate (with a seeds axis), scenario, vehicle, controller, filter,
    feedback, seed, then every summary column (NaN for a failed or missing run).
    ``frame.attrs["axes"]`` lists the varied keys."""
    directory = os.fspath(directory)
    path = os.path.join(directory, "runs.csv")
    if not os.path.isfile(path):
        hint = " (a sharded sweep: obs_track collect DIR first)" if os.path.isfile(os.path.join(directory, "plan.csv")) else ""
        raise FileNotFoundError(f"{directory}: no runs.csv here{hint} (expected the directory of obs_track sweep -o DIR)")
    header = _header(path)
    axes = _axes(header)
    if axes is None:
        raise ValueError(f"{path}: not a sweep's runs.csv (expected run,name,status,error,... in its header)")
    frame, axes = _read_axes(path, header, axes, TEXT_COLUMNS | _team_text_columns(header))
    frame["status"] = frame["status"].astype("category")
    frame = attach_units(frame, "summary")
    frame.attrs["axes"] = axes
    return frame


def load_aggregate(directory):
    """A sweep's aggregate.csv: one row per grid point: group, each varied key, runs, ok,
    failed, then per summary column _mean, _std, _ci95_lo, _ci95_hi, _min, _max over its ok
    runs. ``frame.attrs["axes"]`` lists the varied keys."""
    directory = os.fspath(directory)
    path = os.path.join(directory, "aggregate.csv") if os.path.isdir(directory) else directory
    header = _header(path)
    if header[:1] != ["group"] or "runs" not in header:
        raise ValueError(f"{path}: not a sweep's aggregate.csv (expected group,<varied keys>,runs,...)")
    axes = header[1:header.index("runs")]
    frame, axes = _read_axes(path, header, axes, set())
    frame = attach_units(frame, "summary")
    frame.attrs["axes"] = axes
    return frame
