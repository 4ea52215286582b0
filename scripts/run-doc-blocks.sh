#!/usr/bin/env bash
# Runs the shell blocks of Markdown files as a user would type them, so that the README and the
# guides cannot rot (ctest: docs_shell_blocks). A block fenced with ```sh is run; ```console,
# ```text and the others are shown only. The blocks of one file run in order in one bash (a later
# block may read what an earlier one wrote), with `set -euo pipefail`, in a fresh directory where
# build/obs_track is the obs_track under test, build/python its Python package (when the build
# has one) and scenarios/, scripts/, configs/ and docs/ are the repository's. `python3` in a block is the
# interpreter the package was built for (build/python/bin/python3: Debian's, whose numpy, pandas
# and matplotlib the package uses), as it is on a Debian machine.
# Usage: run-doc-blocks.sh OBS_TRACK_BINARY FILE.md...
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 OBS_TRACK_BINARY FILE.md..." >&2; exit 2; }
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
shift
[ -x "$bin" ] || { echo "$0: $bin: not an executable" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
if [ "${OBS_TRACK_HAVE_PYTHON:-1}" = 0 ]; then
  echo "skipped: needs the Python package (this build has OBS_TRACK_BUILD_PYTHON off)"
  exit 77
fi
python_bin=""
[ -x "$(dirname "$bin")/python/bin/python3" ] && python_bin="$(dirname "$bin")/python/bin"
status=0
index=0
for doc in "$@"; do
  [ -f "$doc" ] || { echo "$0: $doc: no such file" >&2; exit 2; }
  index=$((index + 1))
  dir="$work/$index-$(basename "$doc" .md)"
  mkdir -p "$dir/build"
  ln -s "$bin" "$dir/build/obs_track"
  [ -d "$(dirname "$bin")/python/obs_track" ] && ln -s "$(dirname "$bin")/python" "$dir/build/python"
  for d in scenarios scripts configs docs; do ln -s "$root/$d" "$dir/$d"; done
  # The script: every ```sh block, each preceded by an echo of where it starts.
  awk -v doc="$doc" '
    /^```sh[[:space:]]*$/ { inside = 1; start = NR; printf "echo \"== %s:%d\"\n", doc, NR; next }
    /^```/ && inside { inside = 0; next }
    inside { print }
  ' "$doc" > "$dir/blocks.sh"
  blocks=$(grep -c '^echo "== ' "$dir/blocks.sh" || true)
  if ! (cd "$dir" && PATH="$python_bin${python_bin:+:}$PATH" bash -euo pipefail blocks.sh > "$dir/log" 2>&1); then
    echo "FAIL: $doc: a shell block failed; its output:" >&2
    tail -n 30 "$dir/log" >&2
    status=1
  else
    echo "ok: $doc ($blocks blocks)"
  fi
done
exit $status
