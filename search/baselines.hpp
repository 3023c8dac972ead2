#pragma once
// A search's answer, checked: each gait's best candidate and named presets (the seed's hand-tuned sets, say)
// re-run under the search's base with fresh replicates (CPG starts no search run used), so the comparison
// is free of the winner's curse of picking the best of many noisy scores.

#include <optional>
#include <string>
#include <vector>

#include "engine/records/candidate_table.hpp"
#include "engine/records/replicate_stats.hpp"
#include "engine/records/validation.hpp"
#include "search/search_spec.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::search {

struct Evaluated {
  std::size_t gait_index = 0;
  std::string label;   ///< "best candidate <id>" or the preset's name
  bool found = false;  ///< the search's pick (else a baseline preset)
  engine::ReplicateStats stats;
  double v_base_mean = 0;
};

/// For every gait: its best candidate (if any) and every preset of `baselines`, each run `replicates` times
/// under the spec's base (the preset's own parameters for a baseline). A name without '/' is the gait's own
/// variant ("hand": trot/hand for trot/grid-best). Throws ConfigError for an unknown preset.
[[nodiscard]] std::vector<Evaluated> evaluate_against_baselines(
    const sim::A1Model& model, const SearchSpec& spec,
    const std::vector<std::optional<engine::CandidateRow>>& best, const std::vector<std::string>& baselines,
    std::uint64_t replicates, int threads);

}  // namespace gaitsweep::search
