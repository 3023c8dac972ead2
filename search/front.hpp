#pragma once
// The answer of a multi-objective search (spec "objectives", "constraints", "front"): per gait, the Pareto
// front of the screen's points by their objectives' means, validated on fresh replicates. What a point's
// runs say (its estimate, its feasibility), which points the validation re-runs, and the front read back
// from a results log, with each point's status and the front's hypervolume.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/records/front.hpp"
#include "engine/records/run_record.hpp"
#include "search/pareto.hpp"
#include "search/search_spec.hpp"

namespace gaitsweep::search {

/// What one run gives a front: whether it fell (either rule) or failed, and per objective and per constraint
/// its metric (empty where the run did not measure it).
struct ObjectiveSample {
  bool fell = false;
  std::vector<std::optional<double>> objectives, constraints;
};
[[nodiscard]] ObjectiveSample objective_sample(const SearchSpec& spec, const engine::RunRecord& r);

/// A point's runs summarised (engine::FrontEstimate): objective means over the runs that did not fall, the
/// constraints on those means and on the fall rate.
[[nodiscard]] engine::FrontEstimate estimate_of(const SearchSpec& spec,
                                                const std::vector<ObjectiveSample>& runs);

/// The estimate as the front sorts it: every objective minimised (a maximised one negated), and its
/// violation.
[[nodiscard]] Evaluation evaluation_of(const SearchSpec& spec, const engine::FrontEstimate& e);

/// The hypervolume's reference point as the front sorts it (minimised: a maximised objective's reference
/// negated); none unless every objective states its reference.
[[nodiscard]] std::optional<std::vector<double>> reference_point(const SearchSpec& spec);

/// Of a gait's screened points (their estimates, in point order), the positions of those its front
/// validation re-runs: the feasible points no feasible point dominates, at most front.max_points of them (the
/// most crowded dropped one at a time, the later point first on a tie; each objective's extremes stay).
[[nodiscard]] std::vector<std::size_t> front_candidates(const SearchSpec& spec,
                                                        const std::vector<engine::FrontEstimate>& screen);

/// The front a multi-objective search's log holds: the screen's points and the validation's fresh runs
/// (engine::kFreshReplicates on) regrouped by gait and point, each validated point's status on the fresh
/// means at front.confidence, and the hypervolume of the validated feasible points.
[[nodiscard]] engine::Front front_of(const SearchSpec& spec, const std::vector<engine::RunRecord>& records);

/// front_of the records of DIR/results.jsonl that belong to the search (record_filter); the lines it refused
/// go to *rejected ("FILE:LINE: why").
[[nodiscard]] engine::Front read_front(const SearchSpec& spec, const std::filesystem::path& dir,
                                       std::vector<std::string>* rejected = nullptr);

}  // namespace gaitsweep::search
