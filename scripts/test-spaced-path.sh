#!/usr/bin/env bash
# The scripts that the rest of the suite does not run, and those it runs from the source tree,
# run from a copy of the tree in a path with spaces, the executable copied beside it into a
# directory with a space too: a script that splits a path, or finds its root by a path it
# splits, fails here. (The long ones, reproduce.sh and the studies at full size, and the ones
# that build, setup.sh, build.sh and test.sh, are run from such a path by the fresh-clone check
# of docs/guide/testing.md; the Slurm and packaging scripts by their own tests.)
# Usage: scripts/test-spaced-path.sh BUILD_DIR [PYTHON3]   (exit 0: every script ran clean)
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 BUILD_DIR [PYTHON3]" >&2; exit 2; }
build="$(cd "$1" && pwd)"
python="${2:-/usr/bin/python3}"
root="$(cd "$(dirname "$0")/.." && pwd)"
base="$(mktemp -d)"
trap '[ -n "${KEEP:-}" ] || rm -rf "$base"' EXIT
copy="$base/a dir with spaces/obs track 'q'"
mkdir -p "$copy/build dir"
for part in scripts scenarios configs docs fuzz tests src python packaging README.md CHANGELOG.md CMakeLists.txt LICENSE; do
  cp -r "$root/$part" "$copy/"
done
cp "$build/obs_track" "$copy/build dir/obs_track"
bin="$copy/build dir/obs_track"
scratch="$base/scratch with spaces"
mkdir -p "$scratch"

failed=0
# check NAME COMMAND...: runs it from the copy's root; prints ok, or FAIL with its output's tail.
check() {
  local name="$1"
  shift
  if (cd "$copy" && "$@") > "$base/out.txt" 2>&1; then
    echo "ok: $name"
  else
    echo "FAIL: $name"
    tail -n 20 "$base/out.txt" | sed 's/^/    /'
    failed=1
  fi
}

check "gen-reference.py --check" "$python" scripts/gen-reference.py "$bin" --check
check "check-docs.py" "$python" scripts/check-docs.py
check "check-page-numbers.py" "$python" scripts/check-page-numbers.py
for page in results teams localization calibration; do
  check "render-$page.py --check" "$python" "scripts/render-$page.py" --check
done
# The third round's examples: what they print from the copy is what they print from the tree,
# paths and clocks aside (a split path would show as a command not found, a missing file, a
# different exit code).
"$root/scripts/hardening-examples.sh" "$build/obs_track" 3 > "$scratch/examples_tree.txt" 2>&1 || true
check "hardening-examples.sh 3" "$copy/scripts/hardening-examples.sh" "$bin" 3
cp "$base/out.txt" "$scratch/examples_copy.txt"
check "hardening-examples.sh 3 prints what it prints from the tree" "$python" - "$scratch/examples_tree.txt" \
  "$scratch/examples_copy.txt" "$root" "$build/obs_track" "$copy" "$bin" <<'PY'
import re, shlex, sys
tree, copy, root, tree_bin, copy_root, copy_bin = sys.argv[1:]
def normal(path, pairs):
    text = open(path).read()
    for long, short in pairs:
        for form in (long, shlex.quote(long), long.replace(" ", "\\ ").replace("'", "\\'")):
            text = text.replace(form, short)
    text = re.sub(r"/tmp/tmp[.A-Za-z0-9]+", "$T", text)
    return re.sub(r"[0-9.]+ s elapsed|wall [0-9.]+ s|[0-9.]+ runs/s|est err max/mean [^,]*", "#", text)
a = normal(tree, [(tree_bin, "BIN"), (root, "ROOT")])
b = normal(copy, [(copy_bin, "BIN"), (copy_root, "ROOT")])
if a != b:
    for x, y in zip(a.splitlines(), b.splitlines()):
        if x != y:
            print("tree: " + x + "\ncopy: " + y)
            break
    sys.exit(1)
PY
# A table's claims, then their summary, all in paths with spaces.
check "table --claims into a spaced path" "$bin" table scenarios/paper/table1/state_nocbf.yaml \
  scenarios/paper/table1/output_nocbf.yaml scenarios/paper/table1/state_cbf.yaml scenarios/paper/table1/output_cbf.yaml \
  --seeds 1-2 --set simulation.duration=4 -o "$scratch/t 1.csv" --claims "$scratch/claims 1.csv"
check "claims-summary.sh" scripts/claims-summary.sh "table 1=$scratch/claims 1.csv"
check "min-range-tables.py" "$python" scripts/min-range-tables.py docs/results/data
check "team-scenario.py" "$python" scripts/team-scenario.py 3 ring
check "figure-auv-paths.sh" env MPLBACKEND=Agg scripts/figure-auv-paths.sh "$bin" "$scratch/auv paths"
check "its figure was written" test -s "$scratch/auv paths.png"
exit "$failed"
