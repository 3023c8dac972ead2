#pragma once
// The validation stage's verdict per gait, as summary.json, the CLI and report.md show it: the recommended
// candidate scored on fresh replicates alone (mean, standard error, confidence interval) beside its
// search-time score, the incumbent preset on the same replicates and the paired difference, and the
// candidates no test separated from the recommended one. Typed; to_json writes summary.json's "validation".

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/search_outputs_spec.hpp"
#include "engine/records/validation.hpp"
#include "reports/range_bounds.hpp"

namespace gaitsweep::reports {

/// A point's coordinates, in the search's dimension order ({"g_c", 0.05}, ...).
using PointValues = std::vector<std::pair<std::string, nlohmann::json>>;

/// The search-time score of a contender's point (its best row in the candidate table).
struct SearchScore {
  double score = 0, mean = 0, std_error = 0;
  std::uint64_t runs = 0;
};

/// One contender as the verdict shows it: its fresh replicates' mean and interval.
struct ContenderSummary {
  engine::MeanInterval fresh;
  bool incumbent = false;
  std::uint64_t candidate = 0;  ///< the point's id (not meaningful for the incumbent)
  std::string label;            ///< "candidate 12" or "trot/hand (incumbent)"
  PointValues point;
  double fall_rate = 0;
  std::optional<SearchScore> search;
};

/// The closest contender no test separated from the answer, and what would decide it.
struct RunnerUp {
  ContenderSummary contender;
  engine::MeanInterval difference;  ///< answer - runner-up, paired
  std::optional<std::size_t> replicates_to_decide;
};

struct GaitValidation {
  std::size_t fresh_replicates = 0;
  double confidence = 0.95;
  bool preset_stands = false;
  ContenderSummary recommended;
  std::string verdict;  ///< "the preset stands", "better than the preset ...", "no incumbent", "partial: ..."
  std::optional<ContenderSummary> incumbent;
  std::optional<engine::MeanInterval> difference;  ///< recommended - incumbent, paired
  std::vector<ContenderSummary> indistinguishable, contenders;
  bool decided = false;  ///< no contender still racing could be told from the answer, and the stage finished
  bool partial = false;  ///< the stage was interrupted
  std::optional<RunnerUp> runner_up;
  std::optional<engine::MeanInterval> holdout, holdout_difference;
  /// How the claim weighed the falls its hold-out may not have drawn (empty: the plain hold-out mean).
  std::optional<engine::ClaimFalls> claim_falls;
  bool claim_from_holdout = false;  ///< the claim is the hold-out's mean (else the race's)
  std::vector<BoundFinding> bounds;
  /// The claimed value: the hold-out's interval when there was one, else the recommended one's.
  [[nodiscard]] const engine::MeanInterval& claim() const { return holdout ? *holdout : recommended.fresh; }
};

/// Per gait: the verdict, or empty for a gait without validation runs. Reads the log once.
[[nodiscard]] std::vector<std::optional<GaitValidation>> validation_summaries(
    const std::filesystem::path& log, const engine::SearchOutputsSpec& spec);

[[nodiscard]] nlohmann::json to_json(const GaitValidation& v);

/// "215.3 ± 8.1 [198.7, 231.9]" (`plus_minus` "±"), "215.3 +- 8.1 [198.7, 231.9]" (a terminal's "+-").
[[nodiscard]] std::string interval_text(const engine::MeanInterval& m, const char* plus_minus = "±");

/// One line per gait for a terminal or a Markdown table: "trot | candidate 12 | 215.3 ± 8.1 [198.7, 231.9] |
/// ...". Empty when no gait was validated.
[[nodiscard]] std::string validation_markdown(const std::vector<std::string>& gaits,
                                              const std::vector<std::optional<GaitValidation>>& summaries);

/// The verdicts as the search command prints them under its table (empty when no gait was validated).
[[nodiscard]] std::string validation_text(const std::vector<std::string>& gaits,
                                          const std::vector<std::optional<GaitValidation>>& summaries);

}  // namespace gaitsweep::reports
