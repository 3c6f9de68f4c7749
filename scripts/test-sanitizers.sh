#!/usr/bin/env bash
# The test suite again, built with AddressSanitizer + UBSan (build-asan/): every unit and CLI test
# and the replay of every fuzz corpus; any sanitizer report fails the test that caused it. The MPI
# scenarios and the checksum comparison (it runs mpirun too) are left to the plain build: Open MPI
# under ASan is not ours to check, and bits are the plain build's business.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHEXSMOOTH_SANITIZE=ON \
  -DHEXSMOOTH_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
# Leaks are not findings here (PoCL and the OpenCL loader keep their allocations until exit).
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -LE "mpi|checksums"
