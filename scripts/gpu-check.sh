#!/usr/bin/env bash
# The OpenCL check for a machine with a GPU: configures and builds hexsmooth (Release) in its own
# build folder, lists the OpenCL platforms and devices (`hexsmooth devices`), and on each GPU
# device with double precision runs the OpenCL tests (ctest, with HEXSMOOTH_DEVICE set to the
# device) and the kernel benchmark (bench/kernel_bench.cpp: hexsmooth-bench picks its device by
# HEXSMOOTH_DEVICE), then prints a markdown table per device: device, kernel, mesh, time per pass,
# GB/s and the fraction of the device's STREAM triad. Last, bench/backend_rule.sh on the device:
# the figures that --backend auto's threshold (host/backend/backend.hpp) should be checked against.
#
#   bash scripts/gpu-check.sh                  # every GPU with fp64; exit 1 (one line) if none
#   bash scripts/gpu-check.sh --allow-cpu      # without a GPU, the fp64 CPU devices (PoCL) instead
#   bash scripts/gpu-check.sh --build-dir DIR --sizes 32,64 --rule-cells "16 32"
#
# Exit 0 when every test passed on every device checked, 1 otherwise (no GPU, build or test
# failure), 2 for a bad option. Logs: BUILD_DIR/gpu-check/.
set -uo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-gpu-check"
allow_cpu=0
sizes=32,64,128
rule_cells="16 32 64"
while [ $# -gt 0 ]; do
  case $1 in
    --allow-cpu) allow_cpu=1; shift ;;
    --build-dir) build=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    --rule-cells) rule_cells=$2; shift 2 ;;
    *) echo "gpu-check: unknown option $1 (--allow-cpu, --build-dir DIR, --sizes N,N, --rule-cells \"N N\")" >&2
       exit 2 ;;
  esac
done
logs="$build/gpu-check"
mkdir -p "$logs" || exit 1
jobs=$(nproc)
# The ctest cases that run OpenCL (the PoCL listing test is left out: it checks PoCL, not the device).
opencl_tests='OpenCl|opencl|ActiveSets|BackendsAgree|BackendRule|Devices\.'
not_these='Devices\.ListsPoclWithDoublePrecision'

step() { echo "gpu-check: $*" >&2; }

step "configuring and building hexsmooth in $build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > "$logs/configure.log" 2>&1 ||
  { echo "gpu-check: cmake configure failed (see $logs/configure.log)"; exit 1; }
cmake --build "$build" -j"$jobs" --target hexsmooth > "$logs/build.log" 2>&1 ||
  { echo "gpu-check: build failed (see $logs/build.log)"; exit 1; }

"$build/hexsmooth" devices >&2
"$build/hexsmooth" devices --json > "$logs/devices.json" ||
  { echo "gpu-check: hexsmooth devices failed"; exit 1; }
# "INDEX<TAB>TYPE<TAB>NAME" of each fp64 device: GPUs, or with --allow-cpu and no GPU every one.
selected=$(/usr/bin/python3 - "$logs/devices.json" "$allow_cpu" << 'EOF'
import json, sys
devices = json.load(open(sys.argv[1]))
gpus = [d for d in devices if d["type"] == "GPU" and d["fp64"]]
chosen = gpus or ([d for d in devices if d["fp64"]] if sys.argv[2] == "1" else [])
for d in chosen:
    print("%d\t%s\t%s" % (d["index"], d["type"], d["name"]))
EOF
)
if [ -z "$selected" ]; then
  count=$(/usr/bin/python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))))' "$logs/devices.json")
  if [ "$allow_cpu" = 1 ]; then
    echo "gpu-check: no OpenCL device with fp64 (hexsmooth devices lists $count device(s))"
  else
    echo "gpu-check: no OpenCL GPU device with fp64 (hexsmooth devices lists $count device(s)); --allow-cpu checks the CPU devices instead"
  fi
  exit 1
fi
grep -q "	GPU	" <<< "$selected" || step "no GPU with fp64: checking the CPU device(s) (--allow-cpu)"

step "building the tests and the benchmarks"
cmake --build "$build" -j"$jobs" >> "$logs/build.log" 2>&1 ||
  { echo "gpu-check: build failed (see $logs/build.log)"; exit 1; }

failed=0
tables=""
while IFS=$'\t' read -r index type name; do
  step "device $index ($type, $name): OpenCL tests"
  if HEXSMOOTH_DEVICE=$index ctest --test-dir "$build" -R "$opencl_tests" -E "$not_these" \
      -j"$jobs" --output-on-failure > "$logs/ctest-$index.log" 2>&1; then
    tests=$(grep -o "[0-9]*% tests passed.*" "$logs/ctest-$index.log")
  else
    tests="FAILED: $(grep -o "[0-9]* tests failed out of [0-9]*" "$logs/ctest-$index.log") (see $logs/ctest-$index.log)"
    failed=1
  fi
  step "device $index: kernel benchmark (sizes $sizes)"
  HEXSMOOTH_DEVICE=$index "$build/hexsmooth-bench" --sizes "$sizes" --smooth-sizes "" \
    --benchmark_filter='/opencl/' \
    --benchmark_out="$logs/bench-$index.json" --benchmark_out_format=json \
    > "$logs/bench-$index.log" 2>&1 || { echo "gpu-check: benchmark failed on device $index (see $logs/bench-$index.log)"; failed=1; continue; }
  table=$(/usr/bin/python3 - "$logs/bench-$index.json" "$name" "$tests" 2>> "$logs/bench-$index.log" << 'EOF'
import json, sys
run = json.load(open(sys.argv[1]))
if not run["benchmarks"]:
    sys.exit("no benchmarks ran")
triad = float(run["context"].get("triad_opencl_GB_per_s", "0"))
print("Device %s: triad %.1f GB/s; OpenCL tests: %s" % (sys.argv[2], triad, sys.argv[3]))
print()
print("| device | kernel | mesh | time per pass | GB/s | of triad |")
print("|---|---|---|---|---|---|")
for b in run["benchmarks"]:
    kernel, mesh, _ = b["name"].split("/")[:3]
    print("| %s | %s | %s | %.3f ms | %.2f | %.0f%% |" % (sys.argv[2], kernel, mesh,
          b["real_time"], b["GB_per_s"], 100 * b["of_triad"]))
EOF
  ) || { echo "gpu-check: no benchmark figures from device $index (see $logs/bench-$index.log)"; failed=1; }
  step "device $index: backend rule (cells $rule_cells)"
  rule=$(HEXSMOOTH_DEVICE=$index bash "$root/bench/backend_rule.sh" -c "$rule_cells" \
    "$build/hexsmooth" 2> "$logs/rule-$index.log")
  tables+="$table"$'\n\n'"Backend rule on device $index (bench/backend_rule.sh, HEXSMOOTH_THREADS=${HEXSMOOTH_THREADS:-all cores}):"$'\n\n'"$rule"$'\n\n'
done <<< "$selected"

printf '%s' "$tables"
exit $failed
