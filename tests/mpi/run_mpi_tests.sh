#!/usr/bin/env bash
# Distributed smoothing gives the same bits on any rank count (ctest label mpi).
# Usage: run_mpi_tests.sh HEXSMOOTH_EXE DATA_DIR
set -u
exe=$1
data=$2/mesquite
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
check() {  # name, condition result
  if [ "$2" = 0 ]; then passed=$((passed + 1)); echo "ok   $1"; else failed=$((failed + 1)); echo "FAIL $1"; fi
}
sum_of() { grep -o 'checksum [0-9a-f]*' "$1" | cut -d' ' -f2; }

for mesh in pave2.e hex_5_tangled; do
  for method in guarded paper; do
    "$exe" smooth "$data/$mesh.vtk" -o "$work/serial.vtk" -q --checksum --backend reference --method "$method" > "$work/serial.txt"
    for np in 1 2 3 4 6; do
      timeout 120 mpirun --oversubscribe -np "$np" "$exe" smooth "$data/$mesh.vtk" -o "$work/mpi.vtk" -q \
        --checksum --method "$method" > "$work/mpi.txt" 2>&1
      rc=$?
      same=1
      [ $rc = 0 ] && [ -n "$(sum_of "$work/serial.txt")" ] && [ "$(sum_of "$work/serial.txt")" = "$(sum_of "$work/mpi.txt")" ] &&
        cmp -s "$work/serial.vtk" "$work/mpi.vtk" && same=0
      check "$mesh $method np=$np: checksum and merged file equal the serial run" $same
    done
  done
done

# Generated meshes with geometry-aware smoothing (curve and surface nodes sliding): mesh under
# mpirun (every rank generates, the smoothing is distributed) against the serial mesh command.
examples=$(dirname "$0")/../../examples
for geometry in sphere bracket rimmed-hole; do
  "$exe" mesh "$examples/$geometry.json" --cells 16 -q --checksum --backend reference -o "$work/serial.vtk" > "$work/serial.txt"
  for np in 1 2 3 4 6; do
    timeout 120 mpirun --oversubscribe -np "$np" "$exe" mesh "$examples/$geometry.json" --cells 16 -q --checksum \
      -o "$work/mpi.vtk" > "$work/mpi.txt" 2>&1
    rc=$?
    same=1
    [ $rc = 0 ] && [ -n "$(sum_of "$work/serial.txt")" ] && [ "$(sum_of "$work/serial.txt")" = "$(sum_of "$work/mpi.txt")" ] &&
      cmp -s "$work/serial.vtk" "$work/mpi.vtk" && same=0
    check "mesh $geometry np=$np: checksum and merged file equal the serial run" $same
  done
done

# The other decomposition for generated meshes, and explicit grid blocks.
"$exe" mesh "$examples/rimmed-hole.json" --cells 16 -q --checksum --backend reference -o "$work/serial.vtk" > "$work/serial.txt"
for args in "-np 2 --decomp metis" "-np 3 --decomp metis" "-np 4 --procs-i 4 --procs-j 1 --procs-k 1" "-np 6 --procs-i 1 --procs-j 3 --procs-k 2"; do
  np=$(echo "$args" | cut -d' ' -f2)
  rest=$(echo "$args" | cut -d' ' -f3-)
  # shellcheck disable=SC2086
  timeout 120 mpirun --oversubscribe -np "$np" "$exe" mesh "$examples/rimmed-hole.json" --cells 16 -q --checksum \
    -o "$work/mpi.vtk" $rest > "$work/mpi.txt" 2>&1
  rc=$?
  same=1
  [ $rc = 0 ] && [ "$(sum_of "$work/serial.txt")" = "$(sum_of "$work/mpi.txt")" ] && cmp -s "$work/serial.vtk" "$work/mpi.vtk" && same=0
  check "mesh rimmed-hole $args: equal to the serial run" $same
done

# The OpenCL backend under mpirun (PoCL on every rank): the same bits again.
"$exe" smooth "$data/pave2.e.vtk" -o "$work/serial.vtk" -q --checksum --backend reference > "$work/serial.txt"
for np in 1 2 3; do
  timeout 300 mpirun --oversubscribe -np "$np" "$exe" smooth "$data/pave2.e.vtk" -o "$work/mpi.vtk" -q \
    --checksum --backend opencl > "$work/mpi.txt" 2>&1
  rc=$?
  same=1
  [ $rc = 0 ] && grep -q "backend opencl" "$work/mpi.txt" && [ "$(sum_of "$work/serial.txt")" = "$(sum_of "$work/mpi.txt")" ] &&
    cmp -s "$work/serial.vtk" "$work/mpi.vtk" && same=0
  check "pave2.e opencl np=$np: equal to the serial reference run" $same
done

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

# Bad input: every rank sees it; exit 2-class failure with the file named.
timeout 60 mpirun --oversubscribe -np 2 "$exe" smooth /nonexistent.vtk -o "$work/x.vtk" -q > "$work/bad.txt" 2>&1
rc=$?
ok=1
[ $rc != 0 ] && grep -q "/nonexistent.vtk: cannot open file" "$work/bad.txt" && ok=0
check "bad input under mpirun exits non-zero naming the file" $ok

echo "$passed passed, $failed failed"
[ $failed = 0 ]
