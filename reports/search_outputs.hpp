#pragma once
// What a finished search folder gets: results.csv (one row per run), candidates.csv (one row per point, for
// searches with replicates or an adaptive strategy) and summary.json (outcomes and the best run per gait,
// plus the best candidate by score when points were replicated).

#include <filesystem>
#include <string>
#include <vector>

#include "engine/records/search_outputs_spec.hpp"
#include "reports/summary.hpp"

namespace gaitsweep::reports {

/// Writes the files into `dir` (from dir/results.jsonl) and returns the summary.
SearchSummary write_search_outputs(const std::filesystem::path& dir, const engine::SearchOutputsSpec& spec);

}  // namespace gaitsweep::reports
