#pragma once
// How long a search will take here: `gaitsweep search --dry-run`.

#include <cstdint>
#include <filesystem>
#include <optional>

#include "search/search_spec.hpp"
#include "search/shard.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::search {

struct SearchEstimate {
  std::optional<std::uint64_t> runs;      ///< runs of the shard, when the sampler knows
  std::optional<std::uint64_t> per_gait;  ///< runs per gait
  std::uint64_t done = 0;                 ///< already in the folder's log
  std::uint64_t remaining = 0;
  double steps_per_second = 0;  ///< one thread, the space's first candidate, settling included
  int threads = 1;
  double run_duration = 0;  ///< simulated seconds per run [s]
  double seconds = 0;       ///< wall time at most, every run lasting its full duration [s]
};

/// Calibrates on the first candidate (1 simulated second, best of two) and counts what `out_dir` holds.
[[nodiscard]] SearchEstimate estimate_search(const sim::A1Model& model, const SearchSpec& spec,
                                             const Shard& shard, const std::filesystem::path& out_dir,
                                             int threads);

}  // namespace gaitsweep::search
