#pragma once
// results.csv of a search folder: one row per run in candidate order, one column per parameter and metric.

#include <filesystem>
#include <string>
#include <vector>

#include "engine/records/results_log.hpp"

namespace gaitsweep::reports {

/// The metric columns every row has, in order (from the RunResult JSON keys).
[[nodiscard]] std::vector<std::string> metric_columns();

/// Writes csv from the log: run_id, index, gait, seed, one column per dimension (in the given order), status,
/// failure, then metric_columns(). Returns the number of rows.
std::size_t write_results_csv(const std::filesystem::path& log, const std::filesystem::path& csv,
                              const std::vector<std::string>& dimensions,
                              const engine::RecordFilter& filter = {});

}  // namespace gaitsweep::reports
