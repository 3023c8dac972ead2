#pragma once
// Whether a folder's search is finished, from its log alone: the sampler is replayed against the logged
// runs (asked, found in the log by run id, told), as a resume would, without simulating anything. Reports
// of an interrupted search (a validation cut short) must not give verdicts it cannot back.

#include <filesystem>

#include "search/search_spec.hpp"

namespace gaitsweep::search {

/// True when every run the (unsharded) search would make is in `log`: the sampler ends exhausted. False at
/// the first run it would ask that the log does not hold.
[[nodiscard]] bool search_finished(const SearchSpec& spec, const std::filesystem::path& log);

}  // namespace gaitsweep::search
