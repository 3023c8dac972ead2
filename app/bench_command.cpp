// gaitsweep bench: throughput and gait-quality benchmarks for users' CI, with baseline comparison and JUnit
// output.

#include <algorithm>
#include <cstdio>
#include <memory>

#include <tbb/info.h>
#include <nlohmann/json.hpp>

#include "app/bench_suites.hpp"
#include "app/commands.hpp"
#include "engine/bench/bench_suite.hpp"
#include "engine/bench/gait_checks.hpp"
#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "reports/junit.hpp"
#include "search/bench/front_bench.hpp"
#include "search/bench/search_bench.hpp"

namespace gaitsweep::cli {
namespace {

// Every file the benchmark reads or writes is checked before it starts (exit 2).
void check_files(const BenchOptions& o) {
  if (!o.compare_file.empty()) engine::require_input_file(o.compare_file, "--compare");
  if (!o.expectations_file.empty()) engine::require_input_file(o.expectations_file, "--expectations");
  if (!o.json_file.empty()) engine::require_output_file(o.json_file, "--json");
  if (!o.junit_file.empty()) engine::require_output_file(o.junit_file, "--junit");
  if (!o.regenerate_truth.empty()) engine::require_output_file(o.regenerate_truth, "--regenerate-truth");
  if (o.suite == "all" || o.suite == "search" || !o.regenerate_truth.empty())
    engine::require_output_folder(o.out, "--out");
  if (!o.keys.empty() && (o.suite != "search" || search::is_front_bench_space(o.space)))
    throw engine::ConfigError(
        "--keys runs a strategy of your own on a space with a truth; expected --suite "
        "search with --space one of easy, hard, bound, interior (got --suite " +
        o.suite + " --space " + o.space + ")");
  for (const std::string& f : o.keys) engine::require_input_file(f, "--keys");
}

// --compare FILE, checked for what the selected suites compare.
engine::BenchBaseline read_baseline(const BenchOptions& o, BenchSuite suite) {
  if (o.compare_file.empty()) return {};
  const engine::BenchBaseline b = engine::read_bench_baseline(
      engine::parse_json_input(engine::read_file(o.compare_file, "--compare"), o.compare_file),
      o.compare_file);
  const bool gaits_only = suite == BenchSuite::gaits;
  if (!gaits_only && !b.has_figures)
    throw engine::ConfigError(o.compare_file +
                              ": figures is missing or not an object; expected the file of "
                              "`gaitsweep bench --json FILE`");
  if (gaits_only && !b.has_gait_checks)
    throw engine::ConfigError(o.compare_file +
                              ": gait_checks is missing; --suite gaits compares with the file of a bench "
                              "that ran the gait checks (`gaitsweep bench --suite gaits --json FILE`)");
  return b;
}

// The JSON and JUnit files, and the failed checks (exit 1).
int finish(const BenchRun& run) {
  const BenchOptions& o = run.o;
  FILE* text = run.text;
  const bool to_stdout = o.json_file == "-";
  const nlohmann::json& report = run.report;
  const std::vector<engine::BenchCheck>& checks = run.checks;
  if (!o.json_file.empty()) {
    engine::write_file(o.json_file, (to_stdout ? report.dump() : report.dump(2)) + '\n');
  }
  if (!o.junit_file.empty()) {
    std::vector<reports::JunitCase> cases;
    for (const engine::BenchCheck& c : checks) cases.push_back({c.suite, c.name, c.message, c.passed});
    reports::write_junit(o.junit_file, cases);
  }
  const auto failed =
      std::count_if(checks.begin(), checks.end(), [](const engine::BenchCheck& c) { return !c.passed; });
  if (failed > 0) {
    std::fprintf(text, "\n%ld check(s) failed:\n", static_cast<long>(failed));
    for (const engine::BenchCheck& c : checks)
      if (!c.passed) std::fprintf(text, "  %s: %s\n", c.name.c_str(), c.message.c_str());
    return kExitFailure;
  }
  return kExitOk;
}

int execute(const BenchOptions& o) {
  if (o.suite == "rl") {  // the learners' benchmark runs in gaitsweep-train
    std::vector<std::string> args = {"bench", "--suite", "rl", "--out", o.out};
    if (o.quick) args.emplace_back("--quick");
    if (o.threads > 0) args.insert(args.end(), {"--threads", std::to_string(o.threads)});
    if (!o.json_file.empty()) args.insert(args.end(), {"--json", o.json_file});
    if (o.no_learn) args.emplace_back("--no-learn");
    run_learners(args);
  }
  check_files(o);
  const BenchSuite suite = engine::parse_enum<BenchSuite>("--suite", o.suite);
  if (!o.regenerate_truth.empty()) return regenerate_truth(o);
  if (!(o.tolerance >= 0 && o.tolerance < 100))
    throw engine::ConfigError("--tolerance " + std::to_string(o.tolerance) +
                              " is out of range; expected 0 <= PCT < 100");
  engine::BenchBaseline baseline = read_baseline(o, suite);
  nlohmann::json expectations = engine::default_gait_expectations();
  if (!o.expectations_file.empty())
    expectations = engine::parse_json_input(engine::read_file(o.expectations_file, "--expectations"),
                                            o.expectations_file);
  const int threads = o.threads > 0 ? o.threads : tbb::info::default_concurrency();
  BenchRun run{.o = o,
               .suite = suite,
               .model = sim::default_a1_model(),
               .threads = threads,
               .tol = o.tolerance / 100.0,
               .text = o.json_file == "-" ? stderr : stdout,
               .baseline = std::move(baseline),
               .expectations = std::move(expectations),
               .report = {{"threads", threads}, {"quick", o.quick}, {"figures", nlohmann::json::object()}},
               .checks = {}};
  for (const BenchSuiteEntry& s : bench_suites())
    if (s.selected_by[static_cast<std::size_t>(suite)]) s.run(run);
  if (!o.peer.empty()) peer_comparison(run);
  return finish(run);
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd =
      app.add_subcommand("bench", "Throughput and gait-quality benchmarks, with baseline comparison");
  cmd->add_flag("--quick", o->quick, "fewer and shorter repetitions (under a minute)");
  cmd->add_flag("--no-learn", o->no_learn, "rl suite: skip the learning check (about 5 minutes on 2 cores)");
  cmd->add_option("--suite", o->suite,
                  engine::accepted_names<BenchSuite>(" | ") +
                      ": all is throughput and gaits; search the strategies against a known truth; rl the "
                      "learners (env steps/s, PPO update time, a learning check)")
      ->check(CLI::IsMember(engine::name_list<BenchSuite>()))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "folder for the search suite's runs and convergence plot")
      ->capture_default_str();
  cmd->add_option(
         "--space", o->space,
         "search suite: easy (pace, 27 points, 5 s: every strategy finds its best), hard (trot, both "
         "trackers, 324 points, 10 s: where a winner's curse shows; under an hour for 3 seeds here) or bound "
         "(bound, both trackers, 243 points, 10 s: the best on the faces of the ranges) or interior (bound, "
         "both "
         "trackers, 175 points, 10 s: the best inside every range); front-trot, front-bound or front-gallop "
         "(the "
         "multi-objective search: NSGA-II against random and lhs screens at its budget, by hypervolume)")
      ->check(CLI::IsMember([] {
        std::vector<std::string> names = search::search_bench_space_names();
        for (const std::string& n : search::front_bench_space_names()) names.push_back(n);
        return names;
      }()))
      ->capture_default_str();
  cmd->add_option("--strategies", o->strategies,
                  "search suite: only the strategies whose name contains TEXT (\"optuna\" for the peers)");
  cmd->add_option("--keys", o->keys,
                  "search suite: also run a strategy of your own, the search spec keys FILE holds (sampler, "
                  "trials, starts, replicates, refine, validate, ...; not the space's gaits, dimensions or "
                  "base), its row named after the file; repeatable; with --keys, the built-in strategies and "
                  "Optuna's run only where --strategies names them")
      ->type_name("FILE");
  cmd->add_option("--seeds", o->seeds, "search suite: seeds per strategy")
      ->check(CLI::Range(2, 20))
      ->capture_default_str();
  cmd->add_option(
      "--regenerate-truth", o->regenerate_truth,
      "recompute the --space's ground truth into FILE, then stop (easy: 27 points x 16 replicates; hard: 324 "
      "points x 16, the top 10 with 176 more, every point within 2 standard errors of their best with 48 "
      "more (176 if it still is), then the top 10 to a 3 % standard error, about 30 min; bound and interior "
      "the same over their 243 and 175 "
      "points; "
      "resumable in --out)");
  cmd->add_option("--json", o->json_file, "write the figures and checks as JSON (- for one line on stdout)");
  cmd->add_option("--compare", o->compare_file,
                  "a previous --json file: fail when a figure drops beyond --tolerance");
  cmd->add_option("--tolerance", o->tolerance,
                  "allowed drop of a throughput figure, and widening of gait bands [%]")
      ->capture_default_str();
  cmd->add_option("--junit", o->junit_file, "write a JUnit XML file with one test case per check");
  cmd->add_option("--expectations", o->expectations_file,
                  "gait expectations JSON (default: the shipped one)");
  cmd->add_option("--threads", o->threads, "threads for the all-threads figures (default: all cores)")
      ->check(threads_range());
  cmd->add_option("--peer", o->peer, "also time the same model and scenarios in another engine: mujoco");
  cmd->callback([o, &exit_code] { exit_code = execute(*o); });
}

}  // namespace gaitsweep::cli
