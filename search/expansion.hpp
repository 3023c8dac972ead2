#pragma once
// Ranges that cut the optimum off, continued: the specification of a search in ranges grown past the bounds
// that a search's answers lie on (search spec "expand": true). Each binding bound moves out by the range's
// width (a dimension of values: two more values at its end spacing), never past the parameter's accepted
// range (gaits/gait_params.hpp); the rest of the specification is the same, so the grown search's fresh and
// hold-out replicates pair with the first one's (replicate k starts alike in both).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "search/search_spec.hpp"

namespace gaitsweep::search {

/// A bound an answer lies on: the dimension and which side.
struct BindingBound {
  std::string dimension;
  bool upper = false;
};

/// What growing the ranges gives: the grown specification (empty when no binding bound can move: a scenario
/// field, or a parameter already at its accepted limit), and a line per bound saying how it moved or why not.
struct Expansion {
  std::optional<nlohmann::json> spec;
  std::vector<std::string> moves;
};

[[nodiscard]] Expansion expanded_spec(const SearchSpec& spec, const std::vector<BindingBound>& bounds);

}  // namespace gaitsweep::search
