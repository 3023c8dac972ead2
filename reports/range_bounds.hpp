#pragma once
// Ranges that cut the optimum off: per numeric dimension, whether a search's answer and the contenders its
// validation could not separate from it lie on a bound of the range. When they do, the best may lie
// outside the range, and the user is told so ("d_step at its upper bound 0.04 for the answer and 4 of the 5
// best: the optimum may lie outside the range").

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/search_outputs_spec.hpp"

namespace gaitsweep::reports {

/// How near a bound an answer in a continuous range counts as on it: 5 % of the range's width.
inline constexpr double kNearBound = 0.05;

struct BoundFinding {
  bool continuous = false;  ///< of a min/max range (on the bound: within kNearBound of its width)
  std::string dimension;
  bool upper = false;
  double bound = 0;
  bool answer = false;    ///< the answer lies on it
  std::size_t count = 0;  ///< of the best (the answer and its indistinguishable contenders) on it
  std::size_t of = 0;     ///< how many those best are
};

/// The bounds that the answer, or at least half of the best, lie on (a grid's extreme value; within
/// kNearBound of a continuous range's width).
/// `best` is the answer's point first, then its indistinguishable contenders' ({"d_step": 0.04, ...}).
[[nodiscard]] std::vector<BoundFinding> bound_findings(const std::vector<engine::DimensionRange>& ranges,
                                                       const std::vector<nlohmann::json>& best);

[[nodiscard]] nlohmann::json to_json(const BoundFinding& f);
/// "d_step at its upper bound 0.04 for the answer and 4 of the 5 best: the optimum may lie outside the range"
[[nodiscard]] std::string bound_text(const BoundFinding& f);

}  // namespace gaitsweep::reports
