#!/usr/bin/env bash
# Installs what is missing, builds twice and runs every test (README.md, "Set up a fresh Debian 12 machine"):
# 1. Release (GCC): every ctest case, the timing- and memory-sensitive ones included.
# 2. Sanitizers (clang, AddressSanitizer + UBSan, -O1 with line tables, coverage for
#    libFuzzer): every case that means something under ASan (the soak and the MPI ranks are
#    not registered there, the memory-ceiling cases skip themselves), then each fuzz target
#    for 10 s from the same build.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
jobs=$(nproc)

echo "== Release build and tests"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"

echo "== Sanitizer build (clang: AddressSanitizer + UBSan) and tests"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" \
  -DTCVOL_SANITIZE=ON -DTCVOL_FUZZ=ON
cmake --build build-asan -j "$jobs"
# LP_NUM_THREADS=0: Mesa's software rasteriser draws in the calling thread. Its own thread
# pool, torn down while LeakSanitizer stops the world at a viewer's exit, once crashed LLVM
# 14's leak tracer ("Tracer caught signal 11"); the Release leg keeps Mesa's threads. The
# tracer's crash at viewer exits since then had another cause, now avoided in the binaries'
# sanitizer defaults (README.md, "The sanitizer leg").
env ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 LP_NUM_THREADS=0 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs"

echo "== Fuzzing: each libFuzzer target for 10 s (scripts/fuzz.sh, the sanitizer build)"
TCVOL_FUZZ_BUILD=build-asan ./scripts/fuzz.sh 10
