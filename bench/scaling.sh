#!/usr/bin/env bash
# Scaling table of `hexsmooth mesh` on the built-in default part: for each cell count and backend,
# each given binary in turn (so that "before" and "after" run side by side on the same machine
# state), hexes, time per phase with passes and nodes evaluated per pass, wall time, peak memory
# (/usr/bin/time -v) and the output checksum (equal checksums, equal bits).
#
#   bash bench/scaling.sh [-c "32 64 96 128"] [-b "reference opencl"] NAME=BINARY ...
#   bash bench/scaling.sh before=build-base/hexsmooth after=build/hexsmooth
#
# Prints one markdown row per run. Phase cells read "seconds (passes, evaluated per pass)";
# a binary that prints no evaluated column (before active sets) shows passes only; "-" where the
# phase did not run (release: only while hexes stay inverted). Environment variables pass
# through: HEXSMOOTH_THREADS=1, HEXSMOOTH_ACTIVE_SETS=0 (full passes) for a wrapper binary; a
# wrapper that adds --laplace-retry fills the guarded Laplacian column.
set -euo pipefail

cells="32 64 96 128"
backends="reference opencl"
while getopts "c:b:" opt; do
  case $opt in
    c) cells=$OPTARG ;;
    b) backends=$OPTARG ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || { echo "usage: $0 [-c CELLS] [-b BACKENDS] NAME=BINARY ..." >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# One phase cell from the phase table: seconds (passes, evaluated/pass).
phase() {
  grep -q "^$1 " "$2" || { printf -- "-"; return; }
  awk -v p="$1" '$1 == p {
    if ($2 == 0) { printf "0"; exit }
    if (NF >= 5) printf "%.2f (%d, %d/pass)", $4, $2, $5 / $2; else printf "%.2f (%d)", $4, $2
    exit }' "$2"
}

echo "| cells | backend | build | hexes | wall s | generate s | setup s | Laplacian | guarded Laplacian | smart Laplacian | optimize | release | peak MB | checksum |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for n in $cells; do
  for b in $backends; do
    for spec in "$@"; do
      name=${spec%%=*} bin=${spec#*=}
      out="$work/out.txt"
      /usr/bin/time -v -o "$work/time.txt" "$bin" mesh --cells "$n" --backend "$b" -q \
        -o "$work/part.vtu" --checksum > "$out" 2>&1 || true
      hexes=$(awk '/ hexes \(/ { print $1; exit }' "$out")
      wall=$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, t, ":"); s = 0;
             for (i = 1; i <= n; ++i) s = s * 60 + t[i]; printf "%.1f", s }' "$work/time.txt")
      peak=$(awk -F': ' '/Maximum resident set size/ { printf "%.0f", $2 / 1024 }' "$work/time.txt")
      gen=$(awk '$1 == "generate" { printf "%.2f", $2; exit }' "$out")
      setup=$(awk '$1 == "setup" { printf "%.2f", $4; exit }' "$out")
      sum=$(awk '/^checksum/ { print $2 }' "$out")
      echo "| $n | $b | $name | $hexes | $wall | $gen | $setup | $(phase laplace "$out") |" \
           "$(phase guarded-laplace "$out") | $(phase smart-laplace "$out") | $(phase optimize "$out") | $(phase release "$out") |" \
           "$peak | $sum |"
    done
  done
done
