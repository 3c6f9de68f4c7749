#!/usr/bin/env bash
# Distributed runs under mpirun, one scenario per ctest case (label mpi), so a failure names what
# failed. Most compare against the serial run: the same checksum and the same file, byte for byte.
# Usage: mpi_scenarios.sh --list            the scenario names, one per line (CMake reads them)
#        mpi_scenarios.sh EXE DATA_DIR NAME run one
set -u
ranks=(1 2 3 4 6)

list() {
  for mesh in pave2.e hex_5_tangled; do
    for method in guarded paper; do
      for np in "${ranks[@]}"; do echo "smooth-$mesh-$method-np$np"; done
    done
  done
  for geometry in sphere bracket rimmed-hole; do
    for np in "${ranks[@]}"; do echo "mesh-$geometry-16-np$np"; done
  done
  for np in "${ranks[@]}"; do
    echo "mesh-rimmed-hole-metis-np$np"
    echo "mesh-sphere-reference-np$np"
    echo "smooth-pave2.e-opencl-np$np"
  done
  for np in 2 3 4; do echo "mesh-bracket-retry-np$np"; done
  printf '%s\n' mesh-rimmed-hole-40-4x1x1 mesh-rimmed-hole-40-2x2x1-reference \
    no-halo-disagrees mesh-tube-32-np3 mesh-sphere-no-smooth-np3 mesh-rimmed-hole-16-4x1x1 \
    mesh-rimmed-hole-16-1x3x2 per-rank-bracket-np2 per-rank-bracket-np3 per-rank-bracket-np4 \
    per-rank-pave2.e-np3 merge-missing-piece hex_5_tangled-np11 node-in-no-hex failing-rank \
    bad-input smooth-three-blocks-np3 mesh-release-np3 mesh-stl-bunny-np2 mesh-stl-bunny-np4 \
    mesh-image-np2 mesh-image-np3 mesh-image-np4 mesh-image-tries-np3 mesh-image-best-try-np3 auto-global-count-np2 mesh-placements-np3 \
    per-rank-best-placement-np3 mesh-refined-np3
}

if [ "${1:-}" = --list ]; then
  list
  exit 0
fi
exe=$1
data=$2/mesquite
name=$3
examples=$(dirname "$0")/../../examples
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

sum_of() { grep -o 'checksum [0-9a-f]*' "$1" | cut -d' ' -f2; }
fail() {
  echo "FAIL $name: $*"
  for f in "$work"/*.txt; do [ -f "$f" ] && { echo "--- $(basename "$f")"; tail -5 "$f"; }; done
  exit 1
}
no_temporaries() {
  local left
  left=$(find "$work" -name '*.tmp-*' | head -3)
  [ -z "$left" ] || fail "temporary files left behind: $left"
}

# serial COMMAND...: the reference run, its output in $work/serial.vtk and its checksum line.
serial() { "$exe" "$@" -o "$work/serial.vtk" -q --checksum > "$work/serial.txt" || fail "serial run"; }

# same_as_serial NP COMMAND...: the run under mpirun prints the serial checksum and writes the
# serial file byte for byte.
same_as_serial() {
  local np=$1
  shift
  timeout 300 mpirun --oversubscribe -np "$np" "$exe" "$@" -o "$work/mpi.vtk" -q --checksum \
    > "$work/mpi.txt" 2>&1 || fail "mpirun exited $?"
  [ -n "$(sum_of "$work/serial.txt")" ] || fail "no serial checksum"
  [ "$(sum_of "$work/serial.txt")" = "$(sum_of "$work/mpi.txt")" ] ||
    fail "checksum $(sum_of "$work/mpi.txt") at np=$np, serial $(sum_of "$work/serial.txt")"
  cmp -s "$work/serial.vtk" "$work/mpi.vtk" || fail "merged file differs from the serial one"
  no_temporaries
}

# below_bar_same_as_serial NP COMMAND...: a mesh below the bar (exit 3) from the serial run
# (--backend reference) and the same, exit 3 too, from mpirun (--backend opencl): the serial
# checksum and file byte for byte.
below_bar_same_as_serial() {
  local np=$1 rc
  shift
  "$exe" "$@" --backend reference -o "$work/serial.vtk" -q --checksum > "$work/serial.txt" 2>&1
  rc=$?
  [ $rc = 3 ] || fail "serial exit $rc"
  timeout 300 mpirun --oversubscribe -np "$np" "$exe" "$@" --backend opencl -o "$work/mpi.vtk" -q \
    --checksum > "$work/mpi.txt" 2>&1
  rc=$?
  [ $rc = 3 ] || fail "mpirun exited $rc"
  [ "$(sum_of "$work/serial.txt")" = "$(sum_of "$work/mpi.txt")" ] ||
    fail "checksum $(sum_of "$work/mpi.txt"), serial $(sum_of "$work/serial.txt")"
  cmp -s "$work/serial.vtk" "$work/mpi.vtk" || fail "merged file differs from the serial one"
  no_temporaries
}

# Per-rank Exodus pieces with Nemesis maps: read back independently (netCDF4), then merged by
# `hexsmooth merge`, they give the serial run's file byte for byte.
per_rank_same() {  # NP COMMAND...
  local np=$1 count
  shift
  timeout 300 mpirun --oversubscribe -np "$np" "$exe" "$@" -o "$work/pieces.exo" -q --per-rank \
    > "$work/mpi.txt" 2>&1 || fail "mpirun exited $?"
  count=$(ls "$work"/pieces.exo."$np".* 2> /dev/null | wc -l)
  [ "$count" = "$np" ] || fail "$count pieces for $np ranks"
  /usr/bin/python3 "$(dirname "$0")/check_nemesis.py" "$work"/pieces.exo."$np".* > "$work/nem.txt" 2>&1 ||
    fail "Nemesis maps inconsistent"
  "$exe" merge "$work/pieces.exo" -o "$work/merged.exo" --checksum > "$work/merge.txt" || fail "merge"
  [ "$(sum_of "$work/serial.txt")" = "$(sum_of "$work/merge.txt")" ] || fail "merged checksum"
  cmp -s "$work/serial.exo" "$work/merged.exo" || fail "merged file differs from the serial one"
}

serial_exo() { "$exe" "$@" --backend reference -o "$work/serial.exo" -q --checksum > "$work/serial.txt" || fail "serial"; }

case $name in
  smooth-three-blocks-np3)  # element blocks, their sets, interfaces fixed or not: merged = serial
    for mesh in three-blocks-sets hex8-three-blocks; do
      for flag in "" --move-interfaces; do
        serial_exo smooth "${data%/mesquite}/$mesh.exo" $flag
        timeout 300 mpirun --oversubscribe -np 3 "$exe" smooth "${data%/mesquite}/$mesh.exo" $flag \
          --backend reference -o "$work/mpi.exo" -q --checksum > "$work/mpi.txt" 2>&1 ||
          fail "$mesh $flag: mpirun exited $?"
        [ -n "$(sum_of "$work/serial.txt")" ] &&
          [ "$(sum_of "$work/serial.txt")" = "$(sum_of "$work/mpi.txt")" ] ||
          fail "$mesh $flag: checksum $(sum_of "$work/mpi.txt"), serial $(sum_of "$work/serial.txt")"
        cmp -s "$work/serial.exo" "$work/mpi.exo" || fail "$mesh $flag: merged file differs"
        per_rank_same 3 smooth "${data%/mesquite}/$mesh.exo" $flag --backend reference
      done
    done
    no_temporaries ;;
  smooth-*-np*)
    rest=${name#smooth-}
    np=${rest##*-np}
    rest=${rest%-np*}
    variant=${rest##*-}
    mesh=${rest%-*}
    if [ "$variant" = opencl ]; then
      serial smooth "$data/$mesh.vtk" --backend reference
      same_as_serial "$np" smooth "$data/$mesh.vtk" --backend opencl
    else  # a method, METIS decomposition, the default backend (auto)
      serial smooth "$data/$mesh.vtk" --backend reference --method "$variant"
      same_as_serial "$np" smooth "$data/$mesh.vtk" --method "$variant"
    fi ;;
  mesh-*-16-np*)  # generated per rank with a halo, geometry-aware smoothing distributed
    geometry=${name#mesh-}
    geometry=${geometry%-16-np*}
    serial mesh "$examples/$geometry.json" --cells 16 --backend reference
    same_as_serial "${name##*-np}" mesh "$examples/$geometry.json" --cells 16 --backend opencl ;;
  mesh-bracket-retry-np*)  # guarded Laplacian passes (--laplace-retry), on the device too
    serial mesh "$examples/bracket.json" --cells 16 --backend reference --laplace-retry
    same_as_serial "${name##*-np}" mesh "$examples/bracket.json" --cells 16 --backend opencl \
      --laplace-retry ;;
  mesh-rimmed-hole-metis-np*)
    serial mesh "$examples/rimmed-hole.json" --cells 16 --backend reference
    same_as_serial "${name##*-np}" mesh "$examples/rimmed-hole.json" --cells 16 --decomp metis ;;
  mesh-sphere-reference-np*)
    serial mesh "$examples/sphere.json" --cells 16 --backend reference
    same_as_serial "${name##*-np}" mesh "$examples/sphere.json" --cells 16 --backend reference ;;
  mesh-rimmed-hole-40-4x1x1)  # each rank generates only its block and a halo
    serial mesh "$examples/rimmed-hole.json" --cells 40 --backend reference
    same_as_serial 4 mesh "$examples/rimmed-hole.json" --cells 40 --procs-i 4 --procs-j 1 --procs-k 1 \
      --backend opencl
    pct=$(grep -o "hexes ([0-9]*%)" "$work/mpi.txt" | grep -o "[0-9]*")
    [ -n "$pct" ] && [ "$pct" -lt 80 ] || fail "the largest rank generated ${pct:-?}% of the hexes" ;;
  mesh-rimmed-hole-40-2x2x1-reference)
    serial mesh "$examples/rimmed-hole.json" --cells 40 --backend reference
    same_as_serial 4 mesh "$examples/rimmed-hole.json" --cells 40 --procs-i 2 --procs-j 2 --procs-k 1 \
      --backend reference ;;
  no-halo-disagrees)  # the comparison can fail: with no halo, ranks disagree on shared nodes
    serial mesh "$examples/rimmed-hole.json" --cells 40 --backend reference
    HEXSMOOTH_GEN_HALO=0 timeout 120 mpirun --oversubscribe -np 4 "$exe" mesh \
      "$examples/rimmed-hole.json" --cells 40 --procs-i 4 --procs-j 1 --procs-k 1 \
      -o "$work/nohalo.vtk" -q --checksum > "$work/nohalo.txt" 2>&1
    rc=$?
    [ $rc != 0 ] || [ "$(sum_of "$work/nohalo.txt")" != "$(sum_of "$work/serial.txt")" ] ||
      fail "without the halo the run matched the serial one" ;;
  mesh-tube-32-np3)
    serial mesh "$examples/tube.json" --cells 32 --backend reference
    same_as_serial 3 mesh "$examples/tube.json" --cells 32 ;;
  mesh-sphere-no-smooth-np3)
    serial mesh "$examples/sphere.json" --cells 16 --no-smooth
    same_as_serial 3 mesh "$examples/sphere.json" --cells 16 --no-smooth ;;
  mesh-rimmed-hole-16-4x1x1)
    serial mesh "$examples/rimmed-hole.json" --cells 16 --backend reference
    same_as_serial 4 mesh "$examples/rimmed-hole.json" --cells 16 --procs-i 4 --procs-j 1 --procs-k 1 ;;
  mesh-rimmed-hole-16-1x3x2)
    serial mesh "$examples/rimmed-hole.json" --cells 16 --backend reference
    same_as_serial 6 mesh "$examples/rimmed-hole.json" --cells 16 --procs-i 1 --procs-j 3 --procs-k 2 ;;
  per-rank-bracket-np*)
    serial_exo mesh "$examples/bracket.json" --cells 16
    per_rank_same "${name##*-np}" mesh "$examples/bracket.json" --cells 16 ;;
  per-rank-pave2.e-np3)
    serial_exo smooth "$data/pave2.e.vtk"
    per_rank_same 3 smooth "$data/pave2.e.vtk" ;;
  merge-missing-piece)  # merge names the missing piece and exits 2
    serial_exo smooth "$data/pave2.e.vtk"
    per_rank_same 3 smooth "$data/pave2.e.vtk"
    rm -f "$work/pieces.exo.3.1"
    "$exe" merge "$work/pieces.exo" -o "$work/bad-merge.exo" > "$work/merge.txt" 2>&1
    rc=$?
    [ $rc = 2 ] && grep -q "pieces.exo.3.1: missing" "$work/merge.txt" && [ ! -e "$work/bad-merge.exo" ] ||
      fail "merge exited $rc" ;;
  hex_5_tangled-np11)  # METIS gives some ranks hexes but no node of their own
    serial smooth "$data/hex_5_tangled.vtk" --backend reference
    same_as_serial 11 smooth "$data/hex_5_tangled.vtk" --backend reference ;;
  node-in-no-hex)  # refused (exit 2) naming the file and the node
    awk '/^POINTS/ {print "POINTS 217 float"; next} /^CELLS/ {print "0 0 0"} /^POINT_DATA/ {print "POINT_DATA 217"; next} {print} END {print "0"}' \
      "$data/hex_5_tangled.vtk" > "$work/lone.vtk"
    timeout 60 mpirun --oversubscribe -np 2 "$exe" smooth "$work/lone.vtk" -o "$work/lone-out.vtk" -q \
      > "$work/lone.txt" 2>&1
    rc=$?
    [ $rc != 0 ] && grep -q "lone.vtk: node 217 is in no hex" "$work/lone.txt" && [ ! -e "$work/lone-out.vtk" ] ||
      fail "exit $rc" ;;
  failing-rank)  # every rank exits non-zero within seconds, with that rank's message, no output
    start=$(date +%s)
    HEXSMOOTH_FAIL_RANK=1 timeout 60 mpirun --oversubscribe -np 3 "$exe" smooth "$data/pave2.e.vtk" \
      -o "$work/fault.vtk" -q > "$work/fault.txt" 2>&1
    rc=$?
    elapsed=$(( $(date +%s) - start ))
    [ $rc != 0 ] && [ $rc != 124 ] && [ $elapsed -lt 30 ] &&
      grep -q "rank 1: failed: injected failure" "$work/fault.txt" && [ ! -e "$work/fault.vtk" ] ||
      fail "exit $rc after ${elapsed}s"
    no_temporaries ;;
  bad-input)
    timeout 60 mpirun --oversubscribe -np 2 "$exe" smooth /nonexistent.vtk -o "$work/x.vtk" -q \
      > "$work/bad.txt" 2>&1
    rc=$?
    [ $rc != 0 ] && grep -q "/nonexistent.vtk: cannot open file" "$work/bad.txt" || fail "exit $rc" ;;
  mesh-image-tries-np3)  # the image as read misses the bar; rank 0's relabelled voxels, on all
    image=$(dirname "$0")/../data/images/ball_rod_30.npy
    serial mesh "$image" --cells 12 --min-quality 0.5 --backend reference
    grep -Eq "image try [2-8] of 8: [1-9][0-9]* voxels" "$work/serial.txt" || fail "not met on a later try"
    same_as_serial 3 mesh "$image" --cells 12 --min-quality 0.5 --backend opencl ;;
  mesh-image-best-try-np3)  # no try meets a bar of 0.6: the best is made again, alike everywhere
    below_bar_same_as_serial 3 mesh "$(dirname "$0")/../data/images/ball_rod_30.npy" --cells 12 \
      --min-quality 0.6
    grep -q "none met the bar; this one came closest" "$work/serial.txt" || fail "a try met it" ;;
  mesh-image-np*)  # a labelled image (three blocks, interfaces on the device), generated per rank
    image=$(dirname "$0")/../data/images/ball_rod_30.npy
    serial mesh "$image" --cells 20 --backend reference
    same_as_serial "${name##*-np}" mesh "$image" --cells 20 --backend opencl ;;
  mesh-stl-bunny-np*)  # an STL part (triangle geometry on the device), generated per rank
    bunny=$(dirname "$0")/../data/stl/bunny_3K.stl
    serial mesh "$bunny" --cells 20 --backend reference
    same_as_serial "${name##*-np}" mesh "$bunny" --cells 20 --backend opencl ;;
  mesh-release-np3)  # constraint release (exit 3: below the bar) decided on owners' flags
    below_bar_same_as_serial 3 mesh "$(dirname "$0")/../data/parts/cone-plate.json" --cells 24 \
      --grid-tries 1 --refine-tries 0
    grep -q "released_constraint" "$work/serial.vtk" || fail "nothing released" ;;
  mesh-placements-np3)  # the centred grid misses the bar, the second placement meets it
    part=$(dirname "$0")/../sweep/parts/part-2-0.json
    serial mesh "$part" --cells 12 --backend reference
    grep -q "grid placement 2 of 8" "$work/serial.txt" || fail "not the second placement"
    same_as_serial 3 mesh "$part" --cells 12 --backend opencl ;;
  mesh-refined-np3)  # the centred grid of the cell asked misses the bar, that of a 1.25x finer
    # grid meets it (one placement per grid: two meshes, not the nine of the default)
    part=$(dirname "$0")/../data/parts/thin-tee.json
    serial mesh "$part" --cells 12 --grid-tries 1 --backend reference
    grep -q "grid refined 1.25x" "$work/serial.txt" || fail "not the finer grid"
    same_as_serial 3 mesh "$part" --cells 12 --grid-tries 1 --backend opencl ;;
  per-rank-best-placement-np3)  # no placement meets a bar of 0.7: the best (7 of 8) made again
    bar=(--cells 8 --min-quality 0.7 --refine-tries 0)
    "$exe" mesh "$examples/sphere.json" "${bar[@]}" -o "$work/serial.exo" -q --checksum \
      > "$work/serial.txt" 2>&1
    rc=$?
    [ $rc = 3 ] && grep -q "grid placement 7 of 8: .* (none met the bar" "$work/serial.txt" ||
      fail "serial exit $rc"
    timeout 300 mpirun --oversubscribe -np 3 "$exe" mesh "$examples/sphere.json" "${bar[@]}" \
      -o "$work/pieces.exo" -q --per-rank > "$work/mpi.txt" 2>&1
    rc=$?
    [ $rc = 3 ] || fail "mpirun exited $rc"
    "$exe" merge "$work/pieces.exo" -o "$work/merged.exo" --checksum > "$work/merge.txt" ||
      fail "merge"
    [ "$(sum_of "$work/serial.txt")" = "$(sum_of "$work/merge.txt")" ] || fail "merged checksum"
    cmp -s "$work/serial.exo" "$work/merged.exo" || fail "merged file differs from the serial one"
    no_temporaries ;;
  auto-global-count-np2)  # --backend auto decides from the whole mesh's hexes, not a rank's part
    "$exe" mesh --cells 48 --no-smooth -q -o "$work/big.vtk" > "$work/gen.txt" || fail "generation"
    grep -q "^27392 hexes" "$work/gen.txt" || fail "not the 27392-hex mesh"
    quick=(--method paper --laplace-iters 1 --opt-iters 1)
    serial smooth "$work/big.vtk" "${quick[@]}" --backend reference
    same_as_serial 2 smooth "$work/big.vtk" "${quick[@]}"
    # Each rank holds about 13,700 hexes, under the threshold; the whole mesh is over it.
    grep -q "(auto: no OpenCL GPU with fp64)\|(auto: 27392 hexes on a GPU)" "$work/mpi.txt" ||
      fail "auto did not decide from the 27392 hexes of the whole mesh" ;;
  *) fail "unknown scenario" ;;
esac
echo "ok $name"
