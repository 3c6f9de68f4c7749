#!/usr/bin/env bash
# Fuzz campaign over every reader (libFuzzer, clang-14, ASan + UBSan): builds build-fuzz/, runs
# each target for RUNS executions (default 1,000,000) seeded from the real files and the malformed
# inputs, and prints one line per target: executions, coverage, findings. A finding (crash,
# sanitizer report, an exception other than InputError, a hang over 10 s, an allocation over the
# limit) is written to tests/fuzz/corpus/TARGET/, which ctest replays from then on.
#
#   bash bench/fuzz.sh                 # all targets, 1M runs each
#   RUNS=200000 bash bench/fuzz.sh vtk # one target, fewer runs
#   NO_BUILD=1 bash bench/fuzz.sh spec # build-fuzz/ as it is (two campaigns side by side)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${RUNS:-1000000}
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(vtk vtu exodus spec stl npy)

if ! command -v clang++-14 >/dev/null || [ ! -e /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a ]; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends clang-14 libclang-rt-14-dev >/dev/null
fi
[ "${NO_BUILD:-0}" = 1 ] || CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHEXSMOOTH_FUZZ=ON -DHEXSMOOTH_BUILD_BENCH=OFF >/dev/null
[ "${NO_BUILD:-0}" = 1 ] || cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}" >/dev/null

declare -A seeds=(
  [vtk]="tests/data/mesquite tests/malformed/vtk"
  [vtu]="tests/data/meshio tests/malformed/vtu"
  [exodus]="tests/fuzz/seeds/exodus tests/malformed/exodus"
  [spec]="examples tests/malformed/spec"
  [stl]="tests/data/stl tests/malformed/stl"
  [npy]="tests/data/images tests/malformed/npy"
)
export ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${targets[@]}"; do
  work=build-fuzz/campaign/$t
  rm -rf "$work" && mkdir -p "$work/corpus" "$work/findings"
  # shellcheck disable=SC2086
  for s in ${seeds[$t]}; do find "$s" -maxdepth 1 -type f -exec cp {} "$work/corpus/" \; ; done
  start=$(date +%s)
  set +e
  build-fuzz/tests/fuzz/fuzz_$t "$work/corpus" -runs="$runs" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=1024 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$work/findings/" >"$work/log" 2>&1
  rc=$?
  set -e
  secs=$(( $(date +%s) - start ))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log" | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -o 'cov: [0-9]*' "$work/log" | tail -1 | grep -o '[0-9]*' || echo 0)
  ft=$(grep -o 'ft: [0-9]*' "$work/log" | tail -1 | grep -o '[0-9]*' || echo 0)
  findings=$(find "$work/findings" -type f | wc -l)
  for f in "$work/findings"/*; do [ -f "$f" ] && cp "$f" "tests/fuzz/corpus/$t/"; done
  echo "fuzz $t: $execs executions in ${secs} s, coverage $cov edges ($ft features), $findings findings, exit $rc (log $work/log)"
done
