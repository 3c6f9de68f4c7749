#!/usr/bin/env bash
# The output checksums (scripts/checksums.sh, QUICK=1: up to 32 cells) must equal those recorded
# in baseline.txt on commit 3ae6436: refactors and hardening keep every bit. A change that moves
# bits on purpose re-records its cases and says why in its commit (bracket-16: stacked surface
# nodes spread, min Js 0.504 -> 0.527).
set -uo pipefail
exe=$1
here=$(dirname "$0")
now=$(QUICK=1 bash "$here/../../scripts/checksums.sh" "$exe")
bad=0
while read -r name sum; do
  want=$(grep "^$name " "$here/baseline.txt" | cut -d' ' -f2)
  if [ "$sum" != "$want" ]; then
    echo "DIFFERS $name: $sum, baseline ${want:-missing}"
    bad=$((bad + 1))
  fi
done <<< "$now"
count=$(grep -c . <<< "$now")
echo "$count checksums compared, $bad differ"
[ $bad = 0 ] && [ "$count" -ge 40 ]
