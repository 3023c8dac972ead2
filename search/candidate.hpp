#pragma once
// A point of the search space and the scenario it stands for.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/scenario.hpp"
#include "search/search_spec.hpp"

namespace gaitsweep::search {

struct Candidate {
  std::uint64_t index = 0;     ///< position in the space's stable order (gait-major)
  std::size_t gait_index = 0;  ///< into SearchSpec::gaits
  std::vector<double> values;  ///< one per SearchSpec::dimensions
};

/// The candidate's scenario: the gait's base scenario (base_scenario(spec, c.gait_index)) with every
/// dimension set.
[[nodiscard]] engine::Scenario scenario_for(const SearchSpec& spec, const engine::Scenario& gait_base,
                                            const Candidate& c);

/// {"g_c": 0.05, ...} in dimension order.
[[nodiscard]] nlohmann::json point_json(const SearchSpec& spec, const Candidate& c);

/// A stable id for a run: 16 hex digits of a 64-bit FNV-1a hash of the resolved scenario JSON (gait
/// parameters, world, duration, seed). The same scenario always has the same id, whatever the search it
/// appears in.
[[nodiscard]] std::string run_id(const engine::Scenario& scenario);

}  // namespace gaitsweep::search
