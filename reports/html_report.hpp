#pragma once
// gaitsweep report DIR --html: DIR/report.html, one self-contained page to explore a search: outcomes per
// gait, a sortable, filterable table of runs (or of candidates over their replicates), score against each
// dimension, parallel coordinates of the best, and the best score over the search.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/replicate_stats.hpp"
#include "engine/records/results_log.hpp"
#include "reports/validation_summary.hpp"

namespace gaitsweep::reports {

struct HtmlReportSpec {
  std::string title;
  std::vector<std::string> gaits;
  std::vector<std::string> dimensions;
  bool replicated = false;  ///< rows are candidates (mean +- s.e. over replicates), not runs
  engine::ScoreKind score = engine::ScoreKind::mean;
  engine::RecordFilter filter;
  std::size_t max_rows = 20000;  ///< the best rows kept when a search has more (the page says so)
  /// Per gait, the validation stage's verdict (reports/validation_summary.hpp), null where none ran: the page
  /// lists each answer, its claim, whether it is undecided and the bounds it lies on.
  std::vector<std::optional<GaitValidation>> validation = {};
};

/// The page's data: {title, gaits, dimensions, replicated, score, outcomes, rows, total_rows, convergence,
/// answers: [{gait, label, claim, undecided, bounds: [text]}]}.
[[nodiscard]] nlohmann::json html_report_data(const std::filesystem::path& log, const HtmlReportSpec& spec);

/// Writes dir/report.html from dir/results.jsonl; returns how many rows the page holds.
std::size_t write_html_report(const std::filesystem::path& dir, const HtmlReportSpec& spec);

}  // namespace gaitsweep::reports
