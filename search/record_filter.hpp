#pragma once
// Which lines of a results log belong to a search: a line from another search (appended by hand, or left by
// a different specification after search.json was removed) must never be counted or become a "best".

#include "engine/records/results_log.hpp"
#include "engine/records/search_outputs_spec.hpp"
#include "search/search_spec.hpp"

namespace gaitsweep::search {

/// For a fixed sampler (grid, random, with replicates): the line's index must be one of the spec's and its
/// run_id the one the spec gives that index. For an adaptive sampler (racing, halving, CMA-ES), whose runs
/// depend on results, the gait must be the spec's. The filter holds its own copy of `spec`.
[[nodiscard]] engine::RecordFilter record_filter(const SearchSpec& spec);

/// What the search folder's outputs (reports/search_outputs.hpp) are computed from: the spec's gaits,
/// dimensions and score, its filter, and whether it replicates points. `spec` must outlive it.
[[nodiscard]] engine::SearchOutputsSpec outputs_spec(const SearchSpec& spec);

}  // namespace gaitsweep::search
