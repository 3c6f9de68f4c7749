#!/usr/bin/env bash
# Resolution ladder (issue 12): every example (or the parts given) at every resolution from FROM to
# TO cells in steps of STEP, one JSON line per case from `hexsmooth mesh --json`, then the cases
# that miss the bar (an inverted hex or min Js < 0.2).
#
#   bash bench/ladder.sh                          examples/*.json, 12..160 step 4
#   FROM=12 TO=64 bash bench/ladder.sh            a shorter ladder
#   EXE=build/hexsmooth bash bench/ladder.sh examples/torus.json tests/data/stl/bunny_3K.stl
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${EXE:-build/hexsmooth}
from=${FROM:-12} to=${TO:-160} step=${STEP:-4}
parts=("$@")
[ ${#parts[@]} -eq 0 ] && parts=(examples/*.json)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
results=${RESULTS:-ladder.jsonl}
: > "$results"
for part in "${parts[@]}"; do
  for ((c = from; c <= to; c += step)); do
    set +e
    line=$(nice -n 10 "$exe" mesh "$part" --cells "$c" --backend reference --json -o "$out/m.vtk" 2>/dev/null |
      grep '^{')
    rc=$?
    set -e
    [ -n "$line" ] || line="{\"geometry\": \"$part\", \"error\": $rc}"
    echo "{\"part\": \"$part\", \"cells\": $c, \"mesh\": $line}" >> "$results"
    echo "$(basename "$part") $c: $(echo "$line" | grep -o '"min_js": [-0-9.e]*\|"inverted": [0-9]*' | tr '\n' ' ')"
  done
done
echo "missing the bar:"
grep -v '"passed": true' "$results" || echo "  none"
