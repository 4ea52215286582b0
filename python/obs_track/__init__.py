"""obs_track from Python: the simulator's runs without files in between, readers of its outputs
into pandas, and its figures (python3 -m obs_track.plot). docs/guide/python.md shows each.

    import obs_track
    r = obs_track.run("scenarios/paper/table1/output_cbf.yaml", seed=1)
    r.summary["est_err_mean_m"], r.timeseries["est_err"]
    runs = obs_track.run_many(["a.yaml", "b.yaml"], seeds="1-100", jobs=2)
    obs_track.summaries(runs)                      # a DataFrame, one row per run
    obs_track.load_run("out/oc").timeseries        # what obs_track run -o out/oc wrote
    obs_track.load_sweep("out/sweep")              # runs.csv, each varied key a column
    obs_track.load_trackers("out/team")            # a team's trackers.csv, one row per tracker per sample
"""

from .errors import BadInputError, Error, OutputError, RunFailedError
from .columns import describe, units
from .readers import (RunData, load_aggregate, load_run, load_summary, load_table, load_sweep, load_timeseries,
                      load_trackers)
from ._api import Run, format_numbers, keys, run, run_many, summaries, validate

__all__ = [
    "BadInputError", "Error", "OutputError", "RunFailedError", "Run", "RunData", "describe", "format_numbers",
    "keys", "load_aggregate", "load_run", "load_summary", "load_sweep", "load_table", "load_timeseries", "load_trackers", "run",
    "run_many", "summaries", "units", "validate",
]
