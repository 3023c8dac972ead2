#pragma once
// Scenario as JSON: what run results and search.json record, and what a search's "base" holds.

#include <string_view>

#include <nlohmann/json.hpp>

#include "engine/scenario.hpp"

namespace gaitsweep::engine {

[[nodiscard]] nlohmann::json to_json(const Scenario& s);

/// Reads a scenario object (keys of to_json(Scenario); "params" as in params_json.hpp) on top of `base`.
/// "preset" first loads that preset's parameters; gait-parameter keys may also stand at the top level.
/// Unknown keys are errors naming `where`.
void apply_scenario_json(Scenario& base, const nlohmann::json& object, std::string_view where);

}  // namespace gaitsweep::engine
