#pragma once
// The search specifications several search tests start from: two gaits over a 3 x 3 grid, and a
// multi-objective search of trot.

#include <nlohmann/json.hpp>

#include "search/search_spec.hpp"

namespace gaitsweep::search::fixtures {

/// trot and pace, both trackers, 10 s; g_c 0.04 to 0.06 by 0.01, w 0.8, 1.0 or 1.2.
inline nlohmann::json small() {
  return nlohmann::json::parse(R"({"base": {"controller": "both", "duration": 10}, "gaits": ["trot", "pace"],
    "dimensions": [{"name": "g_c", "min": 0.04, "max": 0.06, "step": 0.01}, {"name": "w", "values": [0.8, 1.0, 1.2]}]})");
}

// v_forward max (reference 0), cot min (reference 3), fall_rate <= 0.25, over g_c and h.
inline SearchSpec front_spec(nlohmann::json extra = nlohmann::json::object()) {
  nlohmann::json j = {
      {"base", {{"duration", 0.05}}},
      {"gaits", {"trot"}},
      {"dimensions",
       {{{"name", "g_c"}, {"min", 0.03}, {"max", 0.07}}, {{"name", "h"}, {"min", 0.24}, {"max", 0.28}}}},
      {"sampler", "random"},
      {"trials", 10},
      {"objectives",
       {{{"metric", "v_forward"}, {"goal", "max"}, {"reference", 0.0}},
        {{"metric", "cot"}, {"goal", "min"}, {"reference", 3.0}}}},
      {"constraints", {{{"metric", "fall_rate"}, {"max", 0.25}}}},
      {"front", {{"holdout", 4}, {"max_points", 3}}}};
  j.update(extra);
  if (j["sampler"] == "nsga2") j.erase("trials");
  return parse_search_spec(j, "test");
}

/// A specification parsed as a test's.
inline SearchSpec spec_of(const nlohmann::json& j) {
  return parse_search_spec(j, "test");
}

/// A Latin hypercube of 12 points of trot over g_c and h, each point from its own start.
inline nlohmann::json lhs_spec() {
  return {{"base", {{"duration", 0.05}}},
          {"gaits", {"trot"}},
          {"dimensions",
           {{{"name", "g_c"}, {"min", 0.03}, {"max", 0.05}}, {{"name", "h"}, {"min", 0.24}, {"max", 0.28}}}},
          {"sampler", "lhs"},
          {"trials", 12},
          {"seed", 3},
          {"starts", "per_point"}};
}

}  // namespace gaitsweep::search::fixtures
