#pragma once
// One line of a results log (results.jsonl): which run of which search it was and everything it measured.
// Its JSON conversion lives here and nowhere else; the sweep, resume, merge, the reports and the CLI all read
// and write lines through it.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/run_result.hpp"

namespace gaitsweep::engine {

struct RunRecord {
  std::string run_id;          ///< 16 hex digits of the resolved scenario's hash
  std::uint64_t index = 0;     ///< the candidate's position in its search
  std::string gait;            ///< preset name
  std::size_t gait_index = 0;  ///< into the search's gaits
  /// The varied values by dimension name, as JSON (numbers; names for choice fields), sorted by name.
  std::vector<std::pair<std::string, nlohmann::json>> point;
  std::uint64_t seed = 0;
  /// The search point the run measures; its replicates (and rungs) share it. Written only when it differs
  /// from index (so logs of unreplicated searches are those of 0.1).
  std::uint64_t candidate = 0;
  std::uint64_t replicate = 0;  ///< independent CPG start; written when not 0
  std::optional<double> rung;   ///< a successive-halving rung's duration [s]; written when set
  RunResult result;

  /// A numeric coordinate of the point, or empty when absent or not a number.
  [[nodiscard]] std::optional<double> point_value(std::string_view name) const;
};

/// The results.jsonl line (one JSON object: the result's keys plus run_id, index, gait, gait_index, point,
/// seed).
[[nodiscard]] nlohmann::json to_json(const RunRecord& r);
/// Throws ConfigError naming `where` and the field when the line is not a run record.
[[nodiscard]] RunRecord run_record_from_json(const nlohmann::json& j, std::string_view where);

/// The objective a run ranks by: empty for a failed run (whatever it measured before it failed).
[[nodiscard]] std::optional<double> ranking_objective(const RunRecord& r);
/// Whether `a` ranks above `b`: a higher objective; a run with an objective above one without; ties keep
/// the lower index first.
[[nodiscard]] bool ranks_above(const RunRecord& a, const RunRecord& b);

/// The record's objective as a replicate counts it: 0 for a failed run; whether it fell (either rule) or
/// failed.
[[nodiscard]] double replicate_objective(const RunRecord& r);
[[nodiscard]] bool replicate_fell(const RunRecord& r);
/// Whether eq. 18's fall rule or a blow-up ended the run (eq. 16-18 score such a run 0): the rare, heavy
/// outcome that a claim on a few runs may not have drawn.
[[nodiscard]] bool replicate_ended_by_fall(const RunRecord& r);

/// Runs by outcome.
struct OutcomeCounts {
  std::uint64_t runs = 0, finished = 0, fallen = 0, failed = 0;
  void add(RunStatus s) {
    ++runs;
    (s == RunStatus::finished ? finished : s == RunStatus::fallen ? fallen : failed) += 1;
  }
};

/// The best run per gait: the one place that decides which run is "best".
class BestPerGait {
 public:
  explicit BestPerGait(std::size_t gaits) : best_(gaits) {}
  /// Considers a run; failed runs, gait indices out of range and the validation stage's runs (fresh
  /// replicates, engine/records/validation.hpp) are ignored.
  void offer(const RunRecord& r);
  [[nodiscard]] const std::optional<RunRecord>& best(std::size_t gait) const { return best_.at(gait); }
  [[nodiscard]] std::size_t gaits() const { return best_.size(); }

 private:
  std::vector<std::optional<RunRecord>> best_;
};

}  // namespace gaitsweep::engine
