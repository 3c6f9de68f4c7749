#!/usr/bin/env bash
# The measurements behind --backend auto's rule (host/backend/backend_select.cpp,
# faster_backend): `hexsmooth mesh --cells N` on the built-in default part with each backend in
# turn, one markdown row per run: hexes, wall seconds, the smoothing seconds (setup to the last
# phase), the setup phase (OpenCL: context and kernel build), and the passes run.
#
#   bash bench/backend_rule.sh [-c "8 12 16 24 32 48 64"] [-b "reference opencl"] [BINARY]
#
# HEXSMOOTH_THREADS passes through (the reference backend's worker pool).
set -euo pipefail

cells="8 12 16 24 32 48 64"
backends="reference opencl"
while getopts "c:b:" opt; do
  case $opt in
    c) cells=$OPTARG ;;
    b) backends=$OPTARG ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
bin=${1:-build/hexsmooth}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "| cells | backend | hexes | wall s | smoothing s | setup s | passes |"
echo "|---|---|---|---|---|---|---|"
for n in $cells; do
  for b in $backends; do
    /usr/bin/time -f "%e" -o "$work/time.txt" "$bin" mesh --cells "$n" --backend "$b" -q \
      -o "$work/part.vtu" > "$work/out.txt" 2>&1 || true
    hexes=$(awk '/ hexes \(/ { print $1; exit }' "$work/out.txt")
    # Phase rows with a passes column: setup, laplace, smart-laplace, optimize, untangle, release.
    read -r smooth setup passes < <(awk '
      $1 == "setup" { setup = $4 }
      NF >= 4 && $2 ~ /^[0-9]+$/ && $3 ~ /^[0-9]+$/ { s += $4; p += $2 }
      END { printf "%.3f %.3f %d\n", s, setup, p }' "$work/out.txt")
    echo "| $n | $b | $hexes | $(cat "$work/time.txt") | $smooth | $setup | $passes |"
  done
done
