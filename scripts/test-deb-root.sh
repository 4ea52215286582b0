#!/usr/bin/env bash
# The Debian package checked in a scratch root, not on the build machine: debootstrap lays a
# minimal Debian bookworm (minbase: essential packages and apt, no python3, none of obs_track's
# libraries) into a scratch folder, and inside it, by chroot:
#   1. `apt-get install --no-install-recommends ./obs-track_*.deb`: apt resolves the declared
#      Depends from the mirror, and nothing else comes along; with only those, `obs_track run`
#      runs a bundled scenario and `python3 -c 'import obs_track; obs_track.run(...)'` runs one
#      from Python (the compiled module, numpy for its timeseries);
#   2. the Recommends installed as well (pandas, matplotlib, PyYAML, as a plain `apt install`
#      brings them): the Python package reads the CLI's outputs and draws a figure;
#   3. `apt-get purge obs-track`: nothing of the package is left.
# Not part of ctest (it needs root, the mirror, and a few minutes); docs/guide/installing.md.
# Usage: scripts/test-deb-root.sh [--keep] [--no-recommends] [DEB]
#   DEB              the package to check (default: cpack -G DEB from the build tree,
#                    $OBS_TRACK_BUILD_DIR or build/, which must be built)
#   --keep           leave the scratch root (its path is printed) instead of removing it
#   --no-recommends  skip step 2
# Environment: OBS_TRACK_DEB_MIRROR (default http://deb.debian.org/debian), TMPDIR (where the
# scratch folder is made; about 1.5 GB with the Recommends).
set -euo pipefail
cd "$(dirname "$0")/.."
keep=0 recommends=1 deb=""
while [ $# -gt 0 ]; do
  case "$1" in
    --keep) keep=1 ;;
    --no-recommends) recommends=0 ;;
    -*) echo "usage: $0 [--keep] [--no-recommends] [DEB]" >&2; exit 2 ;;
    *) deb="$1" ;;
  esac
  shift
done
[ "$(id -u)" -eq 0 ] || { echo "$0: needs root (debootstrap, chroot, mount)" >&2; exit 1; }
command -v debootstrap >/dev/null || bash scripts/setup.sh --with debroot
mirror="${OBS_TRACK_DEB_MIRROR:-http://deb.debian.org/debian}"
start=$SECONDS
step() { echo "== [$((SECONDS - start)) s] $*"; }

work="$(mktemp -d "${TMPDIR:-/var/tmp}/obs-track-deb-root.XXXXXX")"
root="$work/root"
cleanup() {
  local rc=$?
  if mountpoint -q "$root/proc" 2>/dev/null; then umount "$root/proc" || umount -l "$root/proc"; fi
  if [ $keep = 1 ]; then
    echo "scratch root kept: $root"
  elif mountpoint -q "$root/proc" 2>/dev/null; then
    echo "$root/proc is still mounted: $work not removed" >&2
  else
    rm -rf --one-file-system "$work"
  fi
  exit $rc
}
trap cleanup EXIT

if [ -z "$deb" ]; then
  build="${OBS_TRACK_BUILD_DIR:-build}"
  [ -x "$build/obs_track" ] || { echo "$0: no $build/obs_track: build first (scripts/build.sh)" >&2; exit 1; }
  step "cpack -G DEB in $build"
  (cd "$build" && cpack -G DEB -B "$work/package" >/dev/null)
  deb="$(ls "$work"/package/obs-track_*.deb)"
fi
[ -f "$deb" ] || { echo "$0: no package $deb" >&2; exit 1; }
name="$(basename "$deb")"
echo "package: $name ($(dpkg-deb -f "$deb" Version), Depends: $(dpkg-deb -f "$deb" Depends))"

step "debootstrap --variant=minbase bookworm $root ($mirror)"
debootstrap --variant=minbase bookworm "$root" "$mirror" >"$work/debootstrap.log" 2>&1 ||
  { tail -n 30 "$work/debootstrap.log" >&2; echo "FAIL: debootstrap" >&2; exit 1; }
mountpoint -q "$root/proc" || mount -t proc proc "$root/proc"
in_root() { chroot "$root" env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LC_ALL=C.UTF-8 \
  DEBIAN_FRONTEND=noninteractive "$@"; }
for cmd in python3 obs_track; do
  if in_root sh -c "command -v $cmd" >/dev/null; then echo "FAIL: the fresh root already has $cmd" >&2; exit 1; fi
done
cp "$deb" "$root/tmp/$name"

step "apt-get install --no-install-recommends ./$name (in the root)"
in_root apt-get update -qq
in_root sh -c "cd /tmp && apt-get install -y -q --no-install-recommends ./$name" >"$work/install.log" 2>&1 ||
  { tail -n 30 "$work/install.log" >&2; echo "FAIL: apt-get install ./$name" >&2; exit 1; }
installed="$(awk '$1 == "Setting" && $2 == "up" { sub(/:.*/, "", $3); print $3 }' "$work/install.log" | sort)"
echo "  apt installed $(printf '%s\n' "$installed" | wc -l) packages:"
echo "$installed" | tr '\n' ' ' | fold -s -w 96 | sed 's/^/    /'; echo
# shellcheck disable=SC2016 # dpkg-query's own ${field} syntax, not the shell's
in_root dpkg-query -W -f='  ${Package} ${Version}: ${Status}\n' obs-track
# postinst byte-compiled the Python package (py3compile); the purge below must remove it.
in_root test -d /usr/lib/python3/dist-packages/obs_track/__pycache__ ||
  { echo "FAIL: postinst did not byte-compile the Python package" >&2; exit 1; }

step "obs_track run (Depends only)"
in_root sh -c 'cd /tmp && obs_track --version && obs_track run /usr/share/obs_track/scenarios/paper/table1/output_cbf.yaml -o run1 --set simulation.duration=20 >/dev/null && head -c 300 run1/summary.csv && echo'
in_root test -f /usr/share/man/man1/obs_track.1.gz
in_root test -f /usr/share/doc/obs-track/copyright
in_root test -f /usr/share/doc/obs-track/changelog.gz

step "python3 -c 'import obs_track; obs_track.run(...)' (Depends only)"
in_root sh -c 'cd /tmp && python3 -c "
import obs_track
print(obs_track.__file__)
r = obs_track.run(\"/usr/share/obs_track/scenarios/paper/table1/output_cbf.yaml\", set={\"simulation.duration\": 20})
assert r.ok and len(r.timeseries[\"t\"]) == 101, r
print(r)
"'

if [ $recommends = 1 ]; then
  recommended="$(dpkg-deb -f "$deb" Recommends | tr -d ',')"
  step "apt-get install $recommended (the Recommends)"
  read -ra recommended_packages <<< "$recommended"  # one word per package
  in_root apt-get install -y -q --no-install-recommends "${recommended_packages[@]}" >"$work/recommends.log" 2>&1 ||
    { tail -n 30 "$work/recommends.log" >&2; echo "FAIL: the Recommends do not install" >&2; exit 1; }
  step "the Python package's readers and figures"
  in_root sh -c 'cd /tmp && MPLBACKEND=Agg python3 -c "
import obs_track
d = obs_track.load_run(\"run1\")
print(\"load_run: est_err_mean_m\", d.summary[\"est_err_mean_m\"].iloc[0], \"|\", len(d.timeseries), \"rows\")
" && MPLBACKEND=Agg python3 -m obs_track.plot paths -o paths run1=packaged >/dev/null && test -s paths.png && ls -l paths.png'
fi

in_root apt-get clean
echo "  the scratch root: $(du -sh --one-file-system "$root" | cut -f1) (the downloaded packages removed)"
step "apt-get purge obs-track"
in_root apt-get purge -y -q obs-track >"$work/purge.log" 2>&1 ||
  { tail -n 30 "$work/purge.log" >&2; echo "FAIL: apt-get purge obs-track" >&2; exit 1; }
for p in /usr/bin/obs_track /usr/share/obs_track /usr/share/doc/obs-track /usr/lib/python3/dist-packages/obs_track \
         /usr/share/man/man1/obs_track.1.gz; do
  if [ -e "$root$p" ]; then echo "FAIL: $p is left after the purge" >&2; exit 1; fi
done
step "ok: $name installs by apt into a minimal bookworm, runs, and purges clean"
[ $keep = 1 ] || step "removing the scratch root"
