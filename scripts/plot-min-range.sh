#!/usr/bin/env bash
# The figure of docs/results/min-range-input-aware.md: seed 1 under state feedback of the
# unicycle (bound 0.3 m) and the glider (bound 0.8 m in 3D, target at 3 m depth) with today's
# exponential min_range, with stopping_distance, with backup_set and with backup_set sampled. Top: the path relative to the target
# (x_r, y_r) with the bound drawn (for the glider the 3D bound's horizontal circle: the path may
# cross it while passing above or below); bottom: the true 3D distance over time with the bound.
# Usage: plot-min-range.sh OBS_TRACK [OUT]   (OUT default: docs/min_range_paths; writes OUT.png)
# Drawn by matplotlib with the conventions of python3 -m obs_track.plot (python/obs_track/plot.py).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: $0 OBS_TRACK [OUT]" >&2; exit 2; }
bin="$1"; out="${2:-$root/docs/min_range_paths}"
python=/usr/bin/python3; [ -x "$python" ] || python=python3  # Debian's, with python3-matplotlib
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
runs=(exponential stopping backup backup_sampled)
for vehicle in unicycle glider; do
  for form in "${runs[@]}"; do
    "$bin" run "$root/scenarios/studies/min_range/${vehicle}_${form}_state.yaml" --seed 1 -o "$work/${vehicle}_$form" >/dev/null
  done
done
PYTHONPATH="$root/python" "$python" - "$work" "$out" <<'PY'
import sys
import numpy as np
import obs_track
from obs_track import plot

work, out = sys.argv[1], sys.argv[2]
plt = plot._pyplot()
forms = [("exponential", "min_range"), ("stopping", "stopping_distance"), ("backup", "backup_set"),
         ("backup_sampled", "backup_set sampled")]
fig, axes = plt.subplots(2, 2, figsize=(11, 9.5))
for col, (vehicle, bound, depth) in enumerate([("unicycle", 0.3, None), ("glider", 0.8, 3.0)]):
    top, bottom = axes[0][col], axes[1][col]
    circle = np.linspace(0, 2 * np.pi, 200)
    for i, (form, name) in enumerate(forms):
        ts = obs_track.load_run(f"{work}/{vehicle}_{form}").timeseries
        colour = plot.SERIES_COLOURS[i]
        top.plot(ts["x_r"], ts["y_r"], color=colour, lw=1.2, label=name, zorder=3 + i)
        top.scatter([ts["x_r"].iloc[0]], [ts["y_r"].iloc[0]], marker="o", s=30, facecolor="white",
                    edgecolor=colour, lw=1.5, zorder=10)
        plot._arrows(top, ts["x_r"], ts["y_r"], colour, count=4, zorder=3 + i)
        distance = ts["track_err"] if depth is None else np.hypot(ts["track_err"], ts["z"] - depth)
        bottom.plot(ts["t"], distance, color=colour, lw=1.2, zorder=3 + i)
    top.plot(bound * np.cos(circle), bound * np.sin(circle), color=plot.BLACK, ls="--", lw=1.5, label="bound", zorder=20)
    bottom.axhline(bound, color=plot.BLACK, ls="--", lw=1.5, zorder=20)
    top.set_aspect("equal", adjustable="datalim")
    top.set_xlabel(r"$x_r$ (m)")
    top.set_ylabel(r"$y_r$ (m)")
    top.set_title(f"{vehicle}: path relative to the target, bound {bound} m" +
                  (" (3D; its horizontal circle)" if depth else ""))
    bottom.set_xlabel("time t (s)")
    bottom.set_ylabel("true 3D distance to the target (m)" if depth else "true distance to the target (m)")
    bottom.set_ylim(0, 5 if depth else 1.5)
    bottom.set_title(f"{vehicle}: true distance to the target")
handles, labels = axes[0][0].get_legend_handles_labels()
fig.suptitle("Minimum range, seed 1, state feedback")
fig.legend(handles, labels, loc="lower center", ncol=len(handles), frameon=False)
fig.tight_layout(rect=(0, 0.04, 1, 0.97))
print("wrote " + ", ".join(plot.save(fig, out, ["png"])))
PY
