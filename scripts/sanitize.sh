#!/usr/bin/env bash
# The checking builds, each in its own folder:
#   build-sanitize  GCC with AddressSanitizer + UndefinedBehaviorSanitizer; the whole test suite runs there. (GCC,
#                   like the main build, so the physics is bit-identical and every exact check still applies.)
#   build-fuzz      clang with libFuzzer + ASan + UBSan: each fuzz target of tests/fuzz runs for a bounded time,
#                   starting from the kept corpus in tests/fuzz/corpus.
# Any sanitizer report, test failure or fuzzer finding fails the script; a finding is left in
# build-fuzz/findings/ (fix it, then add the input to tests/fuzz/corpus/TARGET/ so ctest replays it for ever).
#   bash scripts/sanitize.sh [SECONDS_PER_FUZZ_TARGET]   (default 30; 0 skips fuzzing)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
root="$(pwd)"

# halt_on_error: the first report fails the test; detect_leaks: every process frees what it allocates, but for
# what third-party libraries keep for the life of the process (tests/lsan.supp).
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGAITSWEEP_SANITIZE=address,undefined \
  -DGAITSWEEP_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-sanitize -j2
ctest --test-dir build-sanitize --output-on-failure -j2

[ "$seconds" -gt 0 ] || exit 0
targets=(search_spec results_log trace_csv urdf)
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGAITSWEEP_SANITIZE=address,undefined \
  -DGAITSWEEP_FUZZ=ON -DGAITSWEEP_BUILD_TESTS=OFF -DGAITSWEEP_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz -j2 --target "${targets[@]/%/_fuzz}"
mkdir -p build-fuzz/findings
for target in "${targets[@]}"; do
  corpus="build-fuzz/corpus/$target"  # new inputs land here, not in the repository
  mkdir -p "$corpus"
  echo "fuzzing $target for ${seconds}s"
  "build-fuzz/tests/fuzz/${target}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -print_final_stats=1 -artifact_prefix="build-fuzz/findings/${target}-" "$corpus" "tests/fuzz/corpus/$target" \
    >"build-fuzz/$target.log" 2>&1 || true
  grep -E "^(stat::number_of_executed_units|stat::new_units_added)" "build-fuzz/$target.log" | tr '\n' ' '
  echo
  if ls "build-fuzz/findings/${target}-"* >/dev/null 2>&1; then
    grep -E "^(==|SUMMARY|fuzz:)" "build-fuzz/$target.log" | head -20 >&2
    echo "fuzzing $target found a defect: $(ls "build-fuzz/findings/${target}-"*)" >&2
    exit 1
  fi
done
echo "sanitizers and fuzzers: clean"
