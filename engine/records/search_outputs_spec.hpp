#pragma once
// What the files of a finished search folder are computed from (reports/search_outputs.hpp writes them;
// search::outputs_spec makes it from a specification): the gaits, the dimensions' names, the score, whether
// points were replicated, and which lines of the log belong to the search.

#include <optional>
#include <string>
#include <vector>

#include "engine/records/replicate_stats.hpp"
#include "engine/records/results_log.hpp"

namespace gaitsweep::engine {

struct SearchOutputsSpec {
  std::vector<std::string> gaits;
  std::vector<std::string> dimensions;
  ScoreKind score = ScoreKind::mean;
  bool replicated = false;  ///< replicates > 1, racing or halving: write the candidate table
  RecordFilter filter;      ///< which lines of the log belong to the search (search::record_filter)
  /// The validation stage (engine/records/validation.hpp): its confidence, empty when the search has none.
  std::optional<double> validation_confidence;
  /// Per gait, the incumbent preset's name ("" for none).
  std::vector<std::string> incumbents;
};

}  // namespace gaitsweep::engine
