#pragma once
// A search's candidates (from its results log): its runs grouped by point (and rung), each point's replicates
// summarised (mean, standard error, spread, fall rate, the spec's score). The best candidate of a gait is
// chosen at the highest fidelity reached (the last rung), among the points with the most replicates (the
// race's last survivors), by score; ties go to the lower point.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/replicate_stats.hpp"
#include "engine/records/results_log.hpp"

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

/// Gathers runs into candidates one record at a time (the log reader below, a benchmark replaying a search).
/// The validation stage's runs (engine/records/validation.hpp) are not the search's and are left out.
class CandidateAccumulator {
 public:
  explicit CandidateAccumulator(std::vector<std::string> gaits) : gaits_(std::move(gaits)) {}
  /// Counts a run; runs of a gait index outside the search are ignored.
  void add(const RunRecord& r);
  /// Every candidate so far, ordered by gait, point and rung.
  [[nodiscard]] std::vector<CandidateRow> rows(ScoreKind score) const;

 private:
  struct Acc {
    CandidateRow row;
    std::vector<double> objectives;
    std::vector<bool> fell;
    double v_sum = 0, cot_sum = 0;
    int cot_n = 0;
  };
  std::vector<std::string> gaits_;
  std::map<std::tuple<std::size_t, std::uint64_t, double>, Acc> acc_;
};

/// Every candidate of the log, ordered by gait, point and rung.
[[nodiscard]] std::vector<CandidateRow> candidate_table(const std::filesystem::path& log,
                                                        const std::vector<std::string>& gaits,
                                                        ScoreKind score, const RecordFilter& filter = {});

/// Whether a ranks above b (see above): a later rung, more replicates, a higher score, a lower point.
[[nodiscard]] bool ranks_before(const CandidateRow& a, const CandidateRow& b);

/// The best candidate per gait (see above), empty for a gait without runs.
[[nodiscard]] std::vector<std::optional<CandidateRow>> best_candidates(const std::vector<CandidateRow>& rows,
                                                                       std::size_t gaits);

[[nodiscard]] nlohmann::json to_json(const CandidateRow& c, ScoreKind score);

/// A gait's candidates, best first (the order best_candidates picks them in).
[[nodiscard]] std::vector<CandidateRow> ranked_candidates(const std::vector<CandidateRow>& rows,
                                                          std::size_t gait);

}  // namespace gaitsweep::engine
