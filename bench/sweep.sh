#!/usr/bin/env bash
# Robustness sweep of the mesh generator on random parts (bench/README.md, "Random-part sweep").
#
#   bash bench/sweep.sh                                   seeds 1..300 x cells 12,20,32,48, 2 jobs
#   bash bench/sweep.sh --seeds 1-100 --cells 12,20 -j 2 --out /tmp/sweep
#   bash bench/sweep.sh --summary /tmp/sweep/results.jsonl    the summary of an earlier run
#
# Writes OUT/parts/part-S-0.json (bench/sweep/random_parts.py), OUT/results.jsonl (one JSON line
# per case) and OUT/summary.md, and prints the summary. Failing cases get their worst hexes
# classified by feature (bench/sweep/classify.py; --no-classify skips it). Meshes go to
# OUT/work and are deleted after each case (--keep keeps them). Runs under nice -n 15.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
seeds="1-300"
cells="12,20,32,48"
jobs=2
out="/tmp/hexsmooth-sweep"
exe="$root/build/hexsmooth"
backend="reference"
timeout=900
classify="--classify"
keep=""
summary=""

usage() { sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

while [[ $# -gt 0 ]]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --cells) cells="$2"; shift 2 ;;
    -j|--jobs) jobs="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --exe) exe="$2"; shift 2 ;;
    --backend) backend="$2"; shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    --no-classify) classify=""; shift ;;
    --keep) keep="--keep"; shift ;;
    --summary) summary="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "sweep.sh: unknown argument $1" >&2; usage >&2; exit 2 ;;
  esac
done

if [[ -n "$summary" ]]; then
  python3 "$here/sweep/sweep.py" summary "$summary"
  exit 0
fi
[[ -x "$exe" ]] || { echo "sweep.sh: no $exe (build first: cmake --build build)" >&2; exit 2; }

mkdir -p "$out/parts" "$out/work"
rm -f "$out"/parts/part-*.json
python3 "$here/sweep/random_parts.py" --seed "$seeds" --count 1 --out "$out/parts" >/dev/null
nice -n 15 python3 "$here/sweep/sweep.py" run --parts "$out/parts" --cells "$cells" -j "$jobs" \
  --results "$out/results.jsonl" --exe "$exe" --backend "$backend" --timeout "$timeout" \
  --work "$out/work" $classify $keep
python3 "$here/sweep/sweep.py" summary "$out/results.jsonl" | tee "$out/summary.md"
