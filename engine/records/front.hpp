#pragma once
// The records of a multi-objective search (search/front.hpp), shared by the search that builds them and the
// reports that print them: per gait, the screen's non-dominated feasible points re-run on fresh replicates,
// each with its means and intervals and whether a point that dominates it is told from it.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace gaitsweep::engine {

/// Runs of one point, summarised: per objective the mean and standard error over the runs that did not fall
/// and measured it; per constraint its value (the fall rate, or a metric's mean); the constraints' summed
/// violation, each relative to its bound (0: feasible; a point with no run to measure its objectives on
/// carries 1 more).
struct FrontEstimate {
  int runs = 0;
  int falls = 0;                                        ///< fell (either rule) or failed
  int measured = 0;                                     ///< runs that did not fall
  std::vector<std::optional<double>> mean, std_error;   ///< per objective
  std::vector<std::optional<double>> constraint_value;  ///< per constraint
  double violation = 0.0;
  [[nodiscard]] double fall_rate() const { return runs ? static_cast<double>(falls) / runs : 0.0; }
  [[nodiscard]] bool feasible() const { return violation == 0.0; }
};

/// What the fresh replicates say of a front point.
enum class FrontStatus {
  front,       ///< no validated point dominates it on the fresh means
  tied,        ///< one dominates it on the means, but within the intervals: not told from it
  dominated,   ///< one dominates it, beyond the interval in at least one objective
  infeasible,  ///< its fresh runs break a constraint
};
constexpr std::array<std::string_view, 4> enum_names(FrontStatus) {
  return {"front", "tied", "dominated", "infeasible"};
}

struct FrontPoint {
  std::uint64_t candidate = 0;                        ///< the screen's point id (results.jsonl's candidate)
  std::vector<std::pair<std::string, double>> point;  ///< coordinates by dimension, in the space's order
  FrontEstimate screen, fresh;
  FrontStatus status = FrontStatus::front;
  std::optional<std::uint64_t> dominated_by;  ///< tied or dominated: the point that dominates it
};

/// One gait's front.
struct GaitFront {
  std::string gait;
  std::uint64_t screened = 0;  ///< points the screen ran
  std::uint64_t feasible = 0;  ///< of them, those that kept the constraints on the screen's runs
  /// The screen's feasible points' objective means (the figure's cloud), in point order.
  std::vector<std::vector<double>> cloud;
  std::vector<FrontPoint> points;  ///< validated, in point order
  /// Of the fresh means of the points that stay feasible, up to the objectives' references (every objective
  /// needs one); in the objectives' units multiplied.
  std::optional<double> hypervolume;
};

struct FrontObjective {
  std::string metric;
  bool maximise = true;
  std::optional<double> reference;
};

struct Front {
  std::vector<FrontObjective> objectives;
  std::vector<std::string> constraints;  ///< "fall_rate <= 0.05", ...
  bool validated = true;                 ///< false: "fresh" holds the screen's own estimates
  std::uint64_t holdout = 0;             ///< fresh replicates per front point
  double confidence = 0.95;
  std::vector<GaitFront> gaits;
};

[[nodiscard]] nlohmann::json to_json(const Front& f);

}  // namespace gaitsweep::engine
