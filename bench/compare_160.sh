#!/usr/bin/env bash
# The built-in default part at --cells N (160) end to end, four runs one after another on the
# same machine state: this build with --backend reference and HEXSMOOTH_THREADS=2, this build's
# default backend (auto), an older build's default backend (commit 3ae6436, whose auto meant
# opencl wherever a device had fp64, PoCL included), and this build with --backend opencl (what
# auto declined on a machine without a GPU). One markdown row per run: wall seconds,
# hexes, min Js and inverted after smoothing, peak RSS (/usr/bin/time -v), the backend, the
# checksum (equal checksums, equal bits) and the load average just before. A run past the limit
# (-t, 300 s) is stopped and its row says so.
#
#   git worktree add /tmp/base3ae 3ae6436
#   cmake -S /tmp/base3ae -B /tmp/base3ae/build -DCMAKE_BUILD_TYPE=Release
#   cmake --build /tmp/base3ae/build -j2 --target hexsmooth
#   bash bench/compare_160.sh [-c 160] [-t 300] build/hexsmooth /tmp/base3ae/build/hexsmooth
set -uo pipefail

cells=160
limit=300
while getopts "c:t:" opt; do
  case $opt in
    c) cells=$OPTARG ;;
    t) limit=$OPTARG ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# = 2 ] || { echo "usage: $0 [-c CELLS] [-t SECONDS] NEW_BINARY BASE_BINARY" >&2; exit 2; }
new=$1 base=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# row NAME BACKEND_WORDS ENV... -- BINARY MESH_ARGS...: one run and its row.
row() {
  local name=$1 words=$2
  shift 2
  local envs=()
  while [ "$1" != -- ]; do envs+=("$1"); shift; done
  shift
  local load rc
  load=$(uptime | sed 's/.*load average: //')
  local bin=$1
  shift
  env "${envs[@]}" /usr/bin/time -v -o "$work/time.txt" timeout "$limit" "$bin" mesh \
    --cells "$cells" -q -o "$work/part.vtu" --checksum "$@" > "$work/out.txt" 2>&1
  rc=$?
  local wall peak
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, t, ":"); s = 0;
         for (i = 1; i <= n; ++i) s = s * 60 + t[i]; printf "%.1f", s }' "$work/time.txt")
  peak=$(awk -F': ' '/Maximum resident set size/ { printf "%.0f", $2 / 1024 }' "$work/time.txt")
  if [ $rc = 124 ]; then
    echo "| $name | $words | skipped: stopped after $limit s | | | | $peak | | $load |"
    return
  fi
  local hexes minjs inverted backend sum
  hexes=$(awk '/ hexes \(/ { print $1; exit }' "$work/out.txt")
  minjs=$(awk '/^min scaled Jacobian/ { print $NF; exit }' "$work/out.txt")
  inverted=$(awk '/^inverted \(<= 0\)/ { print $NF; exit }' "$work/out.txt")
  backend=$(sed -n 's/^smoothing: backend \(.*\), [0-9]* colours$/\1/p' "$work/out.txt")
  sum=$(awk '/^checksum/ { print $2 }' "$work/out.txt")
  echo "| $name | ${backend:-$words} | $wall | $hexes | $minjs | $inverted | $peak | $sum (exit $rc) | $load |"
}

echo "| build | backend | wall s | hexes | min Js | inverted | peak MB | checksum | load before |"
echo "|---|---|---|---|---|---|---|---|---|"
row "this build, --backend reference, HEXSMOOTH_THREADS=2" "reference" HEXSMOOTH_THREADS=2 -- \
  "$new" --backend reference
row "this build, default" "auto" -- "$new"
row "3ae6436, default" "auto (opencl on PoCL)" -- "$base"
row "this build, --backend opencl" "opencl" -- "$new" --backend opencl  # what auto declined here
echo
echo "load average after the last run: $(uptime | sed 's/.*load average: //')"
