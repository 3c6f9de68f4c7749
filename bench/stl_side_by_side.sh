#!/usr/bin/env bash
# hexsmooth and automesh 0.5.0 on STL surfaces, side by side (bench/README.md, "STL").
#   bash bench/stl_side_by_side.sh [CELLS...]      (default: 32)
# Environment: HEXSMOOTH (default build/hexsmooth), AUTOMESH (default /tmp/automesh/bin/automesh;
# install: pip install --no-deps --only-binary=:all: --platform manylinux_2_39_x86_64
# --python-version 3.11 --target /tmp/automesh automesh==0.5.0; no automesh: its columns are
# empty), STLS (the surfaces; default: the sphere and torus tessellated from examples/ at 64 cells,
# tests/data/stl/*.stl and ../shared/data/stl/gears.stl where it exists).
# Per surface and cell count, one line: hexsmooth's exit status, hexes, min/mean Js, inverted,
# seconds, meshed volume against the STL's, the grid placement kept, the nodes released and the
# largest distance of a surface or curve node that kept its entity from it (cells); automesh's (--uniform at hexsmooth's cell size) hexes,
# min/mean Js, inverted, seconds. Both tools' meshes are measured by `hexsmooth quality --json`.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
hs=${HEXSMOOTH:-$root/build/hexsmooth}
am=${AUTOMESH:-/tmp/automesh/bin/automesh}
cells=("$@")
[ ${#cells[@]} = 0 ] && cells=(32)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ -z "${STLS:-}" ]; then
  for e in sphere torus; do "$hs" tessellate "$root/examples/$e.json" -o "$work/$e.stl" --cells 64 >/dev/null; done
  STLS="$work/sphere.stl $work/torus.stl $(ls "$root"/tests/data/stl/*.stl)"
  [ -f "$root/../shared/data/stl/gears.stl" ] && STLS="$STLS $root/../shared/data/stl/gears.stl"
fi
seconds() { python3 -c "import time; print(time.time())"; }
quality() {  # MESH -> "min mean inverted hexes" or "- - - -"
  "$hs" quality "$1" --json 2>/dev/null | python3 -c "
import json, sys
try:
    d = json.load(sys.stdin); print('%.4f %.4f %d %d' % (d['min_js'], d['mean_js'], d['inverted'], d['hexes']))
except Exception:
    print('- - - -')"
}
printf '%-30s %5s | %4s %7s %7s %7s %5s %7s %8s %5s %5s %8s | %7s %7s %7s %5s %7s\n' surface cells \
  exit hexes min mean inv seconds vol_err place freed on_geom am_hexes am_min am_mean am_inv am_s
for f in $STLS; do
  name=$(basename "$f" .stl)
  for c in "${cells[@]}"; do
    t0=$(seconds)
    "$hs" mesh "$f" --cells "$c" --json -o "$work/hs.vtk" --metrics "$work/hs.csv" >"$work/hs.json" 2>"$work/hs.err"
    rc=$?
    t1=$(seconds)
    read -r hmin hmean hinv hhex <<<"$(quality "$work/hs.vtk")"
    stl_volume=$(python3 -c "
import struct, sys
b = open('$f', 'rb').read()
n = struct.unpack('<I', b[80:84])[0] if len(b) >= 84 else -1
if len(b) == 84 + 50 * n:
    tris = [struct.unpack('<9f', b[84 + 50 * i + 12:84 + 50 * i + 48]) for i in range(n)]
else:
    v = [tuple(map(float, l.split()[1:4])) for l in b.decode().splitlines() if l.strip().lower().startswith('vertex')]
    tris = [v[i] + v[i + 1] + v[i + 2] for i in range(0, len(v), 3)]
vol = 0.0
for t in tris:
    a, b_, c = t[0:3], t[3:6], t[6:9]
    vol += (a[0] * (b_[1] * c[2] - b_[2] * c[1]) + a[1] * (b_[2] * c[0] - b_[0] * c[2]) + a[2] * (b_[0] * c[1] - b_[1] * c[0])) / 6
print(abs(vol))")
    vol_err=$(python3 -c "
import csv, sys
try:
    rows = list(csv.DictReader(open('$work/hs.csv')))
    v = sum(float(r['volume']) for r in rows)
    print('%+.2f%%' % (100 * (v / float('$stl_volume') - 1)))
except Exception:
    print('-')")
    read -r h place freed on_geom <<<"$(python3 -c "
import json
d = json.load(open('$work/hs.json'))
print(d['cell_size'], d['grid_placement'], d['released_nodes'], '%.1e' % d['boundary_distance_cells'])" \
      2>/dev/null)"
    amr="- - - - -"
    if [ -x "$am" ] && [ -n "$h" ]; then
      t2=$(seconds)
      "$am" mesh hex -q -i "$f" -o "$work/am.exo" --uniform "$h" >/dev/null 2>&1
      t3=$(seconds)
      read -r amin amean ainv ahex <<<"$(quality "$work/am.exo")"
      amr="$ahex $amin $amean $ainv $(python3 -c "print('%.2f' % ($t3 - $t2))")"
      rm -f "$work/am.exo"
    fi
    printf '%-30s %5s | %4s %7s %7s %7s %5s %7s %8s %5s %5s %8s | %7s %7s %7s %5s %7s\n' "$name" \
      "$c" "$rc" "$hhex" "$hmin" "$hmean" "$hinv" "$(python3 -c "print('%.2f' % ($t1 - $t0))")" \
      "$vol_err" "${place:--}" "${freed:--}" "${on_geom:--}" $amr
    rm -f "$work/hs.vtk" "$work/hs.csv"
  done
done
