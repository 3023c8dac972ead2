#pragma once
// A point of the search space and the scenario it stands for.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/scenario.hpp"
#include "search/search_spec.hpp"

namespace gaitsweep::search {

/// One run a sampler asks for: a point of the space, which replicate of it, at which fidelity.
struct Candidate {
  std::uint64_t index = 0;      ///< the run's position in the search's order (increasing as asked)
  std::uint64_t point_id = 0;   ///< which point of the space; its replicates and rungs share it
  std::size_t gait_index = 0;   ///< into SearchSpec::gaits
  std::vector<double> values;   ///< one per SearchSpec::dimensions
  std::uint64_t replicate = 0;  ///< independent CPG start (and world draw, per the spec's vary block)
  std::optional<double> rung;   ///< a shorter duration (successive halving) [s], else the base's
};

/// The candidate's scenario: the gait's base scenario (base_scenario(spec, c.gait_index)) with every
/// dimension set, its replicate's CPG start and world draws (spec.vary), its rung's duration.
[[nodiscard]] engine::Scenario scenario_for(const SearchSpec& spec, const engine::Scenario& gait_base,
                                            const Candidate& c);

/// {"g_c": 0.05, ...} in dimension order.
[[nodiscard]] nlohmann::json point_json(const SearchSpec& spec, const Candidate& c);

/// A stable id for a run: 16 hex digits of a 64-bit FNV-1a hash of the resolved scenario JSON (gait
/// parameters, world, duration, seed). The same scenario always has the same id, whatever the search it
/// appears in.
[[nodiscard]] std::string run_id(const engine::Scenario& scenario);

}  // namespace gaitsweep::search
