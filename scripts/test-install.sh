#!/usr/bin/env bash
# The install test (ctest: install_staging): `cmake --install` into a staging prefix and the
# Debian package from CPack, each unpacked where no build tree is; the installed obs_track must
# run a bundled scenario from its installed share/ directory, and the installed Python package
# (when the build has it) must run one and draw its paths. The package itself is checked as a
# Debian user would meet it: its name and control fields, its copyright file (DEP-5), changelog
# and manual page (rendered by man), and lintian with no error and no warning but those listed
# in LINTIAN_ACCEPTED below (docs/guide/installing.md says why each stays).
# Needs file, dpkg-dev, man-db and lintian (scripts/setup.sh installs them).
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
for f in README.md CHANGELOG.md copyright changelog.gz; do
  [ -f "$work/stage/share/doc/obs-track/$f" ] || { echo "FAIL: share/doc/obs-track/$f not installed" >&2; exit 1; }
done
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
for tool in dpkg-parsechangelog man lintian; do
  command -v "$tool" >/dev/null || { echo "FAIL: needs $tool (scripts/setup.sh installs it)" >&2; exit 1; }
done
(cd "$build" && cpack -G DEB -B "$work/package" >/dev/null)
version="$("$build/obs_track" --version)"
version="${version##* }"
arch="$(dpkg --print-architecture)"
deb="$work/package/obs-track_${version}_${arch}.deb"
[ -f "$deb" ] || { echo "FAIL: no $(basename "$deb"); cpack wrote: $(ls "$work/package")" >&2; exit 1; }
fail_deb() { echo "FAIL: $(basename "$deb"): $*" >&2; exit 1; }
# (Each output read whole first: grep -q stops early, and under pipefail dpkg-deb's SIGPIPE
# would fail the test.)
field() { dpkg-deb -f "$deb" "$1"; }
maintainer="Obstrack maintainers <maintainers@users.noreply.obstrack.example>"
for kv in "Package=obs-track" "Version=$version" "Architecture=$arch" "Section=science" \
          "Priority=optional" "Maintainer=$maintainer"; do
  got="$(field "${kv%%=*}")"
  [ "$got" = "${kv#*=}" ] || fail_deb "${kv%%=*} is '$got', not '${kv#*=}'"
done
depends="$(field Depends)"
[[ "$depends" == *libsundials* && "$depends" == *libyaml-cpp* && "$depends" == *libnlopt* ]] ||
  fail_deb "Depends lacks a linked library: $depends"
description="$(field Description)"
[ "$(printf '%s\n' "$description" | wc -l)" -ge 5 ] || fail_deb "no extended description: $description"
listing="$(dpkg-deb -c "$deb")"
for f in usr/bin/obs_track usr/share/man/man1/obs_track.1.gz usr/share/doc/obs-track/copyright \
         usr/share/doc/obs-track/changelog.gz usr/share/doc/obs-track/README.md; do
  [[ "$listing" == *" ./$f"$'\n'* || "$listing" == *" ./$f" ]] || fail_deb "no $f"
done
[[ "$listing" != *"usr/share/doc/obs_track"* ]] || fail_deb "documentation under usr/share/doc/obs_track"
if [ $with_python = 1 ]; then
  # The compiled module loads only into the Python it was built for: Depends says which.
  py="$("$build/python/bin/python3" -c 'import sys; print(sys.version_info[0], sys.version_info[1])')"
  read -r major minor <<<"$py"
  want="python3 (>= $major.$minor~), python3 (<< $major.$((minor + 1)))"
  [[ "$depends" == *"$want"* ]] || fail_deb "Depends lacks '$want': $depends"
  [[ "$listing" == *" ./usr/lib/python3/dist-packages/obs_track/__init__.py"* &&
     "$listing" == *" ./usr/lib/python3/dist-packages/obs_track/_core."*".so"* ]] ||
    fail_deb "no Python package in usr/lib/python3/dist-packages/obs_track"
fi
dpkg-deb -x "$deb" "$work/root"
root_bin="$work/root/usr/bin/obs_track"
[ -x "$root_bin" ] || { echo "FAIL: $deb has no usr/bin/obs_track" >&2; exit 1; }
doc="$work/root/usr/share/doc/obs-track"
[ "$(head -n 1 "$doc/copyright")" = "Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/" ] ||
  fail_deb "copyright is not machine-readable (DEP-5)"
gzip -t "$doc/changelog.gz" || fail_deb "changelog.gz is not gzip"
zcat "$doc/changelog.gz" >"$work/changelog"
for kv in "Source=obs-track" "Version=$version" "Maintainer=$maintainer"; do
  got="$(dpkg-parsechangelog -l "$work/changelog" -S "${kv%%=*}")"
  [ "$got" = "${kv#*=}" ] || fail_deb "changelog.gz: ${kv%%=*} is '$got', not '${kv#*=}'"
done
# The manual page renders without a warning and has every subcommand the program lists.
page="$(LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -E UTF-8 -l "$work/root/usr/share/man/man1/obs_track.1.gz" 2>"$work/man.err")"
[ ! -s "$work/man.err" ] || { cat "$work/man.err" >&2; fail_deb "man warns on obs_track.1.gz"; }
help="$("$root_bin" --help)"
subcommands="$(printf '%s\n' "$help" | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF { print $1 }')"
[ -n "$subcommands" ] || fail_deb "obs_track --help lists no subcommands"
for sub in $subcommands; do
  [[ "$page" == *"obs_track $sub [OPTIONS]"* ]] || fail_deb "the manual page lacks obs_track $sub"
done
# lintian: no error; a warning only when accepted here (docs/guide/installing.md says why).
LINTIAN_ACCEPTED=()
rc=0
lintian_out="$(lintian --no-cfg --display-level '>=warning' "$deb" 2>"$work/lintian.err")" || rc=$?
# 2: it found what it fails on by default (an error; judged below with the warnings); 1: lintian
# itself failed.
[ $rc = 0 ] || [ $rc = 2 ] || { cat "$work/lintian.err" >&2; fail_deb "lintian itself failed (exit $rc)"; }
printf '%s\n' "$lintian_out" >"$work/lintian.txt"
unaccepted="$(printf '%s\n' "$lintian_out" | awk -v ok="${LINTIAN_ACCEPTED[*]-}" '
  BEGIN { n = split(ok, a, " "); for (i = 1; i <= n; i++) accepted[a[i]] = 1 }
  /^[EW]: / { if (!($3 in accepted)) print }')"
if [ -n "$unaccepted" ]; then
  echo "lintian:" >&2; cat "$work/lintian.txt" >&2
  fail_deb "lintian reports the above"
fi
echo "lintian: ${lintian_out:-clean}"
(cd "$work" && "$root_bin" run "$work/root/usr/share/obs_track/scenarios/paper/table2/output_cbf.yaml" -o run2 \
  --set simulation.duration=10 >/dev/null)
[ -f "$work/run2/summary.csv" ] || { echo "FAIL: the packaged obs_track wrote no summary" >&2; exit 1; }
if [ $with_python = 1 ]; then
  python_package "$work/root/usr/lib/python3/dist-packages" "$work/root/usr/share/obs_track" packaged
fi
echo "ok: installed and packaged obs_track ($(basename "$deb")) run bundled scenarios"
