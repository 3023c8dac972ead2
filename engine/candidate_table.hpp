#pragma once
// A search's candidates (from its results log): its runs grouped by point (and rung), each point's replicates
// summarised (mean, standard error, spread, fall rate, the spec's score). The best candidate of a gait is
// chosen at the highest fidelity reached (the last rung), among the points with the most replicates (the
// race's last survivors), by score; ties go to the lower point.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/replicate_stats.hpp"
#include "engine/results_log.hpp"

namespace gaitsweep::engine {

struct CandidateRow {
  std::size_t gait_index = 0;
  std::string gait;
  std::uint64_t candidate = 0;  ///< the point's id in its search
  std::optional<double> rung;   ///< the rung's duration [s] (successive halving)
  std::vector<std::pair<std::string, nlohmann::json>> point;
  ReplicateStats stats;
  double v_base_mean = 0;
  std::optional<double> cot_mean;  ///< over the replicates that have one
};

/// Every candidate of the log, ordered by gait, point and rung.
[[nodiscard]] std::vector<CandidateRow> candidate_table(const std::filesystem::path& log,
                                                        const std::vector<std::string>& gaits,
                                                        ScoreKind score, const RecordFilter& filter = {});

/// The best candidate per gait (see above), empty for a gait without runs.
[[nodiscard]] std::vector<std::optional<CandidateRow>> best_candidates(const std::vector<CandidateRow>& rows,
                                                                       std::size_t gaits);

[[nodiscard]] nlohmann::json to_json(const CandidateRow& c, ScoreKind score);

/// A gait's candidates, best first (the order best_candidates picks them in).
[[nodiscard]] std::vector<CandidateRow> ranked_candidates(const std::vector<CandidateRow>& rows,
                                                          std::size_t gait);

}  // namespace gaitsweep::engine
