#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang, -DTCVOL_FUZZ=ON in build-fuzz) and runs
# each for SECONDS (default 60) from its seed corpus in tests/fuzz/corpus/<target>/. New
# inputs go to build-fuzz (or TCVOL_FUZZ_BUILD)/corpus/<target>/ (not into the repository); a crash, a sanitizer
# report, a leak or a timeout leaves its input in build-fuzz (or TCVOL_FUZZ_BUILD)/findings/ and makes the script
# exit 1. Make each finding a regression test (tests/test_hostile_readers.cpp and the like).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]
#   TCVOL_FUZZ_BUILD=DIR: build and run the targets in DIR, a build configured with
#   -DTCVOL_FUZZ=ON already (scripts/test.sh's sanitizer build), instead of build-fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(nrrd nifti nifti_gz den raw pfm tf events camera_path state)
bdir=${TCVOL_FUZZ_BUILD:-build-fuzz}
command -v clang++ >/dev/null || { echo "fuzz: needs clang (Debian: clang libclang-rt-14-dev libomp-dev)" >&2; exit 2; }

if [ ! -f "$bdir/build.ninja" ]; then
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  # -O1 with line tables only (as OSS-Fuzz builds): quick to compile, stack traces with lines.
  cmake -S . -B "$bdir" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_C_FLAGS="-O1 -gline-tables-only" \
    -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DTCVOL_FUZZ=ON -DTCVOL_BUILD_UI=OFF -DTCVOL_BUILD_TESTS=OFF "${launcher[@]}" > /dev/null
fi
cmake --build "$bdir" -j "$(nproc)" --target "${targets[@]/#/fuzz_}"

mkdir -p "$bdir/findings"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The text parsers are seeded with the repository's own assets too.
declare -A assets=([tf]=assets/tf [events]=assets/events [camera_path]=assets/paths)
failed=()
for t in "${targets[@]}"; do
  mkdir -p "$bdir/corpus/$t"
  log="$bdir/findings/$t.log"
  # -rss_limit_mb: far above what a clean input needs (the readers check sizes against
  # TCVOL_MAX_MEMORY=512M first); -timeout: an input that takes 10 s is a hang.
  if "$bdir/tests/fuzz/fuzz_$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$bdir/findings/$t-" \
      "$bdir/corpus/$t" "tests/fuzz/corpus/$t" ${assets[$t]:-} > "$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    echo "fuzz $t: clean, $runs inputs in ${secs} s"
  else
    echo "fuzz $t: FINDING (see $log):"
    grep -E 'ERROR|SUMMARY|Test unit written' "$log" | head -5
    failed+=("$t")
  fi
done
[ ${#failed[@]} -eq 0 ] || { echo "fuzz: findings in ${failed[*]}" >&2; exit 1; }
