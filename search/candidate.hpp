#pragma once
// A point of the search space and the scenario it stands for.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/candidate_table.hpp"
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
  /// The gait's incumbent (incumbent_scenario): its own parameters, no dimension set; values are the
  /// incumbent's coordinates, for the record.
  bool incumbent = false;
};

/// The candidate's scenario: the gait's base scenario (base_scenario(spec, c.gait_index), or the incumbent's
/// for an incumbent, whose dimensions stay its own) with every dimension set, its replicate's CPG start and
/// world draws (spec.vary; with per-point starts, its CPG start is the point's own), its rung's duration. A
/// fresh replicate (engine::kFreshReplicates on) draws the same world for every point, so the validation's
/// contenders are compared on paired runs. A halving rung's scenario lists the earlier rungs' durations as
/// its checkpoints, its own among them unless it is the last, so a survivor continues its previous rung's run
/// (engine/continuation_store.hpp).
[[nodiscard]] engine::Scenario scenario_for(const SearchSpec& spec, const engine::Scenario& gait_base,
                                            const Candidate& c);

/// With "starts": "per_point", the first CPG start of a point (its replicate k starts at this + k): drawn
/// from the point's gait and coordinates and the search's seed, in [1, kPointStarts], so the same point has
/// the same starts whichever stage asks for it, and no search start reaches the fresh replicates'.
inline constexpr std::uint64_t kPointStarts = 400'000;
[[nodiscard]] std::uint64_t point_start(const SearchSpec& spec, const Candidate& c);

/// The candidate (replicate 0) of a row of the candidate table: its gait, point id and coordinates (numbers,
/// or the index of a choice dimension's label). Throws ConfigError when the row lacks a dimension.
[[nodiscard]] Candidate candidate_of_row(const SearchSpec& spec, const engine::CandidateRow& row);

/// The coordinates of a scenario in the spec's dimensions (the incumbent's values).
[[nodiscard]] std::vector<double> coordinates_of(const SearchSpec& spec, const engine::Scenario& s);

/// {"g_c": 0.05, ...} in dimension order.
[[nodiscard]] nlohmann::json point_json(const SearchSpec& spec, const Candidate& c);

/// A stable id for a run: 16 hex digits of a 64-bit FNV-1a hash of the resolved scenario JSON (gait
/// parameters, world, duration, seed). The same scenario always has the same id, whatever the search it
/// appears in.
[[nodiscard]] std::string run_id(const engine::Scenario& scenario);
/// The id of an incumbent's run of `scenario` (the validation's hand-tuned preset): another hash of the same
/// text, so that a search point identical to the preset never takes the incumbent's runs for its own (both
/// run, with the same result, and the log holds each under its own candidate).
[[nodiscard]] std::string incumbent_run_id(const engine::Scenario& scenario);

}  // namespace gaitsweep::search
