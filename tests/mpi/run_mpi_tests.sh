#!/usr/bin/env bash
# Distributed smoothing gives the same bits on any rank count (ctest label mpi).
# Usage: run_mpi_tests.sh HEXSMOOTH_EXE DATA_DIR
set -u
exe=$1
data=$2/mesquite
examples=$(dirname "$0")/../../examples
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
check() {  # name, status (0 = ok)
  if [ "$2" = 0 ]; then passed=$((passed + 1)); echo "ok   $1"; else failed=$((failed + 1)); echo "FAIL $1"; fi
}
sum_of() { grep -o 'checksum [0-9a-f]*' "$1" | cut -d' ' -f2; }

# serial COMMAND...: the reference run, its output in $work/serial.vtk and its checksum line.
serial() { "$exe" "$@" -o "$work/serial.vtk" -q --checksum > "$work/serial.txt"; }

# same_as_serial NAME NP COMMAND...: the run under mpirun must print the same checksum and write the
# same file, byte for byte, as the last serial run.
same_as_serial() {
  local name=$1 np=$2
  shift 2
  timeout 300 mpirun --oversubscribe -np "$np" "$exe" "$@" -o "$work/mpi.vtk" -q --checksum > "$work/mpi.txt" 2>&1
  local rc=$? status=1
  [ $rc = 0 ] && [ -n "$(sum_of "$work/serial.txt")" ] && [ "$(sum_of "$work/serial.txt")" = "$(sum_of "$work/mpi.txt")" ] &&
    cmp -s "$work/serial.vtk" "$work/mpi.vtk" && status=0
  check "$name np=$np: checksum and merged file equal the serial run" $status
}

# Shared meshes, both methods, METIS decomposition, reference backend.
for mesh in pave2.e hex_5_tangled; do
  for method in guarded paper; do
    serial smooth "$data/$mesh.vtk" --backend reference --method "$method"
    for np in 1 2 3 4 6; do same_as_serial "$mesh $method" "$np" smooth "$data/$mesh.vtk" --method "$method"; done
  done
done

# Generated meshes with geometry-aware smoothing (curve and surface nodes sliding): each rank
# generates its grid block with a halo, the smoothing is distributed (default backend).
for geometry in sphere bracket rimmed-hole; do
  serial mesh "$examples/$geometry.json" --cells 16 --backend reference
  for np in 1 2 3 4 6; do same_as_serial "mesh $geometry" "$np" mesh "$examples/$geometry.json" --cells 16; done
done

# Larger grids, where each rank's generated region (its block and a halo) is a part of the grid.
serial mesh "$examples/rimmed-hole.json" --cells 40 --backend reference
same_as_serial "mesh rimmed-hole 40 cells 4x1x1" 4 mesh "$examples/rimmed-hole.json" --cells 40 --procs-i 4 --procs-j 1 --procs-k 1
same_as_serial "mesh rimmed-hole 40 cells 2x2x1 reference" 4 mesh "$examples/rimmed-hole.json" --cells 40 --procs-i 2 --procs-j 2 --procs-k 1 --backend reference
pct=$(grep -o "hexes ([0-9]*%)" "$work/mpi.txt" | grep -o "[0-9]*")
ok=1
[ -n "$pct" ] && [ "$pct" -lt 80 ] && ok=0
check "each rank generated only part of the mesh (the largest part: ${pct:-?}% of the hexes)" $ok
# The comparison can fail: with no halo, ranks disagree on their shared nodes.
HEXSMOOTH_GEN_HALO=0 timeout 120 mpirun --oversubscribe -np 4 "$exe" mesh "$examples/rimmed-hole.json" --cells 40 \
  --procs-i 4 --procs-j 1 --procs-k 1 -o "$work/nohalo.vtk" -q --checksum > "$work/nohalo.txt" 2>&1
rc=$?
ok=1
{ [ $rc != 0 ] || [ "$(sum_of "$work/nohalo.txt")" != "$(sum_of "$work/serial.txt")" ]; } && ok=0
check "without the generation halo the run does not match (exit $rc)" $ok
serial mesh "$examples/tube.json" --cells 32 --backend reference
same_as_serial "mesh tube 32 cells" 3 mesh "$examples/tube.json" --cells 32

# The mesh as generated (--no-smooth), distributed: the serial run's bits too.
serial mesh "$examples/sphere.json" --cells 16 --no-smooth
same_as_serial "mesh sphere --no-smooth" 3 mesh "$examples/sphere.json" --cells 16 --no-smooth

# The other decomposition for generated meshes, and explicit grid blocks.
serial mesh "$examples/rimmed-hole.json" --cells 16 --backend reference
for np in 1 2 3 4 6; do
  same_as_serial "mesh rimmed-hole --decomp metis" "$np" mesh "$examples/rimmed-hole.json" --cells 16 --decomp metis
done
# The reference backend on every rank, grid decomposition.
serial mesh "$examples/sphere.json" --cells 16 --backend reference
for np in 1 2 3 4 6; do
  same_as_serial "mesh sphere reference" "$np" mesh "$examples/sphere.json" --cells 16 --backend reference
done
serial mesh "$examples/rimmed-hole.json" --cells 16 --backend reference
same_as_serial "mesh rimmed-hole 4x1x1" 4 mesh "$examples/rimmed-hole.json" --cells 16 --procs-i 4 --procs-j 1 --procs-k 1
same_as_serial "mesh rimmed-hole 1x3x2" 6 mesh "$examples/rimmed-hole.json" --cells 16 --procs-i 1 --procs-j 3 --procs-k 2

# The OpenCL backend under mpirun (PoCL on every rank) against the serial reference run.
serial smooth "$data/pave2.e.vtk" --backend reference
for np in 1 2 3 4 6; do same_as_serial "pave2.e opencl" "$np" smooth "$data/pave2.e.vtk" --backend opencl; done

# Per-rank Exodus pieces with Nemesis maps: read back independently (netCDF4), then merged by
# `hexsmooth merge`, they give the serial run's file byte for byte.
per_rank_same() {  # NAME NP COMMAND...
  local name=$1 np=$2
  shift 2
  rm -f "$work"/pieces.exo*
  timeout 300 mpirun --oversubscribe -np "$np" "$exe" "$@" -o "$work/pieces.exo" -q --per-rank > "$work/mpi.txt" 2>&1
  local rc=$? status=1 count
  count=$(ls "$work"/pieces.exo."$np".* 2> /dev/null | wc -l)
  [ $rc = 0 ] && [ "$count" = "$np" ] &&
    /usr/bin/python3 "$(dirname "$0")/check_nemesis.py" "$work"/pieces.exo."$np".* > "$work/nem.txt" 2>&1 &&
    "$exe" merge "$work/pieces.exo" -o "$work/merged.exo" --checksum > "$work/merge.txt" &&
    [ "$(sum_of "$work/serial.txt")" = "$(sum_of "$work/merge.txt")" ] &&
    cmp -s "$work/serial.exo" "$work/merged.exo" && status=0
  check "$name np=$np --per-rank: $count pieces, Nemesis maps consistent, merged = serial" $status
}
"$exe" mesh "$examples/bracket.json" --cells 16 --backend reference -o "$work/serial.exo" -q --checksum > "$work/serial.txt"
for np in 2 3 4; do per_rank_same "mesh bracket" "$np" mesh "$examples/bracket.json" --cells 16; done
"$exe" smooth "$data/pave2.e.vtk" --backend reference -o "$work/serial.exo" -q --checksum > "$work/serial.txt"
per_rank_same "pave2.e" 3 smooth "$data/pave2.e.vtk"

# A missing piece: merge names it and exits 2.
rm -f "$work/pieces.exo.3.1"
"$exe" merge "$work/pieces.exo" -o "$work/bad-merge.exo" > "$work/merge.txt" 2>&1
rc=$?
ok=1
[ $rc = 2 ] && grep -q "pieces.exo.3.1: missing" "$work/merge.txt" && [ ! -e "$work/bad-merge.exo" ] && ok=0
check "merge with a missing piece exits 2 naming it (exit $rc)" $ok

# Many ranks on a small mesh: METIS gives some ranks hexes whose every node belongs to a lower
# rank (they own no node but still wait for their hexes' nodes).
serial smooth "$data/hex_5_tangled.vtk" --backend reference
same_as_serial "hex_5_tangled 11 ranks" 11 smooth "$data/hex_5_tangled.vtk" --backend reference

# A node in no hex cannot be placed on a rank: refused (exit 2) naming the file and the node.
# (hex_5_tangled.vtk: POINTS, CELLS, CELL_TYPES, then its one point array `fixed`, last.)
awk '/^POINTS/ {print "POINTS 217 float"; next} /^CELLS/ {print "0 0 0"} /^POINT_DATA/ {print "POINT_DATA 217"; next} {print} END {print "0"}' \
  "$data/hex_5_tangled.vtk" > "$work/lone.vtk"
timeout 60 mpirun --oversubscribe -np 2 "$exe" smooth "$work/lone.vtk" -o "$work/lone-out.vtk" -q > "$work/lone.txt" 2>&1
rc=$?
ok=1
[ $rc != 0 ] && grep -q "lone.vtk: node 217 is in no hex" "$work/lone.txt" && [ ! -e "$work/lone-out.vtk" ] && ok=0
check "a node in no hex under mpirun is refused naming it (exit $rc)" $ok

# One rank fails mid-run: every rank exits non-zero within seconds, with that rank's message.
start=$(date +%s)
HEXSMOOTH_FAIL_RANK=1 timeout 60 mpirun --oversubscribe -np 3 "$exe" smooth "$data/pave2.e.vtk" \
  -o "$work/fault.vtk" -q > "$work/fault.txt" 2>&1
rc=$?
elapsed=$(( $(date +%s) - start ))
ok=1
[ $rc != 0 ] && [ $rc != 124 ] && [ $elapsed -lt 30 ] && grep -q "rank 1: failed: injected failure" "$work/fault.txt" &&
  [ ! -e "$work/fault.vtk" ] && ok=0
check "a failing rank ends the run (exit $rc after ${elapsed}s, no output)" $ok

# Bad input: every rank sees it; the run fails naming the file.
timeout 60 mpirun --oversubscribe -np 2 "$exe" smooth /nonexistent.vtk -o "$work/x.vtk" -q > "$work/bad.txt" 2>&1
rc=$?
ok=1
[ $rc != 0 ] && grep -q "/nonexistent.vtk: cannot open file" "$work/bad.txt" && ok=0
check "bad input under mpirun exits non-zero naming the file" $ok

echo "$passed passed, $failed failed"
[ $failed = 0 ]
