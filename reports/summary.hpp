#pragma once
// summary.json of a search folder, typed: per gait the run counts by outcome and the best run (highest
// objective, failed runs excluded; ties go to the lower index) with its parameters and metrics; for searches
// with replicates the candidates and the best candidate by score; with a validation stage its verdict.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/candidate_table.hpp"
#include "engine/records/results_log.hpp"
#include "engine/records/run_record.hpp"
#include "reports/validation_summary.hpp"

namespace gaitsweep::reports {

struct GaitSummary {
  std::string gait;
  engine::OutcomeCounts counts;
  std::optional<engine::RunRecord> best;
  /// Searches with replicates: how many points, and the best by score (empty without a run).
  std::optional<std::size_t> candidates;
  std::optional<engine::CandidateRow> best_candidate;
  std::optional<GaitValidation> validation;
};

struct SearchSummary {
  std::uint64_t runs = 0;
  std::vector<GaitSummary> by_gait;
  std::vector<std::string> rejected;  ///< lines the filter refused, and duplicates
  bool replicated = false;            ///< candidates and best_candidate are written
  std::optional<std::size_t> candidates;
  engine::ScoreKind score = engine::ScoreKind::mean;  ///< how best_candidate ranked
  bool validated = false;                             ///< "validation" is written (null for a gait without)
  [[nodiscard]] std::uint64_t failed() const;
};

/// The counts and best runs of the log. With a filter, lines it refuses (and duplicates) are not counted;
/// they are listed under `rejected`.
[[nodiscard]] SearchSummary search_summary(const std::filesystem::path& log,
                                           const std::vector<std::string>& gaits,
                                           const engine::RecordFilter& filter = {});

/// summary.json's object.
[[nodiscard]] nlohmann::json to_json(const SearchSummary& s);

/// The table the search command prints: the runs, then per gait its counts and best run (or, replicated,
/// its best candidate by score), then the validation's verdicts.
[[nodiscard]] std::string search_table(const SearchSummary& s, const std::filesystem::path& dir);

}  // namespace gaitsweep::reports
