#pragma once
// Joining the folders of a sharded search into one, as if it had run unsharded.

#include <filesystem>
#include <vector>

namespace gaitsweep::search {

/// Checks that every folder holds the same specification, that no run is duplicated and none of the search's
/// is missing, then writes out/search.json and out/results.jsonl (sorted by candidate index). Shards run no
/// validation stage; `gaitsweep search` on the merged folder runs it (the search's runs are all found there).
/// Throws ConfigError naming the problem. Returns the number of runs.
std::uint64_t merge_searches(const std::vector<std::filesystem::path>& dirs,
                             const std::filesystem::path& out);

}  // namespace gaitsweep::search
