"""Runs from Python: the simulator of ``obs_track run`` and ``obs_track table`` (compiled,
``obs_track._core``), with no files in between. Same scenario and seed, same numbers as the
command line, bit for bit (python/tests/test_bindings.py checks it)."""

import re
import math
import os

from .errors import BadInputError, RunFailedError

MAX_SEED = 2**64 - 1
MAX_SEEDS = 1_000_000  # sweep::kMaxSeeds, as --seeds takes them
MAX_JOBS = 1024  # cli::kMaxJobs

TEXT_SUMMARY_COLUMNS = ("scenario", "vehicle", "controller", "filter", "feedback")


def _core():
    try:
        from . import _core as core
    except ImportError as e:  # pragma: no cover - a package without its compiled part
        raise ImportError(
            "obs_track._core, the compiled simulator, is not built: configure with pybind11-dev and "
            "python3-dev installed (scripts/setup.sh) and put build/python on PYTHONPATH") from e
    return core


def _yaml_value(value):
    """A Python value as the YAML text --set takes."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)  # the shortest text that reads back as this double
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml_value(v) for v in value) + "]"
    if hasattr(value, "item"):  # a numpy scalar
        return _yaml_value(value.item())
    raise BadInputError(f"--set: cannot write a {type(value).__name__} as a scenario value: {value!r}")


def _overrides(values):
    """``set=``: a dict {key.path: value}, or "key.path=value" texts (one, or an iterable), as
    --set takes them; later ones win."""
    if values is None:
        return []
    if isinstance(values, str):
        return [values]
    if isinstance(values, dict):
        return [f"{key}={_yaml_value(value)}" for key, value in values.items()]
    out = []
    for item in values:
        if not isinstance(item, str):
            raise BadInputError(f"--set {item!r}: expected key.path=value")
        out.append(item)
    return out


def _path(scenario):
    return os.fspath(scenario)


def _is_integer(value):
    return isinstance(value, int) and not isinstance(value, bool) or (
        hasattr(value, "dtype") and getattr(value.dtype, "kind", "") in "iu")


def _seed(seed, command):
    if seed is None:
        return None
    if _is_integer(seed) and 0 <= int(seed) <= MAX_SEED:
        return int(seed)
    raise BadInputError(f"obs_track {command}: --seed {seed}: expected a whole number from 0 to "
                        f"18446744073709551615 (2^64 - 1)")


def _seed_list(seeds):
    """``seeds=``: "N" or "A-B" as --seeds takes them, one int, or an iterable of ints."""
    bad = BadInputError(f"obs_track table: --seeds {seeds}: expected N or A-B with 0 <= A <= B <= "
                        f"18446744073709551615 (2^64 - 1), at most {MAX_SEEDS} seeds")
    if isinstance(seeds, str):
        first, dash, last = seeds.partition("-")
        if not first.isdigit() or (dash and not last.isdigit()):
            raise bad
        a, b = int(first), int(last) if dash else int(first)
        if not (0 <= a <= b <= MAX_SEED) or b - a + 1 > MAX_SEEDS:
            raise bad
        return list(range(a, b + 1))
    if _is_integer(seeds):
        seeds = [seeds]
    out = []
    for s in seeds:
        if not _is_integer(s) or not 0 <= int(s) <= MAX_SEED:
            raise bad
        out.append(int(s))
    if not out or len(out) > MAX_SEEDS:
        raise bad
    return out


class Run:
    """One run: what ``obs_track run`` writes, in memory.

    - ``summary``: dict, every numeric column of summary.csv -> float (full precision);
    - ``labels``: vehicle, controller, filter, feedback, barriers;
    - ``scenario`` (the path as given), ``seed``;
    - ``timeseries``: dict, every column of timeseries.csv -> numpy array, in ``columns`` order
      (float64; ``nominal_evaluations`` and ``barrier_*_active`` int64; ``filter_status`` and
      ``nominal_status`` str objects), or None when the run kept no rows;
    - ``ok``, ``error``: a failed run of run_many has ok False and the command line's message.

    A team's run (a scenario with ``trackers:``, docs/model/teams.md) has ``team`` True and
    - ``summary``: every numeric column of its summary.csv (the team's, then ``tracker<i>_...``);
    - ``labels``: estimation, fusion, and ``trackers``, each tracker's labels;
    - ``timeseries``: the team's timeseries.csv; ``trackers``: trackers.csv (long form, one row per
      tracker per sample) in ``tracker_columns`` order (``tracker`` int64, ``filter_status`` str).
    Units: docs/reference/output-columns.md, or ``obs_track.units``."""

    __slots__ = ("scenario", "seed", "ok", "error", "labels", "summary", "columns", "timeseries", "team",
                 "tracker_columns", "trackers")

    def __init__(self, raw):
        self.scenario = raw["scenario"]
        self.seed = raw["seed"]
        self.ok = raw["ok"]
        self.error = raw["error"]
        self.labels = raw.get("labels", {})
        self.summary = raw.get("summary", {})
        self.columns = raw.get("columns")
        self.timeseries = raw.get("timeseries")
        self.team = raw.get("team", False)
        self.tracker_columns = raw.get("tracker_columns")
        self.trackers = raw.get("trackers")

    def __repr__(self):
        if not self.ok:
            return f"<obs_track.Run {self.scenario} seed {self.seed}: failed>"
        s = self.summary
        if self.team:
            return (f"<obs_track.Run {self.scenario} seed {self.seed}: team of {int(s['trackers'])}, target err mean "
                    f"{s['target_err_mean_m']:.4g} m, messages {int(s['messages_sent'])}>")
        return (f"<obs_track.Run {self.scenario} seed {self.seed}: est err mean {s['est_err_mean_m']:.4g} m, "
                f"track err mean {s['track_err_mean_m']:.4g} m, obs score {s['obs_score_s']:.4g} s>")

    def summary_frame(self):
        """summary.csv's row as a one-row DataFrame (its columns, its dtypes)."""
        if self.team:
            return _team_summary_frame(self)
        return summaries([self]).drop(columns=["status", "error"])

    def timeseries_frame(self):
        """timeseries.csv as load_run reads it (the same dtypes)."""
        if self.timeseries is None:
            raise ValueError(f"{self.scenario} seed {self.seed}: the run kept no timeseries (timeseries=False)")
        import pandas as pd

        if self.team:
            return pd.DataFrame({c: self.timeseries[c] for c in self.columns})
        from .readers import timeseries_dtypes
        return timeseries_dtypes(pd.DataFrame({c: self.timeseries[c] for c in self.columns}))

    def trackers_frame(self):
        """A team's trackers.csv (long form) as load_trackers reads it."""
        if not self.team:
            raise ValueError(f"{self.scenario}: not a team's run (no trackers:)")
        if self.trackers is None:
            raise ValueError(f"{self.scenario} seed {self.seed}: the run kept no timeseries (timeseries=False)")
        import pandas as pd

        from .readers import TRACKER_UNITS
        frame = pd.DataFrame({c: self.trackers[c] for c in self.tracker_columns})
        frame["filter_status"] = frame["filter_status"].astype("category")
        frame.attrs["units"] = {c: TRACKER_UNITS.get(c, "") for c in frame.columns}
        return frame


def _team_summary_frame(run):
    """A team's summary.csv row: scenario, seed, estimation, fusion, the team's columns, then each
    tracker's vehicle, controller, filter, feedback and metrics, prefixed tracker<i>_."""
    import pandas as pd

    row = {"scenario": run.scenario, "seed": run.seed, "estimation": run.labels.get("estimation", ""),
           "fusion": run.labels.get("fusion", "")}
    names = list(run.summary)
    team_names = [n for n in names if not re.match(r"tracker\d+_", n)]
    row.update({n: run.summary[n] for n in team_names})
    for i, labels in enumerate(run.labels.get("trackers", []), 1):
        prefix = f"tracker{i}_"
        for key in TEXT_SUMMARY_COLUMNS[1:]:
            row[prefix + key] = labels.get(key, "")
        row.update({n: run.summary[n] for n in names if n.startswith(prefix)})
    frame = pd.DataFrame([row])
    frame["seed"] = frame["seed"].astype("uint64")
    return frame


def run(scenario, seed=None, set=None, force=False, timeseries=True):
    """Simulates one scenario as ``obs_track run SCENARIO [--seed N] [--set ...] [--force]`` does,
    without writing files; returns a Run. ``set``: {key.path: value} or "key.path=value" texts.
    Raises BadInputError (exit code 2) or RunFailedError (3) with the command line's message."""
    path = _path(scenario)
    return Run(_core().run(path, _seed(seed, "run"), _overrides(set), bool(force), bool(timeseries)))


def run_many(scenarios, seeds, jobs=0, set=None, force=False, timeseries=False, errors="keep"):
    """Every scenario (a path, or a list) over every seed, as ``obs_track table SCENARIO...
    --seeds ... -j JOBS`` runs them: on ``jobs`` C++ threads (0: one per core) with the GIL
    released. Returns a list of Run, scenario-major with the seeds fastest. A failed run has
    ``ok`` False and its ``error``; with ``errors="raise"`` the first failure is raised
    (RunFailedError) once all have run. ``seeds``: "A-B", "N", an int or an iterable of ints.
    ``timeseries=True`` keeps every run's rows (memory: about 0.5 MB a unicycle run)."""
    paths = [_path(scenarios)] if isinstance(scenarios, (str, os.PathLike)) else [_path(s) for s in scenarios]
    if not paths:
        raise BadInputError("obs_track table: expected at least one scenario")
    if not _is_integer(jobs) or not 0 <= int(jobs) <= MAX_JOBS:
        raise BadInputError(f"obs_track table: -j {jobs}: expected a number of threads from 1 to {MAX_JOBS} "
                            f"(0: all cores)")
    if errors not in ("keep", "raise"):
        raise ValueError(f"errors={errors!r}: expected 'keep' or 'raise'")
    raw = _core().run_many(paths, _seed_list(seeds), _overrides(set), int(jobs), bool(force), bool(timeseries))
    runs = [Run(r) for r in raw]
    if errors == "raise":
        for r in runs:
            if not r.ok:
                raise RunFailedError(r.error)
    return runs


def summaries(runs):
    """A DataFrame of runs' summaries, one row each: summary.csv's columns (scenario, vehicle,
    controller, filter, feedback, seed, then every metric), and ``status`` (ok, failed) and
    ``error``; a failed run's metrics are NaN."""
    import pandas as pd

    metric_names = _core().metric_columns()
    if any(r.team for r in runs):
        raise ValueError("summaries() takes single trackers' runs; a team's run has its own row: Run.summary_frame() "
                         "(pandas.concat them for several teams)")
    rows = []
    for r in runs:
        row = {"scenario": r.scenario}
        for key in TEXT_SUMMARY_COLUMNS[1:]:
            row[key] = r.labels.get(key, "")
        row["seed"] = r.seed
        row.update({name: r.summary.get(name, math.nan) for name in metric_names})
        row["status"] = "ok" if r.ok else "failed"
        row["error"] = r.error
        rows.append(row)
    columns = ["scenario", *TEXT_SUMMARY_COLUMNS[1:], "seed", *metric_names, "status", "error"]
    frame = pd.DataFrame(rows, columns=columns)
    frame["seed"] = frame["seed"].astype("uint64")
    frame[metric_names] = frame[metric_names].astype("float64")
    from .columns import attach_units
    return attach_units(frame)


def validate(scenario, set=None, force=False):
    """The problems ``obs_track validate SCENARIO`` reports, one located line each; [] when the
    scenario is valid. Never raises for a bad scenario (a missing file is one of its problems)."""
    return list(_core().validate(_path(scenario), _overrides(set), bool(force)))


def keys():
    """Every scenario key as ``obs_track keys`` lists it: a DataFrame of vehicle, section, key,
    default, unit, range, meaning (sections have range "section")."""
    import pandas as pd

    return pd.DataFrame(_core().keys(), columns=["vehicle", "section", "key", "default", "unit", "range", "meaning"])


def format_numbers(values):
    """Each number as obs_track's CSV files print it ("%.12g", byte for byte)."""
    return _core().format_numbers(values)
