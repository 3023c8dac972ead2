#pragma once
// The suites of `gaitsweep bench`, one interface: a suite reads what a bench run shares (the options, the
// model, the baseline) and adds to it what it measures (its part of the JSON report, its pass/fail checks),
// printing as it goes. One file per suite: bench_search_suite.cpp, bench_throughput_suite.cpp (with the
// backend peer), bench_gait_suite.cpp; bench_command.cpp parses the options and runs the selected ones.

#include <array>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/bench/bench_suite.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::cli {

/// The suites of gaitsweep bench.
enum class BenchSuite { all, throughput, gaits, search, rl };
constexpr std::array<std::string_view, 5> enum_names(BenchSuite) {
  return {"all", "throughput", "gaits", "search", "rl"};
}

/// The options of `gaitsweep bench`.
struct BenchOptions {
  bool quick = false;
  std::string suite = "all";
  std::string json_file;
  std::string compare_file;
  double tolerance = 10.0;  // [%]
  std::string junit_file;
  std::string expectations_file;
  int threads = 0;
  std::string peer;
  std::string out = "bench";
  int seeds = 3;
  std::string strategies;         ///< search suite: only the strategies whose name contains this
  std::vector<std::string> keys;  ///< search suite: files of strategy keys of the user's own, one row each
  std::string space = "easy";
  std::string regenerate_truth;
  bool no_learn = false;
};

// What the suites of one bench share: the options, the model, the thread count, the baseline to compare with,
// and what they add up: the JSON report and the pass/fail checks.
struct BenchRun {
  const BenchOptions& o;
  BenchSuite suite;
  sim::A1Model model;
  int threads = 1;
  double tol = 0;  ///< --tolerance as a fraction
  FILE* text = stdout;
  engine::BenchBaseline baseline;
  nlohmann::json
      expectations;  ///< the gait checks' bands (engine/bench/gait_expectations.json or --expectations)
  nlohmann::json report;
  std::vector<engine::BenchCheck> checks;
};

/// A suite: runs, prints to run.text, and adds to run.report and run.checks. Throws ConfigError for bad
/// input.
using BenchSuiteRun = void (*)(BenchRun& run);

void search_suite(BenchRun& run);      ///< --suite search (bench_search_suite.cpp)
void throughput_suite(BenchRun& run);  ///< the throughput figures (bench_throughput_suite.cpp)
void gait_suite(BenchRun& run);        ///< the gait-quality checks (bench_gait_suite.cpp)
void peer_comparison(BenchRun& run);   ///< --peer (bench_throughput_suite.cpp)
/// --regenerate-truth: a space's truth, recomputed (bench_search_suite.cpp). Returns the exit code.
int regenerate_truth(const BenchOptions& o);

/// The suites `--suite` selects, in the order they run (rl: the throughput and gait suites beside the
/// learners' bench in gaitsweep-train).
struct BenchSuiteEntry {
  BenchSuiteRun run;
  std::array<bool, 5> selected_by;  ///< per BenchSuite value
};
[[nodiscard]] inline std::array<BenchSuiteEntry, 3> bench_suites() {
  //                         all    throughput gaits  search rl
  return {{{search_suite, {false, false, false, true, false}},
           {throughput_suite, {true, true, false, false, true}},
           {gait_suite, {true, false, true, false, true}}}};
}

}  // namespace gaitsweep::cli
