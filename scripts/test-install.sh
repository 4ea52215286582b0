#!/usr/bin/env bash
# The install test (ctest: install_staging): `cmake --install` into a staging prefix and the
# Debian package from CPack, each unpacked where no build tree is; the installed obs_track must
# run a bundled scenario from its installed share/ directory, and the plot script must work.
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
for f in configs/unicycle.yaml configs/glider.yaml scenarios/paper/table1/output_cbf.yaml scripts/plot-paths.sh; do
  [ -f "$share/$f" ] || { echo "FAIL: $share/$f not installed" >&2; exit 1; }
done
[ -f "$work/stage/share/doc/obs_track/README.md" ] || { echo "FAIL: README.md not installed" >&2; exit 1; }
(cd "$work" && "$stage_bin" run "$share/scenarios/paper/table1/output_cbf.yaml" -o run1 --set simulation.duration=20 >/dev/null)
[ -f "$work/run1/summary.csv" ] || { echo "FAIL: the installed obs_track wrote no summary" >&2; exit 1; }
(cd "$work" && "$share/scripts/plot-paths.sh" -o paths run1="installed" >/dev/null)
[ -f "$work/paths.png" ] || { echo "FAIL: the installed plot script drew nothing" >&2; exit 1; }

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
echo "ok: installed and packaged obs_track ($(basename "$deb")) run bundled scenarios"
