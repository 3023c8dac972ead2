#!/usr/bin/env bash
# The checking build: the whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang), in its
# own build folder (build-sanitize), then every libFuzzer target for a bounded time, starting from the kept
# corpus in tests/fuzz/corpus. Any sanitizer report, test failure or fuzzer finding fails the script; a
# finding is left in build-sanitize/fuzz-findings/ (add it to tests/fuzz/corpus/TARGET/ once fixed).
#   bash scripts/sanitize.sh [SECONDS_PER_FUZZ_TARGET]   (default 30; 0 skips fuzzing)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
build=build-sanitize

CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGAITSWEEP_SANITIZE=address,undefined \
  -DGAITSWEEP_FUZZ=ON -DGAITSWEEP_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j2

# detect_leaks: every test process must free what it allocates; halt_on_error: the first report fails the test.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --test-dir "$build" --output-on-failure -j2

[ "$seconds" -gt 0 ] || exit 0
mkdir -p "$build/fuzz-findings"
for target in search_spec results_log trace_csv urdf; do
  corpus="$build/fuzz-corpus/$target"  # new inputs land here, not in the repository
  mkdir -p "$corpus"
  echo "fuzzing $target for ${seconds}s"
  "$build/tests/fuzz/${target}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$build/fuzz-findings/${target}-" "$corpus" "tests/fuzz/corpus/$target" 2>&1 |
    grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss_mb|==|SUMMARY|fuzz:)" || true
  if ls "$build/fuzz-findings/${target}-"* >/dev/null 2>&1; then
    echo "fuzzing $target found a defect: $(ls "$build/fuzz-findings/${target}-"*)" >&2
    exit 1
  fi
done
echo "sanitizers and fuzzers: clean"
