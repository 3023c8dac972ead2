#pragma once
// report.md of a search folder: outcomes per gait, the top runs per gait, and for each parameter the mean and
// best objective per value (a sensitivity table) with a plot.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/results_log.hpp"
#include "engine/records/run_record.hpp"
#include "reports/candidates.hpp"
#include "reports/validation_summary.hpp"

namespace gaitsweep::reports {

/// One varied parameter, as the report groups it: by value for a grid, in bins over [min, max] otherwise.
struct ReportAxis {
  std::string name;
  std::vector<double> values;  ///< the grid values; empty for a continuous range
  double min = 0.0, max = 0.0;
};

struct SensitivityCell {
  double value = 0.0;  ///< the grid value, or the bin centre
  std::uint64_t runs = 0;
  double mean = 0.0;  ///< mean objective (failed runs count as 0)
  double best = 0.0;
};

struct SearchReport {
  std::vector<std::string> gaits;
  std::vector<ReportAxis> axes;
  std::vector<engine::OutcomeCounts> outcomes;                         ///< per gait
  std::vector<std::vector<engine::RunRecord>> top;                     ///< per gait, best first
  std::vector<std::vector<std::vector<SensitivityCell>>> sensitivity;  ///< [axis][gait][value]
  engine::LogScan scan;  ///< what the log held besides the search's runs (torn lines, rejected records)
  /// With replicates: per gait the best candidates (best first, as best_candidates ranks them) and the score.
  std::vector<std::vector<CandidateRow>> top_candidates;
  engine::ScoreKind score = engine::ScoreKind::mean;
  /// With baselines: the best candidate and each baseline preset re-run with fresh replicates.
  struct Comparison {
    std::size_t gait_index = 0;
    std::string label;
    bool found = false;
    engine::ReplicateStats stats;
    double v_base_mean = 0;
  };
  std::vector<Comparison> comparison;
  std::uint64_t comparison_replicates = 0;
  /// Per gait, the validation stage's verdict (reports/validation_summary.hpp), empty where none ran.
  std::vector<std::optional<GaitValidation>> validation;
};

/// Reads the log in candidate order (memory: the top runs and one accumulator per value). The validation
/// stage's runs count in the outcomes only: the top runs and the sensitivity are the search's.
/// With `replicated`, also the candidate table (points over their replicates, ranked by `score`).
[[nodiscard]] SearchReport build_search_report(const std::filesystem::path& log,
                                               const std::vector<std::string>& gaits,
                                               const std::vector<ReportAxis>& axes, std::size_t top_n = 5,
                                               bool replicated = false,
                                               engine::ScoreKind score = engine::ScoreKind::mean,
                                               const engine::RecordFilter& filter = {});

/// The Markdown text (plots referenced as plots/sensitivity_<name>.png).
[[nodiscard]] std::string search_report_markdown(const SearchReport& r, const std::string& title);

/// Writes dir/report.md and dir/plots/sensitivity_<name>.{png,svg}.
void write_search_report(const SearchReport& r, const std::filesystem::path& dir, const std::string& title);

}  // namespace gaitsweep::reports
