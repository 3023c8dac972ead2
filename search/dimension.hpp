#pragma once
// One axis of a parameter space: a named gait parameter or scenario field with explicit values, a
// min/max/step range (max included), or, for random sampling, a continuous min/max range (optionally
// log-uniform). A scenario field of names or flags (backend, terrain, stop_on_fall, ...) takes "values" only.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gaitsweep::search {

struct Dimension {
  std::string name;  ///< a gaits::param_table() name or a scenario field (engine/scenario_fields.hpp)
  std::vector<double> values;  ///< grid values, in order; empty for a continuous range
  /// For a scenario field of names or flags: the JSON values, and values[i] == i indexes them.
  std::vector<nlohmann::json> labels;
  double min = 0.0, max = 0.0;
  bool log = false;             ///< log-uniform when sampled at random
  bool scenario_field = false;  ///< names a scenario field rather than a gait parameter

  [[nodiscard]] bool discrete() const { return !values.empty(); }
  /// The value at u of the unit interval (clamped to it): the nearest of a discrete dimension's values, else
  /// min..max, log-scaled for a log dimension. The samplers that search the unit cube (CMA-ES, NSGA-II).
  [[nodiscard]] double at_unit(double u) const;
  /// A coordinate as JSON: the label it indexes, or the number.
  [[nodiscard]] nlohmann::json value_json(double v) const;
};

/// The most values one dimension may have (checked before any is generated).
inline constexpr double kMaxDimensionValues = 1e6;

/// Parses {"name", "values"} or {"name", "min", "max", ["step"], ["log"]}. Throws ConfigError naming `where`,
/// the field and what is accepted (unknown name, empty range, step <= 0, min > max, a value out of range, a
/// wrong type, too many values).
[[nodiscard]] Dimension parse_dimension(const nlohmann::json& j, const std::string& where);

[[nodiscard]] nlohmann::json to_json(const Dimension& d);

/// The values of min..max by step, max included when it is within 1e-9 of a step. Throws ConfigError beyond
/// kMaxDimensionValues.
[[nodiscard]] std::vector<double> range_values(double min, double max, double step);

}  // namespace gaitsweep::search
