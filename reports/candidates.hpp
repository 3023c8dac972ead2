#pragma once
// candidates.csv: a search's candidates (engine/records/candidate_table.hpp), one row per point and rung.

#include <filesystem>
#include <string>
#include <vector>

#include "engine/records/candidate_table.hpp"

namespace gaitsweep::reports {

using engine::CandidateRow;

/// gait, candidate, rung, the dimensions, runs, mean, std_dev, std_error, median, cvar, min, max, fall_rate,
/// score, v_base_mean, cot_mean. Returns the number of rows.
std::size_t write_candidates_csv(const std::vector<CandidateRow>& rows, const std::filesystem::path& csv,
                                 const std::vector<std::string>& dimensions);

}  // namespace gaitsweep::reports
