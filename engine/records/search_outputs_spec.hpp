#pragma once
// What the files of a finished search folder are computed from (reports/search_outputs.hpp writes them;
// search::outputs_spec makes it from a specification): the gaits, the dimensions' names, the score, whether
// points were replicated, and which lines of the log belong to the search.

#include <optional>
#include <string>
#include <vector>

#include "engine/records/replicate_stats.hpp"
#include "engine/records/results_log.hpp"
#include "engine/records/validation.hpp"

namespace gaitsweep::engine {

/// A numeric dimension's range: the bounds an answer may sit on (a dimension of values: its least and
/// greatest value).
struct DimensionRange {
  std::string name;
  double low = 0, high = 0;
  bool continuous = false;  ///< a min/max range (reports/range_bounds.hpp: near a bound counts as on it)
};

struct SearchOutputsSpec {
  std::vector<std::string> gaits;
  std::vector<std::string> dimensions;
  ScoreKind score = ScoreKind::mean;
  bool replicated = false;  ///< replicates > 1, racing or halving: write the candidate table
  RecordFilter filter;      ///< which lines of the log belong to the search (search::record_filter)
  /// The validation stage (engine/records/validation.hpp): its confidence, empty when the search has none.
  std::optional<double> validation_confidence;
  /// Its rules (tolerance, best estimate; the confidence as above).
  ValidationRules validation_rules;
  /// The numeric dimensions' ranges, for the bounds the answer lies on.
  std::vector<DimensionRange> ranges;
  /// Per gait, the incumbent preset's name ("" for none).
  std::vector<std::string> incumbents;
  /// False when the search was interrupted before its end (search/search_finished.hpp): the validation is
  /// partial, and its summaries say so and give no verdict.
  bool finished = true;
};

}  // namespace gaitsweep::engine
