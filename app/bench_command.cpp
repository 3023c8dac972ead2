// gaitsweep bench: throughput and gait-quality benchmarks for users' CI, with baseline comparison and JUnit
// output.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <variant>

#include <tbb/info.h>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/optuna_peer.hpp"
#include "engine/bench/bench_suite.hpp"
#include "engine/bench/gait_checks.hpp"
#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "reports/convergence_plot.hpp"
#include "reports/junit.hpp"
#include "search/bench/search_bench.hpp"
#include "sim/self_collision.hpp"

namespace gaitsweep::cli {
namespace {

/// The suites of gaitsweep bench.
enum class BenchSuite { all, throughput, gaits, search, rl };
constexpr std::array<std::string_view, 5> enum_names(BenchSuite) {
  return {"all", "throughput", "gaits", "search", "rl"};
}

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
  std::string strategies;  ///< search suite: only the strategies whose name contains this
  std::string space = "easy";
  std::string regenerate_truth;
  bool no_learn = false;
};

// Every file the benchmark reads or writes is checked before it starts (exit 2).
void check_files(const BenchOptions& o) {
  if (!o.compare_file.empty()) engine::require_input_file(o.compare_file, "--compare");
  if (!o.expectations_file.empty()) engine::require_input_file(o.expectations_file, "--expectations");
  if (!o.json_file.empty()) engine::require_output_file(o.json_file, "--json");
  if (!o.junit_file.empty()) engine::require_output_file(o.junit_file, "--junit");
  if (!o.regenerate_truth.empty()) engine::require_output_file(o.regenerate_truth, "--regenerate-truth");
  if (o.suite == "all" || o.suite == "search" || !o.regenerate_truth.empty())
    engine::require_output_folder(o.out, "--out");
}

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
  nlohmann::json report;
  std::vector<engine::BenchCheck> checks;
};

// --regenerate-truth: a space's truth, recomputed (resumable).
int regenerate_truth(const BenchOptions& o) {
  const sim::A1Model model = sim::default_a1_model();
  // The hard space's top 10 (by pooled mean, until they stay the top 10) get 176 more replicates (192 in
  // all), then 176 more at a time until each has a standard error of at most 3 % of its mean.
  const bool hard = o.space != "easy";  // every space but the easy one: truths with a replicated top
  const nlohmann::json truth =
      search::compute_search_truth(model, o.space, 16, hard ? 10 : 0, hard ? 176 : 0, hard ? 0.03 : 0.0,
                                   o.threads, std::filesystem::path(o.out) / ("truth-runs-" + o.space));
  engine::write_file(o.regenerate_truth, truth.dump(1) + '\n');
  const search::TruthSummary t = search::summarise_truth(truth);
  std::printf("wrote %s: %zu points x 16 replicates%s in %.0f s; true best %.2f at %s\n",
              o.regenerate_truth.c_str(), t.points,
              hard ? " (the top 10 with 176 more, then 176 more at a time to a 3 % standard error)" : "",
              t.wall_seconds, t.best, t.best_point.c_str());
  return kExitOk;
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

// --suite search: the strategies on a space with a shipped truth, Optuna's samplers beside them.
void search_suite(BenchRun& run) {
  const BenchOptions& o = run.o;
  FILE* text = run.text;
  const int threads = run.threads;
  const sim::A1Model& model = run.model;
  nlohmann::json& report = run.report;
  const nlohmann::json truth = search::shipped_search_truth(o.space);
  const search::SearchBenchResult r = search::run_search_bench(
      model, o.space, truth, o.seeds, threads, std::filesystem::path(o.out) / "search-runs",
      search::BenchSelection{.strategies = o.strategies});
  std::fprintf(text, "search strategies on the %s space (%s); true best %.2f at %s\n", o.space.c_str(),
               r.description.c_str(), r.true_best, r.true_best_point.c_str());
  std::fprintf(text, "%-36s %9s %9s %11s %8s %13s %11s %8s\n", "strategy", "cost [%]", "regret", "true score",
               "top-5", "claimed/true", "within 2se", "2 seeds");
  for (const search::StrategySummary& s : r.summaries)
    std::fprintf(text, "%-36s %9.2f %8.2f%% %11.2f %6d/5 %13.3f %9d/%d %8s\n", s.strategy.c_str(), s.cost_pct,
                 100 * s.median_regret, s.true_score, s.top5_overlap, s.claim_ratio, s.claims_within_2se,
                 s.seeds, s.two_seeds_near_top ? "near" : "no");
  // Optuna's samplers, one run per trial, as many trials as the space has points (the one-run grid's
  // budget before falls cut runs short).
  const bool peers = o.strategies.empty() || o.strategies.find("optuna") != std::string::npos;
  auto optuna =
      peers ? run_optuna_peer(search::search_bench_space(o.space), truth, o.seeds, static_cast<int>(r.points),
                              threads, std::filesystem::path(o.out) / ("optuna-runs-" + o.space))
            : std::variant<search::PeerResult, std::string>(std::string("not selected by --strategies"));
  if (auto* rows = std::get_if<search::PeerResult>(&optuna)) {
    search::score_peer_picks(*rows, model, o.space, truth, r.true_best, threads,
                             std::filesystem::path(o.out) / "search-runs");
    for (const search::PeerSummary& s : rows->strategies)
      std::fprintf(text, "%-36s %9.2f %8.2f%% %11.2f %6llu/5\n", (s.strategy + " (1 run/trial)").c_str(),
                   s.cost_pct, 100 * s.median_regret, s.median_true_score,
                   static_cast<unsigned long long>(s.top5_overlap));
  } else {
    std::fprintf(text, "(no Optuna rows: %s)\n", std::get<std::string>(optuna).c_str());
  }
  std::fprintf(text,
               "(cost: simulated seconds, %% of the 16-replicate grid's %.0f s; medians over %d seeds)\n",
               r.replicated_grid_seconds, o.seeds);
  std::vector<std::pair<std::string, reports::Curve>> curves;
  for (const search::StrategyRun& x : r.runs)
    if (x.seed == 0) curves.emplace_back(x.strategy, x.convergence);
  std::filesystem::create_directories(o.out);
  reports::render(reports::convergence_figure(curves, r.true_best),
                  std::filesystem::path(o.out) / "search_convergence");
  std::fprintf(text, "wrote %s.png and .svg\n",
               (std::filesystem::path(o.out) / "search_convergence").string().c_str());
  report["search"] = search::to_json(r);
  if (const auto* rows = std::get_if<search::PeerResult>(&optuna))
    report["search"]["optuna"] = search::to_json(*rows);
}

// The throughput figures (and their comparison with the baseline's), and the self-collision analysis.
void throughput_suite(BenchRun& run) {
  const BenchOptions& o = run.o;
  FILE* text = run.text;
  const int threads = run.threads;
  const sim::A1Model& model = run.model;
  nlohmann::json& report = run.report;
  const engine::BenchBaseline& baseline = run.baseline;
  const double tol = run.tol;
  std::vector<engine::BenchCheck>& checks = run.checks;
  std::fprintf(text, "%-40s %12s %12s %12s  %s\n", "throughput (one process, compare as ratios)", "median",
               "min", "max", "unit");
  const std::vector<engine::BenchFigure> figures = engine::throughput_figures(model, o.quick, threads);
  for (const engine::BenchFigure& f : figures) {
    const char* row = f.unit == "x" ? "%-40s %12.3f %12.3f %12.3f  %s\n" : "%-40s %12.1f %12.1f %12.1f  %s\n";
    std::fprintf(text, row, f.name.c_str(), f.median(), f.min(), f.max(), f.unit.c_str());
  }
  report["figures"] = engine::figures_json(figures);
  // The analysis the worlds skipped pairs by, made when the model was loaded.
  const sim::SelfCollisionPairs pairs = model.self_collision && model.self_collision->find(model)
                                            ? *model.self_collision->find(model)
                                            : sim::analyse_self_collision(model);
  const int parent_child = pairs.count(sim::PairVerdict::parent_child);
  const int can_touch = pairs.count(sim::PairVerdict::can_touch);
  const int apart = pairs.count(sim::PairVerdict::cannot_touch);
  const int undecided = pairs.count(sim::PairVerdict::undecided);
  std::fprintf(text,
               "self-collision: %zu link pairs; %d parent-child (never tested), %d can touch, %d proven "
               "apart (skipped), %d undecided (tested)\n",
               pairs.pairs.size(), parent_child, can_touch, apart, undecided);
  report["self_collision"] = {{"pairs", pairs.pairs.size()}, {"parent_child", parent_child},
                              {"can_touch", can_touch},      {"cannot_touch", apart},
                              {"undecided", undecided},      {"contact_distance", pairs.contact_distance}};
  const std::vector<engine::BenchCheck> compared = engine::compare_with_baseline(figures, baseline, tol);
  if (!o.compare_file.empty() && compared.empty())
    throw engine::ConfigError("--compare " + o.compare_file +
                              ": the baseline has none of this bench's figures, so nothing can be compared");
  checks.insert(checks.end(), compared.begin(), compared.end());
}

// The gait-quality checks against their expectations (and against the baseline's values).
void gait_suite(BenchRun& run, const nlohmann::json& expectations) {
  const BenchOptions& o = run.o;
  FILE* text = run.text;
  const double tol = run.tol;
  const int threads = run.threads;
  const sim::A1Model& model = run.model;
  nlohmann::json& report = run.report;
  const engine::BenchBaseline& baseline = run.baseline;
  std::vector<engine::BenchCheck>& checks = run.checks;
  std::fprintf(text, "\n%-28s %10s %20s  %s\n", "gait check", "value", "band", "result");
  nlohmann::json gait_json = nlohmann::json::array();
  int compared = 0;
  for (const engine::GaitCheck& g :
       engine::run_gait_checks(model, expectations, threads, o.compare_file.empty() ? 0.0 : tol)) {
    // Against the baseline's value of the same check, when it has one (the runs are deterministic).
    for (const auto& [name, base] : baseline.gait_values) {
      if (name != g.name) continue;
      const bool same = std::abs(g.value - base) <= tol * std::abs(base) + 1e-12;
      char m[256];
      std::snprintf(m, sizeof m, "%s = %.4g against a baseline of %.4g (tolerance %.0f %%)", g.name.c_str(),
                    g.value, base, 100 * tol);
      checks.push_back({"gaits-baseline", g.name, same ? "" : m, same});
      ++compared;
    }
    char band[64];
    std::snprintf(band, sizeof band, "[%.3g, %.3g]", g.lo, g.hi);
    std::fprintf(text, "%-28s %10.3f %20s  %s\n", g.name.c_str(), g.value, band,
                 g.passed ? "ok" : g.message.c_str());
    gait_json.push_back(
        {{"name", g.name}, {"value", g.value}, {"lo", g.lo}, {"hi", g.hi}, {"passed", g.passed}});
    checks.push_back({"gaits", g.name, g.message, g.passed});
  }
  report["gait_checks"] = gait_json;
  if (o.suite == "gaits" && !o.compare_file.empty() && compared == 0)
    throw engine::ConfigError(
        "--compare " + o.compare_file +
        ": the baseline has none of this bench's gait checks, so nothing can be compared");
}

// --peer: the same model and trot scenario on another physics backend.
void peer_comparison(BenchRun& run) {
  const BenchOptions& o = run.o;
  FILE* text = run.text;
  const sim::A1Model& model = run.model;
  nlohmann::json& report = run.report;
  const sim::Backend peer = engine::parse_enum<sim::Backend>("backend", o.peer);
  if (peer == sim::Backend::bullet)
    throw engine::ConfigError("--peer bullet compares Bullet with itself; accepted: mujoco");
  const engine::BackendComparison c = engine::compare_backends(model, peer, o.quick);
  std::fprintf(text,
               "\npeer: %s %s (the same model and trot scenario through the same rollout; medians of %d "
               "repetitions in turns)\n",
               c.peer.c_str(), c.version.c_str(), c.repetitions);
  std::fprintf(text, "%-28s %14s %14s %10s\n", "", "gaitsweep", c.peer.c_str(), "ratio");
  std::fprintf(text, "%-28s %14.0f %14.0f %10.2f\n", "standing steps/s", c.ours_standing_steps_per_s,
               c.standing_steps_per_s, c.ours_standing_steps_per_s / c.standing_steps_per_s);
  std::fprintf(text, "%-28s %14.0f %14.0f %10.2f\n", "trot run steps/s", c.ours_trot_steps_per_s,
               c.trot_steps_per_s, c.ours_trot_steps_per_s / c.trot_steps_per_s);
  std::fprintf(text, "%-28s %14.0f %14.0f %10.2f\n", "trot run, merged links", c.ours_merged_trot_steps_per_s,
               c.trot_steps_per_s, c.ours_merged_trot_steps_per_s / c.trot_steps_per_s);
  std::fprintf(text, "%s trot: v_base %.3f m/s (bullet %.3f), %s\n", c.peer.c_str(), c.trot_v_base,
               c.ours_trot_v_base, c.trot_fell ? "fell" : "did not fall");
  report["peer"] = engine::to_json(c);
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
               .report = {{"threads", threads}, {"quick", o.quick}, {"figures", nlohmann::json::object()}},
               .checks = {}};
  if (suite == BenchSuite::search) search_suite(run);
  if (suite == BenchSuite::all || suite == BenchSuite::throughput || suite == BenchSuite::rl)
    throughput_suite(run);
  if (suite == BenchSuite::all || suite == BenchSuite::gaits || suite == BenchSuite::rl)
    gait_suite(run, expectations);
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
         "trackers, 175 points, 10 s: the best inside every range)")
      ->check(CLI::IsMember(search::search_bench_space_names()))
      ->capture_default_str();
  cmd->add_option("--strategies", o->strategies,
                  "search suite: only the strategies whose name contains TEXT (\"optuna\" for the peers)");
  cmd->add_option("--seeds", o->seeds, "search suite: seeds per strategy")
      ->check(CLI::Range(2, 20))
      ->capture_default_str();
  cmd->add_option(
      "--regenerate-truth", o->regenerate_truth,
      "recompute the --space's ground truth into FILE, then stop (easy: 27 points x 16 replicates; hard: 324 "
      "points x 16, the top 10 with 176 more, then the top 10 to a 3 % standard error, about 35 min; bound "
      "and interior the same over their 243 and 175 points; "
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
