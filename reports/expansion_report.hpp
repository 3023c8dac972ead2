#pragma once
// A search and its expansion (search/expansion.hpp) side by side: per gait, the answer inside the original
// ranges and the grown search's answer, compared on the replicates both ran (hold-out replicates where both
// have them, else the validation's fresh ones: replicate k starts alike in both folders, so the difference is
// paired), with whether the grown search's answer lies outside the original ranges.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/search_outputs_spec.hpp"
#include "engine/records/validation.hpp"

namespace gaitsweep::reports {

struct ExpansionRow {
  std::string gait;
  nlohmann::json inside_point, grown_point;
  bool outside = false;                            ///< the grown answer lies outside the original ranges
  std::string replicates;                          ///< "hold-out" or "fresh"
  engine::MeanInterval inside, grown, difference;  ///< difference: grown - inside, paired
  std::string verdict;
};

/// Per gait with a validated answer in both folders.
[[nodiscard]] std::vector<ExpansionRow> compare_expansion(const std::filesystem::path& inside_log,
                                                          const engine::SearchOutputsSpec& inside,
                                                          const std::filesystem::path& grown_log,
                                                          const engine::SearchOutputsSpec& grown);

[[nodiscard]] nlohmann::json to_json(const std::vector<ExpansionRow>& rows);
[[nodiscard]] std::string expansion_markdown(const std::vector<ExpansionRow>& rows);

}  // namespace gaitsweep::reports
