#!/usr/bin/env bash
# The AUV's x-y paths for docs/model/auv.md: the CBF-off cases, one seed that tracks and one that
# loses the target under output feedback, and that seed again with the AUV 3 m below the target.
# Usage: figure-auv-paths.sh OBS_TRACK [OUT]   (OUT default: docs/auv_paths; writes OUT.png)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: $0 OBS_TRACK [OUT]" >&2; exit 2; }
bin="$1"; out="${2:-$root/docs/auv_paths}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$bin" run "$root/scenarios/auv/state_nocbf.yaml" --seed 1 -o "$work/state_1" >/dev/null
"$bin" run "$root/scenarios/auv/output_nocbf.yaml" --seed 1 -o "$work/output_1" >/dev/null
"$bin" run "$root/scenarios/auv/output_nocbf.yaml" --seed 2 -o "$work/output_2" >/dev/null
"$bin" run "$root/scenarios/auv/output_nocbf.yaml" --seed 2 --set controller.one_step_mpc.depth_offset=3 \
  -o "$work/output_2_deep" >/dev/null
python=/usr/bin/python3; [ -x "$python" ] || python=python3  # Debian's, with python3-matplotlib
PYTHONPATH="$root/python" "$python" -m obs_track.plot paths -o "$out" -t "AUV, no CBF" \
  "$work/state_1=state feedback, seed 1" "$work/output_1=output feedback, seed 1" \
  "$work/output_2=output feedback, seed 2" "$work/output_2_deep=output feedback, seed 2, depth_offset 3 m"
rm -f "$out.svg"  # the page shows the PNG
