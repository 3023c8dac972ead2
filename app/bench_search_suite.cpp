// `gaitsweep bench --suite search`: the strategies on a space with a shipped truth, Optuna's samplers beside
// them, and --regenerate-truth.

#include <variant>

#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "app/bench_suites.hpp"
#include "app/commands.hpp"
#include "app/optuna_peer.hpp"
#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "reports/convergence_plot.hpp"
#include "search/bench/front_bench.hpp"
#include "search/bench/search_bench.hpp"

namespace gaitsweep::cli {

// --regenerate-truth: a space's truth, recomputed (resumable).
int regenerate_truth(const BenchOptions& o) {
  if (search::is_front_bench_space(o.space))
    throw engine::ConfigError(
        "--regenerate-truth: the " + o.space +
        " space has no truth; its fronts are scored by their hypervolume on fresh replicates");
  const sim::A1Model model = sim::default_a1_model();
  // The top 10 (by pooled mean, until they stay the top 10) get 176 more replicates (192 in all); every point
  // within two standard errors of the best of them 48 more, and 176 if it still is; then the top 176 more at
  // a time until each has a standard error of at most 3 % of its mean.
  const bool hard = o.space != "easy";  // every space but the easy one: truths with a replicated top
  const nlohmann::json truth =
      search::compute_search_truth(model, o.space, 16, hard ? 10 : 0, hard ? 176 : 0, hard ? 0.03 : 0.0,
                                   o.threads, std::filesystem::path(o.out) / ("truth-runs-" + o.space));
  engine::write_file(o.regenerate_truth, truth.dump(1) + '\n');
  const search::TruthSummary t = search::summarise_truth(truth);
  std::printf(
      "wrote %s: %zu points x 16 replicates%s in %.0f s; true best %.2f at %s\n", o.regenerate_truth.c_str(),
      t.points,
      hard ? " (the top 10 with 176 more, every point within 2 standard errors of their best with 48 more "
             "and 176 if it still is, then the top 10 176 more at a time to a 3 % standard error)"
           : "",
      t.wall_seconds, t.best, t.best_point.c_str());
  return kExitOk;
}

namespace {

// --suite search --space front-*: the multi-objective search against random and lhs screens at its budget.
void front_suite(BenchRun& run) {
  const BenchOptions& o = run.o;
  const search::FrontBenchResult r = search::run_front_bench(
      run.model, o.space, o.seeds, run.threads, std::filesystem::path(o.out) / "front-runs", o.strategies);
  std::fprintf(run.text, "multi-objective search on the %s space (%s)\n", o.space.c_str(),
               r.description.c_str());
  std::fprintf(run.text, "%-34s %10s  %-26s %-26s %10s %8s\n", "strategy", "median HV", "HV per seed (fresh)",
               "HV per seed (screen)", "on front", "runs");
  const auto list = [](const auto& v, const char* f) {
    std::string s;
    for (const auto& x : v) {
      char b[32];
      std::snprintf(b, sizeof b, f, static_cast<double>(x));
      if (!s.empty()) s.push_back(' ');
      s.append(b);
    }
    return s;
  };
  for (const search::FrontBenchRow& row : r.rows)
    std::fprintf(run.text, "%-34s %10.4f  %-26s %-26s %10s %8s\n", row.strategy.c_str(), row.median,
                 list(row.hypervolume, "%.3f").c_str(), list(row.screen_hypervolume, "%.3f").c_str(),
                 list(row.front_points, "%.0f").c_str(), list(row.runs, "%.0f").c_str());
  if (r.rows.size() >= 2 && r.rows[0].strategy.rfind("nsga2", 0) == 0)
    for (std::size_t k = 1; k < r.rows.size(); ++k) {
      int wins = 0;
      for (std::size_t s = 0; s < r.rows[0].hypervolume.size(); ++s)
        wins += r.rows[0].hypervolume[s] > r.rows[k].hypervolume[s];
      std::fprintf(
          run.text,
          "nsga2 against %s: median hypervolume %.4f against %.4f (x%.3f), higher in %d of %zu seeds\n",
          r.rows[k].strategy.c_str(), r.rows[0].median, r.rows[k].median,
          r.rows[k].median > 0 ? r.rows[0].median / r.rows[k].median : 0.0, wins,
          r.rows[0].hypervolume.size());
    }
  std::fprintf(
      run.text,
      "(HV: the area the validated points' fresh means dominate up to the reference v_forward 0 m/s, "
      "CoT 3; screen: the same points' screen means)\n");
  run.report["front"] = search::to_json(r);
}

// --keys FILE...: strategies of the user's own, each row named after its file.
std::vector<search::BenchStrategy> own_strategies(const BenchOptions& o) {
  std::vector<search::BenchStrategy> own;
  for (const std::string& f : o.keys) {
    const std::string name = "keys of " + std::filesystem::path(f).filename().string();
    own.push_back({name, engine::parse_json_input(engine::read_file(f, "--keys"), "--keys " + f)});
    search::check_bench_strategy(o.space, own.back());
  }
  return own;
}

}  // namespace

// --suite search: the strategies on a space with a shipped truth, Optuna's samplers beside them.
void search_suite(BenchRun& run) {
  const BenchOptions& o = run.o;
  if (search::is_front_bench_space(o.space)) {
    front_suite(run);
    return;
  }
  FILE* text = run.text;
  const int threads = run.threads;
  const sim::A1Model& model = run.model;
  nlohmann::json& report = run.report;
  const nlohmann::json truth = search::shipped_search_truth(o.space);
  const search::SearchBenchResult r = search::run_search_bench(
      model, o.space, truth, o.seeds, threads, std::filesystem::path(o.out) / "search-runs",
      search::BenchSelection{.strategies = o.strategies, .own = own_strategies(o)});
  std::fprintf(text, "search strategies on the %s space (%s); true best %.2f at %s\n", o.space.c_str(),
               r.description.c_str(), r.true_best, r.true_best_point.c_str());
  std::fprintf(text, "%-36s %9s %9s %11s %8s %13s %11s %8s  %s\n", "strategy", "cost [%]", "regret",
               "true score", "top-5", "claimed/true", "within 2se", "2 seeds", "regret per seed [%]");
  for (const search::StrategySummary& s : r.summaries) {
    std::string per_seed;
    for (const search::StrategyRun& run : r.runs)
      if (run.strategy == s.strategy) {
        char b[16];
        std::snprintf(b, sizeof b, "%.1f", 100 * run.regret);
        if (!per_seed.empty()) per_seed += ' ';
        per_seed += b;
      }
    std::fprintf(text, "%-36s %9.2f %8.2f%% %11.2f %6d/5 %13.3f %9d/%d %8s  %s\n", s.strategy.c_str(),
                 s.cost_pct, 100 * s.median_regret, s.true_score, s.top5_overlap, s.claim_ratio,
                 s.claims_within_2se, s.seeds, s.two_seeds_near_top ? "near" : "no", per_seed.c_str());
  }
  // Optuna's samplers, one run per trial, as many trials as the space has points (the one-run grid's
  // budget before falls cut runs short).
  const bool peers =
      (o.strategies.empty() && o.keys.empty()) || o.strategies.find("optuna") != std::string::npos;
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

}  // namespace gaitsweep::cli
