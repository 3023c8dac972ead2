#pragma once
// One axis of a parameter space: a named gait parameter with explicit values, a min/max/step range (max
// included), or, for random sampling, a continuous min/max range (optionally log-uniform).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gaitsweep::search {

struct Dimension {
  std::string name;            ///< a gaits::param_table() name
  std::vector<double> values;  ///< grid values, in order; empty for a continuous range
  double min = 0.0, max = 0.0;
  bool log = false;  ///< log-uniform when sampled at random

  [[nodiscard]] bool discrete() const { return !values.empty(); }
};

/// Parses {"name", "values"} or {"name", "min", "max", ["step"], ["log"]}. Throws ConfigError naming `where`,
/// the field and what is accepted (unknown parameter, empty range, step <= 0, min > max, a value out of
/// range, a wrong type).
[[nodiscard]] Dimension parse_dimension(const nlohmann::json& j, const std::string& where);

[[nodiscard]] nlohmann::json to_json(const Dimension& d);

/// The values of min..max by step, max included when it is within 1e-9 of a step.
[[nodiscard]] std::vector<double> range_values(double min, double max, double step);

}  // namespace gaitsweep::search
