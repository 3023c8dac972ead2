#pragma once
// A peer optimiser's rows in the search benchmark (Optuna's TPE and CMA-ES samplers, run through the Python
// module by python/gaitsweep/optuna_bench.py), typed: read once from the file the peer writes, every field
// checked and named, then scored as gaitsweep's own picks are and written back into the bench's JSON.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/a1_model.hpp"

namespace gaitsweep::search {

/// One study of one sampler under one seed.
struct PeerRun {
  std::string strategy;
  std::uint64_t seed = 0;
  double simulated_seconds = 0;
  std::uint64_t runs = 0;  ///< trials, one run each
  double true_score = 0;   ///< of the pick (top5[0]): the shipped truth's, or at >= 64 runs once scored
  double regret = 0;       ///< (true best - true_score) / true best
  std::vector<std::string> top5;  ///< the five best points by the study's own values, as JSON text
  /// (simulated seconds so far, the shipped truth of the best trial so far), one per trial.
  std::vector<std::pair<double, double>> convergence;
  std::optional<std::uint64_t> pick_truth_runs;  ///< the runs the pick's true score is over, once scored
};

/// One sampler over its seeds.
struct PeerSummary {
  std::string strategy;
  double cost_pct = 0;  ///< median simulated seconds, % of the 16-replicate grid's
  double median_regret = 0, median_true_score = 0;
  std::uint64_t top5_overlap = 0;  ///< points shared by the first two seeds' top 5
};

struct PeerResult {
  std::vector<PeerSummary> strategies;
  std::vector<PeerRun> runs;
  std::uint64_t trials = 0;
};

/// The peer's file ({"strategies": [...], "runs": [...], "trials": N}). Throws ConfigError naming `where` and
/// the field that is missing or of the wrong type.
[[nodiscard]] PeerResult peer_result_from_json(const nlohmann::json& j, const std::string& where);
/// The same layout, with each run's pick_truth_runs once scored.
[[nodiscard]] nlohmann::json to_json(const PeerResult& r);

/// Scores every run's pick as the bench scores its own (truth_at_pick: at least 64 runs of the truth at the
/// pick, kept under `scratch`), then recomputes its regret and each sampler's medians from those.
void score_peer_picks(PeerResult& r, const sim::A1Model& model, const std::string& space,
                      const nlohmann::json& truth, double true_best, int threads,
                      const std::filesystem::path& scratch);

}  // namespace gaitsweep::search
