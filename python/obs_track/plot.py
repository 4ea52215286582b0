"""obs_track's figures, drawn by matplotlib from its outputs (docs/guide/figures.md):

    python3 -m obs_track.plot paths      [-o OUT] [-t TITLE] [--series COL,...] [--ref VALUE=LABEL ...] RUN_DIR[=LABEL] ...
    python3 -m obs_track.plot sweep      [-o OUT] [-x KEY] [-m METRIC,...] [-f 'METRIC>LIMIT'] [-k NAMES] [-l] [-t TITLE] DIR
    python3 -m obs_track.plot timeseries [-o OUT] [-t TITLE] [-c COL,...] [--log COL,...] [--ref VALUE=LABEL ...] RUN_DIR[=LABEL] ...
    python3 -m obs_track.plot table      [-o OUT] [-t TITLE] [-m METRIC,...] [--claims CLAIMS.csv] [-k NAMES] TABLE.csv

Each writes OUT.png and OUT.svg (``--formats png,pdf`` for others). The same conventions in
every figure: compared panels share their axes; paths start at a marker and carry arrows in the
direction of travel; the truth is drawn above the estimate; one legend per figure; a colour-blind
safe palette (Okabe and Ito); units and the paper's notation in the labels; intervals clipped at
their physical bounds (no negative errors or distances); series of a sweep at small x offsets so
that none hides another. 3D vehicles (glider, AUV) get, beside the x-y projection, their depth
against time with the target's, and an x-y-z view.

Bad input (a missing directory or column, an unknown key) is one line on stderr and exit code 2.
"""

import argparse
import math
import os
import sys

# Okabe and Ito's palette, safe for the common colour-vision deficiencies.
BLUE, VERMILLION, GREEN, PURPLE, ORANGE, SKY, YELLOW, BLACK = (
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000")
SERIES_COLOURS = [BLUE, VERMILLION, GREEN, PURPLE, ORANGE, SKY, BLACK, YELLOW]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]
TRUTH, ESTIMATE, TARGET = BLUE, VERMILLION, "#555555"

# Columns and keys in words, in the paper's notation (mathtext), with their units.
LABELS = {
    "est_err": r"estimation error $\|\kappa_e\|$ (m)",
    "track_err": r"tracking error $\|\tau_e\|$ (m)",
    "est_err_mean_m": r"mean estimation error $\|\kappa_e\|$ (m)",
    "est_err_max_m": r"max estimation error $\|\kappa_e\|$ (m)",
    "est_err_min_m": r"min estimation error $\|\kappa_e\|$ (m)",
    "track_err_mean_m": r"mean tracking error $\|\tau_e\|$ (m)",
    "track_err_max_m": r"max tracking error $\|\tau_e\|$ (m)",
    "track_err_min_m": r"min tracking error $\|\tau_e\|$ (m)",
    "range_min_m": "least true distance (m)",
    "obs_score_s": "observability score (s)",
    "obs_score_est_s": "observability score, estimated state (s)",
    "obs_score_full_s": "observability score, full matrix (s)",
    "obs_score_gramian_s": "Gramian observability score (s)",
    "filter_infeasible_steps": "infeasible filter steps",
    "filter_active_steps": "active filter steps",
    "ekf_pos_var_max_integral_m2s": r"EKF position variance integral (m$^2$ s)",
    "ekf_pos_var_max": r"EKF position variance $\lambda_{max}(P)$ (m$^2$)",
    "B_true": r"$B = \det(O_p)^2$, true state (m$^2$/s$^2$)",
    "B_filter": r"barrier value $h$ seen by the filter",
    "inv_cond_true": r"$\sigma_{min}/\sigma_{max}$ of $O_p$, true state",
    "inv_cond_est": r"$\sigma_{min}/\sigma_{max}$ of $O_p$, estimate",
    "gramian_inv_cond": r"$\lambda_{min}/\lambda_{max}$ of the empirical Gramian",
    "meas_range": "measured range (m)",
    "z": "depth z (m, down)",
    "x_r": r"$x_r$ (m)",
    "y_r": r"$y_r$ (m)",
    "noise.range_std": r"range noise std $\sigma_r$ (m)",
    "filter.gamma": r"barrier gain $\gamma$ (1/s)",
    "controller.observability_mpc.beta": r"MPC weight $\beta$",
}

# Quantities that cannot be negative: errors, distances, scores, counts, variances.
NONNEGATIVE_UNITS = {"m", "s", "m² s", "m²", "samples", "steps", "evaluations", "µs", "sample"}


class InputError(Exception):
    """Bad input to a figure: one line, exit code 2."""


def label_of(column):
    if column in LABELS:
        return LABELS[column]
    from .columns import describe
    found = describe(column)
    if found and found[0] not in ("-", ""):
        return f"{column} ({found[0]})"
    return column


def lower_bound(column):
    """0 for a quantity that cannot be negative, else None."""
    from .columns import describe
    if column.startswith(("est_err", "track_err", "range_min", "obs_score", "ekf_pos_var")):
        return 0.0
    found = describe(column)
    if found and found[0] in NONNEGATIVE_UNITS:
        return 0.0
    return None


def _pyplot():
    import matplotlib
    if os.environ.get("MPLBACKEND") is None:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({
        "font.size": 9, "axes.titlesize": 10, "axes.labelsize": 9, "legend.fontsize": 9,
        "axes.grid": True, "grid.alpha": 0.3, "svg.fonttype": "none", "figure.dpi": 100,
        "savefig.dpi": 150, "axes.prop_cycle": matplotlib.cycler(color=SERIES_COLOURS),
    })
    return plt


def save(fig, out, formats):
    """OUT.<format> for every format, each written to a temporary name and renamed."""
    written = []
    directory = os.path.dirname(out)
    if directory:
        os.makedirs(directory, exist_ok=True)
    for fmt in formats:
        path = f"{out}.{fmt}"
        tmp = f"{path}.tmp.{os.getpid()}"
        try:
            fig.savefig(tmp, format=fmt, bbox_inches="tight", metadata=_metadata(fmt))
            os.replace(tmp, path)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
        written.append(path)
    return written


def _metadata(fmt):
    # No dates in the files: the same data draw the same bytes (SVG, PDF).
    if fmt == "svg":
        return {"Date": None}
    if fmt == "pdf":
        return {"CreationDate": None}
    return None


# ----------------------------------------------------------------------------------------------
# Run directories and their labels


def parse_run_spec(spec):
    """RUN_DIR or RUN_DIR=LABEL; a sweep's run directories have '=' in their names, so the label
    starts after the first '=' that ends a directory's name."""
    if os.path.isdir(spec):
        return spec, None
    prefix = ""
    rest = spec
    while "=" in rest:
        head, rest = rest.split("=", 1)
        prefix += head
        if os.path.isdir(prefix):
            return prefix, rest
        prefix += "="
    raise InputError(f"{spec}: no such run directory")


def load_runs(specs):
    from .readers import load_run
    runs = []
    for spec in specs:
        directory, label = parse_run_spec(spec)
        if not os.path.isfile(os.path.join(directory, "timeseries.csv")):
            raise InputError(f"{directory}/timeseries.csv: no such file (run with timeseries on)")
        try:
            data = load_run(directory)
        except (OSError, ValueError) as e:
            raise InputError(str(e)) from None
        runs.append((data, label or data.label))
    return runs


def is_3d(data):
    return "z" in data.timeseries.columns


def target_depth(data):
    """The target's depth over the run's times (numpy array), from the resolved scenario: its
    path's constant depth, or a recorded track's z column (linear between fixes); None if unknown."""
    import numpy as np
    sc = data.scenario if isinstance(data.scenario, dict) else {}
    target = sc.get("target") or {}
    params = target.get(target.get("type")) if isinstance(target.get(target.get("type")), dict) else target
    t = data.timeseries["t"].to_numpy()
    if target.get("type") == "recorded" and params.get("file"):
        # The file is written relative to the original scenario's directory, which the resolved
        # scenario does not record: tried as given and beside the run's directory.
        for path in (params["file"], os.path.join(str(data.path), str(params["file"]))):
            try:
                import pandas as pd
                track = pd.read_csv(path, comment="#")
            except (OSError, ValueError):
                continue
            if "z" in track.columns:
                return np.interp(t, track["t"].to_numpy(float), track["z"].to_numpy(float))
            break
        else:
            return None  # the track's file is not found: its depth is unknown
    depth = params.get("depth", target.get("depth"))
    if isinstance(depth, (int, float)):
        return np.full_like(t, float(depth))
    return None


def _arrows(ax, x, y, colour, count=6, zorder=3):
    """Arrowheads along a path, in its direction of travel, at equal arc-length steps."""
    import numpy as np
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < 3:
        return
    seg = np.hypot(np.diff(x), np.diff(y))
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] <= 0:
        return
    for k in range(1, count + 1):
        i = int(np.searchsorted(s, s[-1] * k / (count + 1)))
        i = min(max(i, 1), len(x) - 1)
        j = max(i - 1, 0)
        if x[i] == x[j] and y[i] == y[j]:
            continue
        ax.annotate("", xy=(x[i], y[i]), xytext=(x[j], y[j]), zorder=zorder,
                    arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.2, mutation_scale=11, shrinkA=0, shrinkB=0))


def _path_lines(ax, ts, three_d=False):
    """Target, estimate (below) and truth (above) of one run on ax; returns the legend's handles."""
    tx, ty = ts["target_x"].to_numpy(), ts["target_y"].to_numpy()
    x, y = ts["x"].to_numpy(), ts["y"].to_numpy()
    ex, ey = tx + ts["est_x_r"].to_numpy(), ty + ts["est_y_r"].to_numpy()
    h_target, = ax.plot(tx, ty, color=TARGET, lw=1.3, ls="--", zorder=1, label="target")
    h_est, = ax.plot(ex, ey, color=ESTIMATE, lw=1.1, zorder=2, label="tracker, estimated")
    h_true, = ax.plot(x, y, color=TRUTH, lw=1.5, zorder=4, label="tracker, true")
    _arrows(ax, tx, ty, TARGET, zorder=1)
    _arrows(ax, ex, ey, ESTIMATE, zorder=2)
    _arrows(ax, x, y, TRUTH, zorder=4)
    h_start = ax.scatter([x[0]], [y[0]], marker="o", s=36, facecolor="white", edgecolor=TRUTH, lw=1.5, zorder=6,
                         label="start")
    ax.scatter([tx[0]], [ty[0]], marker="o", s=36, facecolor="white", edgecolor=TARGET, lw=1.5, zorder=6)
    ax.scatter([ex[0]], [ey[0]], marker="o", s=20, facecolor="white", edgecolor=ESTIMATE, lw=1.2, zorder=5)
    return [h_true, h_est, h_target, h_start]


def _grid(n, cols_max=2):
    cols = 1 if n < 2 else min(cols_max, n)
    rows = (n + cols - 1) // cols
    return rows, cols


def figure_paths(runs, title="", series=(), refs=()):
    """One panel per run: the x-y paths (shared axes, equal scale). 3D runs add a row with the
    depth against time (shared) and a row with the x-y-z view. ``series``: columns drawn over
    time for every run in one more panel, with horizontal reference lines ``refs``."""
    import numpy as np
    plt = _pyplot()
    n = len(runs)
    any_3d = any(is_3d(d) for d, _ in runs)
    extra = 1 if series else 0
    # The panels share their axes at equal scale: each is as tall as the data's extent needs.
    xs, ys = [], []
    for data, _ in runs:
        ts = data.timeseries
        xs += [ts["x"], ts["target_x"], ts["target_x"] + ts["est_x_r"]]
        ys += [ts["y"], ts["target_y"], ts["target_y"] + ts["est_y_r"]]
    xs, ys = np.concatenate([np.asarray(v, float) for v in xs]), np.concatenate([np.asarray(v, float) for v in ys])
    width = max(np.nanmax(xs) - np.nanmin(xs), 1e-9)
    ratio = min(max((np.nanmax(ys) - np.nanmin(ys)) / width, 0.35), 1.6)
    if any_3d:
        rows, cols = 3 + extra, n
        heights = [4.0 * ratio + 0.9, 2.6, 3.6] + [2.8] * extra
        fig = plt.figure(figsize=(max(4.2 * cols, 7.5 if extra else 0), sum(heights) + 0.9))
        gs = fig.add_gridspec(rows, cols, height_ratios=heights)
        xy = [fig.add_subplot(gs[0, 0])]
        xy += [fig.add_subplot(gs[0, i], sharex=xy[0], sharey=xy[0]) for i in range(1, n)]
        depth = [fig.add_subplot(gs[1, 0])]
        depth += [fig.add_subplot(gs[1, i], sharex=depth[0], sharey=depth[0]) for i in range(1, n)]
        views = [fig.add_subplot(gs[2, i], projection="3d") for i in range(n)]
        extra_ax = fig.add_subplot(gs[3, :]) if extra else None
    else:
        rows, cols = _grid(n)
        heights = [4.0 * ratio + 0.9] * rows + [2.8] * extra
        fig = plt.figure(figsize=(max(5.0 * cols, 7.5 if extra else 0), sum(heights) + 0.9))
        gs = fig.add_gridspec(rows + extra, cols, height_ratios=heights)
        xy = []
        for i in range(n):
            share = xy[0] if xy else None
            xy.append(fig.add_subplot(gs[i // cols, i % cols], sharex=share, sharey=share))
        depth, views = [], []
        extra_ax = fig.add_subplot(gs[rows, :]) if extra else None
    handles = None
    for i, (data, label) in enumerate(runs):
        ts = data.timeseries
        ax = xy[i]
        h = _path_lines(ax, ts)
        handles = handles or h
        ax.set_title(label)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        if any_3d:
            ax.set_title(label + (", x-y projection" if is_3d(data) else ""))
            _depth_panel(depth[i], data, i == 0)
            _view_3d(views[i], data)
    if views:  # the x-y-z views are compared too: one box for all
        limits = [[math.inf, -math.inf] for _ in range(3)]
        for view in views:
            for k, get in enumerate((view.get_xlim3d, view.get_ylim3d, view.get_zlim3d)):
                lo, hi = sorted(get())
                limits[k] = [min(limits[k][0], lo), max(limits[k][1], hi)]
        for view in views:
            view.set_xlim3d(*limits[0])
            view.set_ylim3d(*limits[1])
            view.set_zlim3d(limits[2][1], limits[2][0])  # depth down
    legend_rows = 1
    if extra_ax is not None:
        handles = handles + list(_series_panel(extra_ax, runs, series, refs))
        legend_rows = math.ceil(len(handles) / 4)
    if title:
        fig.suptitle(title)
    labels = [h.get_label() for h in handles]
    fig.legend(handles, labels, loc="lower center", ncol=min(len(handles), 4), frameon=False,
               bbox_to_anchor=(0.5, 0.0))
    height = fig.get_size_inches()[1]
    fig.tight_layout(rect=(0, 0.35 * legend_rows / height, 1, 1 - (0.45 / height if title else 0)))
    return fig


def _depth_panel(ax, data, first):
    ts = data.timeseries
    t = ts["t"].to_numpy()
    if not is_3d(data):
        ax.text(0.5, 0.5, "planar vehicle: no depth", ha="center", va="center", transform=ax.transAxes)
        return
    depth = target_depth(data)
    if depth is not None:
        ax.plot(t, depth, color=TARGET, lw=1.3, ls="--", zorder=1)
    ax.plot(t, ts["z"].to_numpy(), color=TRUTH, lw=1.3, zorder=4)
    ax.scatter([t[0]], [ts["z"].iloc[0]], marker="o", s=30, facecolor="white", edgecolor=TRUTH, lw=1.5, zorder=6)
    if first and not ax.yaxis_inverted():
        ax.invert_yaxis()  # depth positive down: deeper is lower
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("depth z (m, down)")
    ax.set_title("depth against time")


def _view_3d(ax, data):
    ts = data.timeseries
    x, y, z = ts["x"].to_numpy(), ts["y"].to_numpy(), ts["z"].to_numpy()
    tx, ty = ts["target_x"].to_numpy(), ts["target_y"].to_numpy()
    depth = target_depth(data)
    if depth is not None:
        ax.plot(tx, ty, depth, color=TARGET, lw=1.0, ls="--")
    ax.plot(x, y, z, color=TRUTH, lw=1.2)
    ax.scatter([x[0]], [y[0]], [z[0]], marker="o", s=30, facecolor="white", edgecolor=TRUTH, lw=1.5)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m, down)")
    ax.invert_zaxis()
    from matplotlib.ticker import MaxNLocator
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(4))
    ax.set_title("x-y-z view", pad=0)
    ax.view_init(elev=22, azim=-60)


def _series_panel(ax, runs, columns, refs):
    """Columns over time for every run; returns the lines (for the figure's one legend). Not in
    the paths' blue and vermillion, which mean truth and estimate there."""
    colours = [GREEN, PURPLE, ORANGE, SKY, BLACK]
    k = 0
    for data, label in runs:
        ts = data.timeseries
        for c in columns:
            if c not in ts.columns:
                raise InputError(f"{data.path}/timeseries.csv: no column {c}")
            name = label if len(columns) == 1 else f"{label}: {c}"
            ax.plot(ts["t"], ts[c], color=colours[k % len(colours)], lw=1.4, label=name)
            k += 1
    _refs(ax, refs)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(label_of(columns[0]) if len(columns) == 1 else ", ".join(columns))
    top = max([ax.get_ylim()[1]] + [1.05 * v for v, _ in refs])
    ax.set_ylim(0 if all(lower_bound(c) == 0.0 for c in columns) else ax.get_ylim()[0], top)
    return ax.get_lines()


def _refs(ax, refs):
    styles = [(0, (4, 2)), (0, (1, 1.5)), (0, (6, 2, 1, 2))]
    for i, (value, text) in enumerate(refs):
        ax.axhline(value, color=BLACK if i % 2 == 0 else "#777777", lw=1.2, ls=styles[i % len(styles)], label=text,
                   zorder=0)


# ----------------------------------------------------------------------------------------------
# Time series


def figure_timeseries(runs, columns, title="", logs=(), refs=()):
    """One panel per column (stacked, sharing the time axis), every run in each."""
    plt = _pyplot()
    for data, _ in runs:
        for c in columns:
            if c not in data.timeseries.columns:
                raise InputError(f"{data.path}/timeseries.csv: no column {c}")
    fig, axes = plt.subplots(len(columns), 1, sharex=True, figsize=(8.0, 2.7 * len(columns) + 0.8), squeeze=False)
    handles = []
    for p, c in enumerate(columns):
        ax = axes[p][0]
        for i, (data, label) in enumerate(runs):
            ts = data.timeseries
            h, = ax.plot(ts["t"], ts[c], color=SERIES_COLOURS[i % len(SERIES_COLOURS)], lw=1.3, label=label,
                         zorder=3 + i)
            if p == 0:
                handles.append(h)
        if p == 0 and refs:
            _refs(ax, refs)
            handles += [l for l in ax.get_lines() if l.get_label() in {r[1] for r in refs}]
        ax.set_ylabel(label_of(c))
        if c in logs:
            ax.set_yscale("log")
        elif lower_bound(c) == 0.0:
            ax.set_ylim(bottom=0)
    axes[-1][0].set_xlabel("time t (s)")
    if title:
        fig.suptitle(title)
    fig.legend(handles, [h.get_label() for h in handles], loc="lower center", ncol=min(len(handles), 3),
               frameon=False)
    rows_of_legend = math.ceil(len(handles) / 3)
    fig.tight_layout(rect=(0, 0.03 + 0.035 * rows_of_legend, 1, 0.96 if title else 1))
    return fig


# ----------------------------------------------------------------------------------------------
# Sweeps


def wilson(successes, total, z=1.959963985):
    """Wilson's 95 % interval of a proportion: (low, high), inside [0, 1]."""
    if total == 0:
        return math.nan, math.nan
    p = successes / total
    centre = (p + z * z / (2 * total)) / (1 + z * z / total)
    half = z * math.sqrt(p * (1 - p) / total + z * z / (4 * total * total)) / (1 + z * z / total)
    return max(0.0, centre - half), min(1.0, centre + half)


def _offsets(xs, count, log, categorical):
    """Each series' x positions, spread by a small offset so that none hides another."""
    import numpy as np
    xs = np.asarray(xs, float)
    if count <= 1:
        return [xs]
    span = 0.18 if categorical else 0.025
    steps = np.linspace(-span, span, count)
    if categorical:
        return [xs + s for s in steps]
    if log:
        return [xs * (10 ** (s * 2)) for s in steps]
    width = (np.nanmax(xs) - np.nanmin(xs)) if len(xs) > 1 else 1.0
    return [xs + s * width for s in steps]


def _value_label(agg, key, value):
    """A varied key's value as a tick or a legend shows it: a team's ``trackers`` list by its
    size (the aggregate's trackers_mean), any other text cut to 28 characters."""
    text = str(value)
    if key == "trackers" and "trackers_mean" in agg.columns:
        size = agg.loc[agg[key] == value, "trackers_mean"].iloc[0]
        if size == size:  # not NaN: a grid point with an ok run
            return f"{size:g} tracker" + ("" if size == 1 else "s")
    return text if len(text) <= 28 else text[:27] + "\u2026"


def figure_sweep(directory, xkey=None, metrics=None, fraction=None, names=None, logx=False, title=""):
    import numpy as np
    from .readers import load_aggregate, load_sweep
    plt = _pyplot()
    try:
        agg = load_aggregate(directory)
    except (OSError, ValueError) as e:
        raise InputError(f"{directory}: {e}" if not str(e).startswith(str(directory)) else str(e)) from None
    axes_keys = agg.attrs["axes"]
    if not axes_keys:
        raise InputError(f"{directory}: the sweep varies no key")
    xkey = xkey or axes_keys[0]
    if xkey not in axes_keys:
        raise InputError(f"-x {xkey}: not a varied key (they are: {', '.join(axes_keys)})")
    metrics = metrics or ["est_err_mean_m", "track_err_mean_m", "track_err_max_m", "obs_score_s"]
    for m in metrics:
        if f"{m}_mean" not in agg.columns:
            raise InputError(f"-m: no metric {m} in {directory}/aggregate.csv")
    others = [k for k in axes_keys if k != xkey]
    xs_all = list(dict.fromkeys(agg[xkey].tolist()))
    categorical = not all(isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool)
                          for v in xs_all)
    if len(others) == 1:
        groups = [((k,), g) for k, g in agg.groupby(others[0], sort=False)]
    else:
        groups = list(agg.groupby(others, sort=False)) if others else [((), agg)]
    series_names = []
    for key, _ in groups:
        key = key if isinstance(key, tuple) else (key,)
        series_names.append(" ".join(f"{k}={v}" if k != "trackers" else _value_label(agg, k, v)
                                     for k, v in zip(others, key)) or "all runs")
    if names:
        if len(names) != len(groups):
            raise InputError(f"-k: {len(names)} names for {len(groups)} lines")
        series_names = names
    panels = []
    if fraction:
        if ">" not in fraction:
            raise InputError(f"-f {fraction}: expected METRIC>LIMIT")
        fmetric, limit_text = fraction.split(">", 1)
        try:
            limit = float(limit_text)
        except ValueError:
            raise InputError(f"-f {fraction}: the limit is not a number") from None
        try:
            runs = load_sweep(directory)
        except (OSError, ValueError) as e:
            raise InputError(str(e)) from None
        if fmetric not in runs.columns:
            raise InputError(f"-f: no column {fmetric} in {directory}/runs.csv")
        panels.append(("fraction", fmetric, limit, runs))
    panels += [("metric", m, None, None) for m in metrics]
    rows, cols = _grid(len(panels))
    fig, axs = plt.subplots(rows, cols, sharex=True, figsize=(5.4 * cols, 3.6 * rows + 0.9), squeeze=False)
    flat = [a for row in axs for a in row]
    for ax in flat[len(panels):]:
        ax.set_visible(False)
    position = {v: i for i, v in enumerate(xs_all)}
    handles = []
    for p, (kind, metric, limit, runs) in enumerate(panels):
        ax = flat[p]
        series = []
        for (key, g) in groups:
            xs = [position[v] if categorical else float(v) for v in g[xkey]]
            if kind == "metric":
                mean = g[f"{metric}_mean"].to_numpy(float)
                lo = g[f"{metric}_ci95_lo"].to_numpy(float) if f"{metric}_ci95_lo" in g else mean
                hi = g[f"{metric}_ci95_hi"].to_numpy(float) if f"{metric}_ci95_hi" in g else mean
                lo, hi = np.where(np.isnan(lo), mean, lo), np.where(np.isnan(hi), mean, hi)
                bound = lower_bound(metric)
                if bound is not None:
                    lo = np.maximum(lo, bound)
            else:
                key_t = key if isinstance(key, tuple) else (key,)
                sel = runs[runs["status"] == "ok"]
                for k, v in zip(others, key_t):
                    sel = sel[sel[k] == v]
                mean, lo, hi = [], [], []
                for v in g[xkey]:
                    at = sel[sel[xkey] == v]
                    total = len(at)
                    over = int((at[metric] > limit).sum())
                    mean.append(over / total if total else math.nan)
                    l, h = wilson(over, total)
                    lo.append(l)
                    hi.append(h)
                mean, lo, hi = map(np.asarray, (mean, lo, hi))
            series.append((np.asarray(xs, float), mean, lo, hi))
        for s, (xs, mean, lo, hi) in enumerate(series):
            xo = _offsets(xs, len(series), logx, categorical)[s]
            colour = SERIES_COLOURS[s % len(SERIES_COLOURS)]
            yerr = np.vstack([mean - lo, hi - mean])
            h = ax.errorbar(xo, mean, yerr=yerr, color=colour, marker=MARKERS[s % len(MARKERS)], ms=4.5, lw=1.4,
                            capsize=2.5, elinewidth=1.0, label=series_names[s], zorder=3 + s)
            if p == 0:
                handles.append(h)
        if kind == "metric":
            ax.set_title(label_of(metric) + ", mean and 95 % CI", fontsize=9)
            ax.set_ylabel(label_of(metric))
            if lower_bound(metric) == 0.0:
                ax.set_ylim(bottom=0)
        else:
            ax.set_title(f"fraction of runs with {label_of(metric)} > {limit:g}, Wilson 95 % CI", fontsize=9)
            ax.set_ylabel("fraction of runs")
            ax.set_ylim(-0.02, 1.02)
        if logx and not categorical:
            ax.set_xscale("log")
        if categorical:
            ax.set_xticks(range(len(xs_all)))
            ax.set_xticklabels([_value_label(agg, xkey, v) for v in xs_all])
        elif len(xs_all) <= 12:
            ax.set_xticks([float(v) for v in xs_all])
            ax.set_xticklabels([f"{float(v):g}" for v in xs_all])
            ax.minorticks_off()
    for ax in flat[max(0, len(panels) - cols):len(panels)]:
        ax.set_xlabel(label_of(xkey))
        ax.tick_params(labelbottom=True)
    if title:
        fig.suptitle(title)
    ncol = min(len(handles), 3)
    fig.legend(handles, [h.get_label() for h in handles], loc="lower center", ncol=ncol, frameon=False)
    legend_rows = math.ceil(len(handles) / ncol) if ncol else 0
    fig.tight_layout(rect=(0, 0.02 + 0.03 * legend_rows, 1, 0.96 if title else 1))
    return fig


# ----------------------------------------------------------------------------------------------
# Tables


def figure_table(path, metrics=None, claims=None, names=None, title=""):
    """One panel per metric of an ``obs_track table`` CSV: each scenario's mean over its seeds
    (dot), its standard deviation (thick bar, clipped at the physical bound) and its range
    (thin bar); with ``claims`` (the --claims CSV) a panel of each claim's pass rate with its
    Wilson 95 % interval."""
    import numpy as np
    from .readers import load_table
    plt = _pyplot()
    try:
        table = load_table(path)
    except (OSError, ValueError) as e:
        raise InputError(str(e)) from None
    if "scenario" not in table.columns or "seeds" not in table.columns:
        raise InputError(f"{path}: not a table of obs_track table (expected scenario,seeds,... in its header)")
    metrics = metrics or ["est_err_mean_m", "track_err_mean_m", "obs_score_s"]
    for m in metrics:
        if f"{m}_mean" not in table.columns:
            raise InputError(f"-m: no metric {m} in {path}")
    labels = names or [os.path.splitext(os.path.basename(s))[0] for s in table["scenario"]]
    if len(labels) != len(table):
        raise InputError(f"-k: {len(labels)} names for {len(table)} scenarios")
    claim_frame = None
    if claims:
        try:
            claim_frame = load_table(claims)
        except (OSError, ValueError) as e:
            raise InputError(str(e)) from None
        if "seed" not in claim_frame.columns:
            raise InputError(f"--claims {claims}: not a claims CSV (expected seed,... in its header)")
    panels = len(metrics) + (1 if claim_frame is not None else 0)
    rows, cols = _grid(panels, cols_max=3)
    fig, axs = plt.subplots(rows, cols, figsize=(4.6 * cols, 0.45 * len(table) * rows + 2.2 * rows + 0.6),
                            squeeze=False)
    flat = [a for row in axs for a in row]
    for ax in flat[panels:]:
        ax.set_visible(False)
    y = np.arange(len(table))[::-1]
    for p, m in enumerate(metrics):
        ax = flat[p]
        mean, std = table[f"{m}_mean"].to_numpy(float), table[f"{m}_std"].to_numpy(float)
        lo_r, hi_r = table[f"{m}_min"].to_numpy(float), table[f"{m}_max"].to_numpy(float)
        lo_s, hi_s = mean - std, mean + std
        bound = lower_bound(m)
        if bound is not None:
            lo_s = np.maximum(lo_s, bound)
        ax.hlines(y, lo_r, hi_r, color="#999999", lw=1.0, zorder=1, label="range over the seeds")
        ax.hlines(y, lo_s, hi_s, color=SKY, lw=5, zorder=2, label="mean ± std (clipped at 0)")
        ax.scatter(mean, y, color=BLUE, s=26, zorder=3, label="mean")
        ax.set_yticks(y)
        ax.set_yticklabels(labels if p % cols == 0 else [""] * len(labels))
        ax.set_xlabel(label_of(m))
        if m.startswith(("est_err", "track_err")):
            ax.set_xscale("log")
        elif bound == 0.0:
            ax.set_xlim(left=0)
    if claim_frame is not None:
        ax = flat[len(metrics)]
        claim_cols = [c for c in claim_frame.columns if c not in ("seed", "vehicle")]
        n = len(claim_frame)
        rates = [claim_frame[c].sum() / n for c in claim_cols]
        ci = [wilson(int(claim_frame[c].sum()), n) for c in claim_cols]
        yc = np.arange(len(claim_cols))[::-1]
        ax.hlines(yc, [c[0] for c in ci], [c[1] for c in ci], color=ORANGE, lw=5, zorder=2, alpha=0.6)
        ax.scatter(rates, yc, color=VERMILLION, marker="D", s=26, zorder=3, label="claim pass rate (Wilson 95 % CI)")
        ax.set_yticks(yc)
        ax.set_yticklabels(claim_cols)
        ax.set_xlim(-0.02, 1.02)
        ax.set_xlabel(f"fraction of the {n} seeds where the claim holds")
    handles, texts = flat[0].get_legend_handles_labels()
    if claim_frame is not None:
        h2, t2 = flat[len(metrics)].get_legend_handles_labels()
        handles, texts = handles + h2, texts + t2
    seeds = table["seeds"].iloc[0]
    fig.suptitle(title or f"{os.path.basename(path)}: seeds {seeds}")
    fig.legend(handles, texts, loc="lower center", ncol=len(handles), frameon=False)
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    return fig


# ----------------------------------------------------------------------------------------------
# Command line


def figure_team(directory, title=""):
    """A team's run (a scenario with `trackers:`): the target's and every tracker's x-y path with
    starts, directions of travel and each tracker's estimate of the target every 10 s (left), and
    each tracker's localization error over time, on a log axis (right)."""
    from .readers import load_trackers, load_timeseries
    try:
        trackers = load_trackers(directory)
        team = load_timeseries(os.path.join(directory, "timeseries.csv"))
    except (OSError, ValueError) as e:
        raise InputError(str(e)) from None
    plt = _pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.8))
    tx, ty = team["target_x"].to_numpy(), team["target_y"].to_numpy()
    handles = [left.plot(tx, ty, color=TARGET, lw=1.3, ls="--", zorder=1, label="target")[0]]
    _arrows(left, tx, ty, TARGET, zorder=1)
    left.scatter([tx[0]], [ty[0]], marker="o", s=36, facecolor="white", edgecolor=TARGET, lw=1.5, zorder=6)
    for k, (i, rows) in enumerate(trackers.groupby("tracker")):
        colour = SERIES_COLOURS[k % len(SERIES_COLOURS)]
        x, y = rows["x"].to_numpy(), rows["y"].to_numpy()
        handles.append(left.plot(x, y, color=colour, lw=1.4, zorder=4, label=f"tracker {i}")[0])
        _arrows(left, x, y, colour, zorder=4)
        left.scatter([x[0]], [y[0]], marker="o", s=36, facecolor="white", edgecolor=colour, lw=1.5, zorder=6)
        every = rows[(rows["t"] % 10.0).abs() < 1e-6]
        left.scatter(every["target_est_x"], every["target_est_y"], marker="x", s=14, color=colour, lw=1.0, zorder=3)
        right.plot(rows["t"], rows["target_err"].clip(lower=1e-6), color=colour, lw=1.2, label=f"tracker {i}")
    left.set_aspect("equal", adjustable="datalim")
    left.set_xlabel("x (m)")
    left.set_ylabel("y (m)")
    left.set_title("paths (o start; x each tracker's estimate of the target, every 10 s)", fontsize=9)
    right.set_yscale("log")
    right.set_xlabel("t (s)")
    right.set_ylabel(r"localization error $\|x_t - \hat{x}_t\|$ (m)")
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 6), fontsize=8, frameon=False)
    if title:
        fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    return fig


def _list(text):
    return [t for t in (text or "").split(",") if t]


def _parse_refs(values):
    refs = []
    for v in values or []:
        value, _, text = v.partition("=")
        try:
            refs.append((float(value), text or value))
        except ValueError:
            raise InputError(f"--ref {v}: expected VALUE=LABEL") from None
    return refs


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise InputError(message)


def main(argv=None):
    parser = _Parser(prog="python3 -m obs_track.plot", description="Draws obs_track's figures (matplotlib).")
    sub = parser.add_subparsers(dest="kind", required=True)

    def common(p, default_out):
        p.add_argument("-o", "--output", default=default_out, help="writes OUTPUT.png, OUTPUT.svg (see --formats)")
        p.add_argument("-t", "--title", default="", help="the figure's title")
        p.add_argument("--formats", default="png,svg", help="comma-separated: png, svg, pdf (default png,svg)")

    p = sub.add_parser("paths", help="x-y paths, one panel per run (and depth and x-y-z for 3D vehicles)")
    common(p, "paths")
    p.add_argument("--series", default="", help="columns drawn over time in one more panel (e.g. est_err)")
    p.add_argument("--ref", action="append", help="VALUE=LABEL: a reference line in the --series panel")
    p.add_argument("runs", nargs="+", metavar="RUN_DIR[=LABEL]")

    p = sub.add_parser("timeseries", help="columns of timeseries.csv over time, every run in each panel")
    common(p, "timeseries")
    p.add_argument("-c", "--columns", default="est_err,track_err", help="comma-separated columns (default est_err,track_err)")
    p.add_argument("--log", default="", help="columns drawn on a logarithmic axis")
    p.add_argument("--ref", action="append", help="VALUE=LABEL: a reference line in the first panel")
    p.add_argument("runs", nargs="+", metavar="RUN_DIR[=LABEL]")

    p = sub.add_parser("sweep", help="a sweep's metrics against one varied key (aggregate.csv)")
    common(p, None)
    p.add_argument("-x", "--x-key", default=None, help="the varied key on the x axis (default: the first)")
    p.add_argument("-m", "--metrics", default="", help="comma-separated summary columns")
    p.add_argument("-f", "--fraction", default=None, help="METRIC>LIMIT: a panel of the fraction of runs over it")
    p.add_argument("-k", "--names", default="", help="comma-separated names of the lines, in the grid's order")
    p.add_argument("-l", "--log-x", action="store_true", help="logarithmic x axis")
    p.add_argument("dir", metavar="DIR")

    p = sub.add_parser("team", help="a team's run (trackers:): every tracker's path and localization error")
    common(p, "team")
    p.add_argument("dir", metavar="RUN_DIR")

    p = sub.add_parser("table", help="an obs_track table CSV: per metric, each scenario's mean, std and range")
    common(p, None)
    p.add_argument("-m", "--metrics", default="", help="comma-separated summary columns")
    p.add_argument("--claims", default=None, help="the table's --claims CSV: a panel of pass rates")
    p.add_argument("-k", "--names", default="", help="comma-separated names of the scenarios, in the table's order")
    p.add_argument("table", metavar="TABLE.csv")

    try:
        a = parser.parse_args(argv)
        formats = _list(a.formats)
        for f in formats:
            if f not in ("png", "svg", "pdf"):
                raise InputError(f"--formats: {f}: expected png, svg or pdf")
        if a.kind == "paths":
            fig = figure_paths(load_runs(a.runs), a.title, _list(a.series), _parse_refs(a.ref))
            out = a.output
        elif a.kind == "timeseries":
            fig = figure_timeseries(load_runs(a.runs), _list(a.columns), a.title, set(_list(a.log)), _parse_refs(a.ref))
            out = a.output
        elif a.kind == "team":
            if not os.path.isdir(a.dir):
                raise InputError(f"{a.dir}: no such run directory")
            fig = figure_team(a.dir, a.title)
            out = a.output
        elif a.kind == "sweep":
            if not os.path.isdir(a.dir):
                raise InputError(f"{a.dir}: no such sweep directory")
            fig = figure_sweep(a.dir, a.x_key, _list(a.metrics) or None, a.fraction, _list(a.names) or None,
                               a.log_x, a.title or os.path.basename(os.path.normpath(a.dir)))
            out = a.output or os.path.join(a.dir, "sweep")
        else:
            fig = figure_table(a.table, _list(a.metrics) or None, a.claims, _list(a.names) or None, a.title)
            out = a.output or os.path.splitext(a.table)[0]
    except InputError as e:
        print(f"obs_track.plot: {e}", file=sys.stderr)
        return 2
    written = save(fig, out, formats)
    print("wrote " + ", ".join(written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
