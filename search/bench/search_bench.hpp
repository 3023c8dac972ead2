#pragma once
// `gaitsweep bench --suite search`: how well each search strategy finds the best point of a space whose
// ground truth is known. The space: pace with both trackers (joint + Cartesian PD, the seed grid's
// controller), 5 s runs, a 3 x 3 x 3 sub-grid of the seed's ranges of g_c, h and d_step. Its truth (every
// point over 16 independent CPG starts, standard error below 1 % of the score) ships in
// search/bench/pace_both_truth.json; `--regenerate-truth FILE` recomputes it. Every strategy runs under
// several seeds; per strategy: simulated seconds (as % of the replicated grid's), the true score of the
// candidate it reports, its regret against the true best, and the top-5 overlap between two seeds.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/a1_model.hpp"

namespace gaitsweep::search {

/// The benchmark space as a search specification (without a strategy).
[[nodiscard]] nlohmann::json search_bench_space();

/// The truth: every point of the space over `replicates` CPG starts (seeds 1000 + k, apart from every
/// strategy's). {"replicates", "points": [{"point", "mean", "std_error", "fall_rate"}], "best", "seconds"}.
[[nodiscard]] nlohmann::json compute_search_truth(const sim::A1Model& model, std::uint64_t replicates,
                                                  int threads, const std::filesystem::path& scratch);

/// The shipped truth (search/bench/pace_both_truth.json).
[[nodiscard]] nlohmann::json shipped_search_truth();

struct StrategyRun {
  std::string strategy;
  std::uint64_t seed = 0;
  double simulated_seconds = 0;  ///< sum of every run's simulated time (settling excluded)
  std::size_t runs = 0;
  double true_score = 0;                               ///< the truth's mean at the point the strategy reports
  double regret = 0;                                   ///< (true best - true_score) / true best
  std::vector<std::string> top5;                       ///< the strategy's own top 5 points (as JSON text)
  std::vector<std::pair<double, double>> convergence;  ///< (simulated seconds, true score of its pick)
};

struct StrategySummary {
  std::string strategy;
  double cost_pct = 0;       ///< median simulated seconds, % of the replicated grid's (16 replicates)
  double median_regret = 0;  ///< over seeds
  double true_score = 0;     ///< median over seeds
  int top5_overlap = 0;      ///< points shared by the top 5 of the first two seeds
};

struct SearchBenchResult {
  double true_best = 0;
  std::string true_best_point;
  double replicated_grid_seconds = 0;  ///< 27 points x 16 replicates x 5 s
  std::vector<StrategyRun> runs;
  std::vector<StrategySummary> summaries;
};

/// Runs every strategy under `seeds` seeds (folders under `scratch`) on `threads` threads.
[[nodiscard]] SearchBenchResult run_search_bench(const sim::A1Model& model, const nlohmann::json& truth,
                                                 int seeds, int threads,
                                                 const std::filesystem::path& scratch);

[[nodiscard]] nlohmann::json to_json(const SearchBenchResult& r);

}  // namespace gaitsweep::search
