#pragma once
// The validation stage's verdict per gait, as summary.json, the CLI and report.md show it: the recommended
// candidate scored on fresh replicates alone (mean, standard error, confidence interval) beside its
// search-time score, the incumbent preset on the same replicates and the paired difference, and the
// candidates no test separated from the recommended one.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/search_outputs_spec.hpp"

namespace gaitsweep::reports {

/// Per gait: the verdict as JSON, or null for a gait without validation runs. Reads the log once.
[[nodiscard]] std::vector<nlohmann::json> validation_summaries(const std::filesystem::path& log,
                                                               const engine::SearchOutputsSpec& spec);

/// One line per gait for a terminal or a Markdown table: "trot | candidate 12 | 215.3 ± 8.1 [198.7, 231.9] |
/// ...". Empty when no gait was validated.
[[nodiscard]] std::string validation_markdown(const std::vector<std::string>& gaits,
                                              const std::vector<nlohmann::json>& summaries);

}  // namespace gaitsweep::reports
