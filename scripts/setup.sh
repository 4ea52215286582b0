#!/usr/bin/env bash
# Installs the Debian packages obs_track needs, if any is missing. Idempotent; works as root
# or through sudo.
set -euo pipefail

packages=(
  build-essential cmake
  libeigen3-dev          # linear algebra, AutoDiff Jacobians
  libsundials-dev        # CVODE
  libyaml-cpp-dev        # scenario files
  libcli11-dev           # command line
  catch2                 # tests
  libnlopt-cxx-dev       # nonlinear programs (MPC, glider barrier)
  gnuplot-nox            # figures
  python3                # docs: results pages rendered from CSV, reference pages from the program (scripts/*.py)
  file dpkg-dev          # the Debian package: CPack finds its library dependencies with file and dpkg-shlibdeps
  munge slurmctld slurmd slurm-client  # the test of scripts/sweep-slurm.sh under a real single-node Slurm
  clang                  # the fuzzer: libFuzzer is clang's (fuzz/, scripts/fuzz.sh)
  libclang-rt-14-dev     # clang's runtimes: libFuzzer, ASan and UBSan for the fuzz target
)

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
"${sudo[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
