#!/usr/bin/env bash
# The checking build, in its own folder (build-sanitize): clang with AddressSanitizer + UndefinedBehaviorSanitizer
# and libFuzzer's coverage, then
#   1. the whole test suite there, but for the test that pins GCC's exact bit pattern of a chaotic
#      trajectory (a v0.1 fixture on the box field): clang rounds a few operations differently, and such
#      trajectories amplify the last bit (README: chaotic cases); claims about chaotic runs are tested over
#      replicates and hold under either compiler; and for the two tests that time the throughput suite only to
#      check its baseline comparison (the comparison and the suite's code run in the normal build's ctest and
#      in CI's bench --quick; under ASan they are 90 s of timing loops); and the page tests in headless
#      Chromium (the browser is not instrumented; the pages' writers run under the sanitizers in the reports
#      and CLI tests); and the two gait-schedule tests that judge 8 replicates of 15 s each (physical
#      outcomes over replicates; the schedule's code runs under the sanitizers in the other SegmentMetrics,
#      ScheduleJson and CLI tests); and three more that judge physical outcomes of long runs whose code the
#      sanitizers see in shorter tests: the gait suite's checks (CI's bench --quick runs them), the grid
#      around the preset beating it (the other Sweep tests), and the seed grid's dry run (the dry run of
#      huge counts calibrates the same way); and the atlas killed at three moments (a minute under the
#      sanitizers; the same resume code runs under them in Atlas.ASmallAtlasKeepsItsConstraintsAndResumesToTheSameFiles,
#      which cuts both logs with torn lines); and the race of 2 s runs that futility stops at 32 replicates
#      (the futility rule runs under them in ValidationFutility, the validation stage's race in the other
#      ValidationStage tests);
#   2. each fuzz target of tests/fuzz for a bounded time, from the kept corpus in tests/fuzz/corpus.
# Any sanitizer report, test failure or fuzzer finding fails the script. A finding is left in
# build-sanitize/findings/: fix it, then add the input to tests/fuzz/corpus/TARGET/, which ctest replays for ever.
#   bash .ci/sanitize.sh [SECONDS_PER_FUZZ_TARGET]   (default 30; 0 skips fuzzing)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
root="$(pwd)"
build=build-sanitize

# halt_on_error: the first report fails the test; detect_leaks: every process frees what it allocates, but for
# what third-party libraries keep for the life of the process (tests/lsan.supp).
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

# -O1 -g1: quick to build, fast enough to run, and line numbers in every report.
CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1" \
  -DGAITSWEEP_SANITIZE=address,undefined -DGAITSWEEP_FUZZ=ON -DGAITSWEEP_BUILD_BENCHMARKS=OFF \
  -DGAITSWEEP_TORCH=OFF >/dev/null
cmake --build "$build" -j2
echo "sanitize: build done at ${SECONDS} s"
ctest --test-dir "$build" --output-on-failure -j2 \
  -E '^(Version01Fixtures\.APaceOnTheBoxFieldWithAPayloadIsUnchanged|CliBench\.(ThroughputBelowTheBaselineFails|ABaselineThatCannotFailIsRefused)|Pages\..*|SegmentMetrics\.(TheWalkTrotBoundRampRunsItsGaitsWithoutFalling|ASpeedRampAloneKeepsAWalkAWalkWithTegotae)|CliBench\.GaitSuitePassesTheShippedExpectationsAndWritesJunit|Sweep\.BestOfAGridAroundThePresetIsAtLeastThePreset|Cli\.DryRunCountsTheSeedGrid|AtlasCommand\.KilledAtRandomMomentsAndResumedItsFilesAreTheUninterruptedOnes|ValidationStage\.FutilityStopsARaceTheBudgetCannotDecide)$'

[ "$seconds" -gt 0 ] || exit 0
mkdir -p "$build/findings"
# One fuzzing seed per commit: a run on a commit can be repeated (the same inputs in the same order, up to
# where the time bound stops it), and each new commit walks a new path. Outside a git checkout: seed 1.
seed=$((16#$(git rev-parse --short=7 HEAD 2>/dev/null || echo 1)))
echo "fuzzing seed $seed"
for target in search_spec results_log trace_csv urdf schedule envelope_levels atlas_lines; do
  corpus="$build/corpus/$target"  # new inputs land here, not in the repository
  mkdir -p "$corpus"
  echo "fuzzing $target for ${seconds}s"
  "$build/tests/fuzz/${target}_fuzz" -seed="$seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -print_final_stats=1 -artifact_prefix="$build/findings/${target}-" "$corpus" "tests/fuzz/corpus/$target" \
    >"$build/fuzz-$target.log" 2>&1 || true
  grep -E "^(stat::number_of_executed_units|stat::new_units_added)" "$build/fuzz-$target.log" | tr -s ' \n' ' '
  echo
  if ls "$build/findings/${target}-"* >/dev/null 2>&1; then
    grep -E "^(==|SUMMARY|fuzz:)" "$build/fuzz-$target.log" | head -20 >&2
    echo "fuzzing $target found a defect: $(ls "$build/findings/${target}-"*)" >&2
    exit 1
  fi
done
echo "sanitizers and fuzzers: clean"
