#pragma once
// The records of a robustness envelope (search/envelope.hpp), shared by the search that runs it and the
// reports that print it: per gait and disturbance, every level run and where the fall rate crossed 50 %.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gaitsweep::engine {

enum class Disturbance { payload, friction, box_height, push };
/// The disturbances' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 4> enum_names(Disturbance) {
  return {"payload", "friction", "box-height", "push"};
}

/// Where a disturbance's levels run, from the easy end to the hard end (friction: hard is low).
struct DisturbanceRange {
  double easy = 0, hard = 0;
  std::string unit;
  std::string field;  ///< the scenario field it sets
};

/// One level's outcome over the replicates.
struct LevelResult {
  double level = 0;
  int runs = 0;
  int falls = 0;      ///< fallen (the framework's rule) or failed (the simulation blew up)
  int failed = 0;     ///< of the falls
  double v_mean = 0;  ///< mean v_base of the replicates that did not fall [m/s]; 0 when all fell
  [[nodiscard]] double fall_rate() const { return runs ? static_cast<double>(falls) / runs : 0.0; }
};

/// Wilson's 95 % interval of a fall rate of k in n.
[[nodiscard]] std::pair<double, double> wilson_interval(int k, int n);

/// The chance that a level whose true fall rate is p is judged on the wrong side of 50 % from n runs (the
/// bisection's rule: at or over 50 % is "falls"): P(K >= n/2) for p < 1/2, P(K < n/2) otherwise, K ~ B(n, p).
[[nodiscard]] double misjudged_probability(int n, double p);

struct EnvelopeCell {
  std::string gait;
  Disturbance vary = Disturbance::payload;
  DisturbanceRange range;
  std::vector<LevelResult> levels;  ///< every level run, in the order run
  /// The 50 % crossing: the last bracket's ends (below: under 50 %, above: at or over 50 %), or none.
  std::optional<std::pair<double, double>> bracket;
  enum class Verdict { holds_throughout, crossed, falls_undisturbed } verdict = Verdict::holds_throughout;
  /// The threshold estimate: the bracket's middle when crossed.
  [[nodiscard]] std::optional<double> threshold() const;
  /// The lowest and highest level run whose fall rate's Wilson 95 % interval holds 50 %: where the rate is
  /// not told from a coin toss. Wider than the bracket where the curve is flat near 50 %. None when no level.
  [[nodiscard]] std::optional<std::pair<double, double>> fifty_percent_band() const;
  /// The levels sorted from easy to hard (the curve).
  [[nodiscard]] std::vector<LevelResult> curve() const;
};

}  // namespace gaitsweep::engine
