#!/usr/bin/env bash
# Installs the Debian packages obs_track needs to build, run and test, if any is missing; with
# --with EXTRA, also an extra's (repeatable):
#   --with slurm   munge and Slurm's daemons, for the test of scripts/sweep-slurm.sh under a real
#                  single-node Slurm (ctest: slurm_job_array; without them it says "skipped: needs slurm")
#   --with fuzz    clang and its runtimes, for scripts/fuzz.sh (libFuzzer, ASan, UBSan)
#   --with debroot debootstrap, for scripts/test-deb-root.sh (the Debian package installed by apt
#                  into a scratch Debian root)
# Idempotent; works as root or through sudo. apt waits for a lock another process holds (up to
# 10 minutes) instead of failing.
# Usage: scripts/setup.sh [--with slurm] [--with fuzz] [--with debroot]
set -euo pipefail

packages=(
  build-essential cmake
  libeigen3-dev          # linear algebra, AutoDiff Jacobians
  libsundials-dev        # CVODE
  libyaml-cpp-dev        # scenario files
  libcli11-dev           # command line
  catch2                 # tests
  libnlopt-cxx-dev       # nonlinear programs (MPC, glider barrier)
  python3                # docs: results pages rendered from CSV, reference pages from the program (scripts/*.py)
  python3-dev pybind11-dev  # the Python package's compiled simulator (python/, obs_track._core)
  python3-numpy python3-pandas python3-yaml  # the Python package's readers (docs/guide/python.md)
  python3-matplotlib     # figures (python3 -m obs_track.plot)
  python3-pytest         # the Python package's tests
  file dpkg-dev          # the Debian package: CPack finds its library dependencies with file and dpkg-shlibdeps
  lintian man-db         # the Debian package's test (install_staging): lintian, and man to render its manual page
  shellcheck             # scripts_shellcheck: every script's quoting of the text it passes on, checked
)

usage() { echo "usage: $0 [--with slurm] [--with fuzz] [--with debroot]" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --with)
      [ $# -ge 2 ] || usage
      case "$2" in
        slurm) packages+=(munge slurmctld slurmd slurm-client) ;;
        fuzz) packages+=(clang libclang-rt-14-dev) ;;  # libFuzzer, ASan and UBSan are clang's runtimes
        debroot) packages+=(debootstrap) ;;
        *) echo "$0: --with $2: expected slurm, fuzz or debroot" >&2; exit 2 ;;
      esac
      shift 2 ;;
    *) usage ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all packages present"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  sudo=()
elif command -v sudo >/dev/null 2>&1; then
  sudo=(sudo)
else
  echo "setup: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi
echo "setup: installing ${missing[*]}"
apt=(apt-get -o DPkg::Lock::Timeout=600)
"${sudo[@]}" "${apt[@]}" update -qq
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" "${apt[@]}" install -y -qq --no-install-recommends "${missing[@]}"
