#pragma once
// summary.json of a search folder: per gait the run counts by outcome and the best run (highest objective,
// failed runs excluded; ties go to the lower index) with its parameters and metrics.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/results_log.hpp"

namespace gaitsweep::reports {

/// With a filter, lines it refuses (and duplicates) are not counted; they are listed under "rejected".
[[nodiscard]] nlohmann::json search_summary(const std::filesystem::path& log,
                                            const std::vector<std::string>& gaits,
                                            const engine::RecordFilter& filter = {});

}  // namespace gaitsweep::reports
