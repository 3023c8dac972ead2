#pragma once
// What a finished search folder gets: results.csv (one row per run), candidates.csv (one row per point, for
// searches with replicates or an adaptive strategy) and summary.json (outcomes and the best run per gait,
// plus the best candidate by score when points were replicated).

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/replicate_stats.hpp"
#include "engine/records/results_log.hpp"

namespace gaitsweep::reports {

struct SearchOutputsSpec {
  std::vector<std::string> gaits;
  std::vector<std::string> dimensions;
  engine::ScoreKind score = engine::ScoreKind::mean;
  bool replicated = false;      ///< replicates > 1, racing or halving: write the candidate table
  engine::RecordFilter filter;  ///< which lines of the log belong to the search (search::record_filter)
};

/// Writes the files into `dir` (from dir/results.jsonl) and returns the summary.
nlohmann::json write_search_outputs(const std::filesystem::path& dir, const SearchOutputsSpec& spec);

}  // namespace gaitsweep::reports
