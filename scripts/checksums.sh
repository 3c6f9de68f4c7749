#!/usr/bin/env bash
# The output checksums of every example at 16, 32 and 64 cells (both backends), every real mesh
# with both methods and both backends, and mpirun -np 1..4, one line each: "CASE CHECKSUM".
# A refactor must leave them unchanged: compare with tests/checksums/baseline.txt, recorded on
# commit 3ae6436 (before the architecture work):
#   bash scripts/checksums.sh build/hexsmooth > now.txt && diff tests/checksums/baseline.txt now.txt
# QUICK=1 leaves out the 64-cell cases (what ctest runs).
set -uo pipefail
exe=${1:-build/hexsmooth}
root=$(cd "$(dirname "$0")/.." && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sum() {  # CASE COMMAND...
  local name=$1
  shift
  local s
  s=$("$@" -q --checksum -o "$work/out.vtk" 2>&1 | grep -o 'checksum [0-9a-f]*' | cut -d' ' -f2)
  echo "$name ${s:-FAILED}"
}
cells=(16 32 64)
[ "${QUICK:-0}" = 1 ] && cells=(16 32)
for g in "$root"/examples/*.json; do
  n=$(basename "$g" .json)
  for c in "${cells[@]}"; do
    for b in reference opencl; do sum "mesh-$n-$c-$b" "$exe" mesh "$g" --cells "$c" --backend "$b"; done
  done
done
for m in "$root"/tests/data/mesquite/*.vtk; do
  n=$(basename "$m" .vtk)
  for method in guarded paper; do
    for b in reference opencl; do
      sum "smooth-$n-$method-$b" "$exe" smooth "$m" --method "$method" --backend "$b"
    done
  done
done
if command -v mpirun > /dev/null; then
  for np in 1 2 3 4; do
    sum "mpirun-np$np-mesh-bracket-16" mpirun --oversubscribe -np "$np" "$exe" mesh \
      "$root/examples/bracket.json" --cells 16
    sum "mpirun-np$np-smooth-pave2.e" mpirun --oversubscribe -np "$np" "$exe" smooth \
      "$root/tests/data/mesquite/pave2.e.vtk"
  done
fi
