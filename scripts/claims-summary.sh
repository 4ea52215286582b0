#!/usr/bin/env bash
# Pass counts of the paper's claims from per-seed claim files (`obs_track table --claims FILE`),
# as one Markdown table: a row per claim, a column per file.
# Usage: claims-summary.sh LABEL=CLAIMS_CSV ...
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 LABEL=CLAIMS_CSV ..." >&2; exit 2; }
labels=(); files=()
for spec in "$@"; do
  labels+=("${spec%%=*}"); files+=("${spec#*=}")
  [ -r "${spec#*=}" ] || { echo "$0: cannot read ${spec#*=}" >&2; exit 2; }
done
header="| claim |"; rule="|---|"
for l in "${labels[@]}"; do header+=" $l |"; rule+="---|"; done
echo "$header"; echo "$rule"
# The claim ids from the first file's header (seed or vehicle,seed first).
ids=$(head -1 "${files[0]}" | tr ',' '\n' | grep -vx 'seed\|vehicle')
for id in $ids; do
  row="| $id |"
  for f in "${files[@]}"; do
    row+=" $(awk -F, -v id="$id" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == id) c = i; next }
                                  c { n++; p += $c } END { if (!c) print "-"; else printf "%d/%d", p, n }' "$f") |"
  done
  echo "$row"
done
