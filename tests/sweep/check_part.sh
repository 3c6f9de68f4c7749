#!/usr/bin/env bash
# One case of the random-part sweep as a test (label sweep): meshes PART at each resolution given
# and requires exit 0, no inverted hex and min scaled Jacobian >= 0.2.
#
#   bash tests/sweep/check_part.sh HEXSMOOTH PART.json CELLS...
#
# The parts in tests/sweep/parts/ are copies of bench/sweep/random_parts.py output (seed in the
# name), kept here so that changes to the generator do not change the test.
set -euo pipefail

exe="$1"
part="$2"
shift 2
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
status=0
for cells in "$@"; do
  out="$work/mesh-$cells.vtk"
  rc=0
  "$exe" mesh "$part" --cells "$cells" --backend reference -q -o "$out" >"$work/log" 2>&1 || rc=$?
  if [[ $rc -ne 0 ]]; then
    echo "FAIL $(basename "$part") at $cells cells: exit $rc"
    tail -3 "$work/log"
    status=1
    continue
  fi
  "$exe" quality "$out" --json --threshold 0.2 >"$work/q.json"
  python3 - "$work/q.json" "$(basename "$part")" "$cells" <<'PY' || status=1
import json, sys
q = json.load(open(sys.argv[1]))
ok = q["inverted"] == 0 and q["min_js"] >= 0.2
print("%s %s at %s cells: %d hexes, min Js %.4f, %d inverted, %d below 0.2" % (
    "ok  " if ok else "FAIL", sys.argv[2], sys.argv[3], q["hexes"], q["min_js"], q["inverted"],
    q["below_threshold"]))
sys.exit(0 if ok else 1)
PY
done
exit $status
