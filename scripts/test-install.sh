#!/usr/bin/env bash
# The install test (ctest: install_staging): `cmake --install` into a staging prefix and the
# Debian package from CPack, each unpacked where no build tree is; the installed obs_track must
# run a bundled scenario from its installed share/ directory, and the installed Python package
# (when the build has it) must run one and draw its paths.
# Usage: test-install.sh BUILD_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

echo "== cmake --install into $work/stage"
cmake --install "$build" --prefix "$work/stage" >/dev/null
stage_bin="$work/stage/bin/obs_track"
share="$work/stage/share/obs_track"
[ -x "$stage_bin" ] || { echo "FAIL: no $stage_bin" >&2; exit 1; }
for f in configs/unicycle.yaml configs/glider.yaml scenarios/paper/table1/output_cbf.yaml scripts/sweep-slurm.sh; do
  [ -f "$share/$f" ] || { echo "FAIL: $share/$f not installed" >&2; exit 1; }
done
[ -f "$work/stage/share/doc/obs_track/README.md" ] || { echo "FAIL: README.md not installed" >&2; exit 1; }
(cd "$work" && "$stage_bin" run "$share/scenarios/paper/table1/output_cbf.yaml" -o run1 --set simulation.duration=20 >/dev/null)
[ -f "$work/run1/summary.csv" ] || { echo "FAIL: the installed obs_track wrote no summary" >&2; exit 1; }
# python_package DIST_PACKAGES SHARE: the installed package imports on its own (no build tree
# on the path), runs a bundled scenario and draws the paths of run1.
python_package() {
  local site="$1" share_dir="$2" python=/usr/bin/python3
  [ -x "$python" ] || python=python3
  (cd "$work" && env -u PYTHONPATH PYTHONPATH="$site" "$python" -c "
import obs_track, sys
assert obs_track.__file__.startswith('$site'), obs_track.__file__
r = obs_track.run('$share_dir/scenarios/paper/table1/output_cbf.yaml', set={'simulation.duration': 20})
assert r.ok and len(r.timeseries['t']) == 101, r
assert obs_track.load_run('run1').summary['est_err_mean_m'].iloc[0] == float(obs_track.format_numbers([r.summary['est_err_mean_m']])[0])
" && env -u PYTHONPATH PYTHONPATH="$site" "$python" -m obs_track.plot paths -o "paths_$3" run1="installed" >/dev/null) ||
    { echo "FAIL: the $3 Python package does not run" >&2; exit 1; }
  [ -s "$work/paths_$3.png" ] || { echo "FAIL: the $3 Python package drew nothing" >&2; exit 1; }
}
with_python=0
[ -d "$build/python/obs_track" ] && with_python=1
if [ $with_python = 1 ]; then
  python_package "$work/stage/lib/python3/dist-packages" "$share" installed
fi

echo "== cpack -G DEB"
(cd "$build" && cpack -G DEB -B "$work/package" >/dev/null)
deb="$(ls "$work"/package/obs_track_*.deb)"
# (Read whole first: grep -q stops early, and under pipefail dpkg-deb's SIGPIPE would fail the test.)
info="$(dpkg-deb --info "$deb")"
[[ "$info" == *"Depends:"*"libsundials"* ]] || { echo "FAIL: $deb does not depend on SUNDIALS" >&2; echo "$info" >&2; exit 1; }
dpkg-deb -x "$deb" "$work/root"
root_bin="$work/root/usr/bin/obs_track"
[ -x "$root_bin" ] || { echo "FAIL: $deb has no usr/bin/obs_track" >&2; exit 1; }
(cd "$work" && "$root_bin" run "$work/root/usr/share/obs_track/scenarios/paper/table2/output_cbf.yaml" -o run2 \
  --set simulation.duration=10 >/dev/null)
[ -f "$work/run2/summary.csv" ] || { echo "FAIL: the packaged obs_track wrote no summary" >&2; exit 1; }
if [ $with_python = 1 ]; then
  python_package "$work/root/usr/lib/python3/dist-packages" "$work/root/usr/share/obs_track" packaged
fi
echo "ok: installed and packaged obs_track ($(basename "$deb")) run bundled scenarios"
