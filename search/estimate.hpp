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
  double steps_per_second = 0;  ///< per busy thread: the sample's steps over its runs' summed wall times
  int threads = 1;
  double run_duration = 0;           ///< simulated seconds per run (unless it falls) [s]
  std::size_t calibration_runs = 0;  ///< candidates of the sample
  double fall_fraction = 0;          ///< of the sample that fell
  double mean_steps = 0;  ///< simulated steps per run of the sample (falls end early with stop_on_fall)
  double seconds = 0;     ///< estimated wall time of what remains [s]
};

/// Runs a calibration sample of 16 candidates per thread spread evenly over the space, exactly as the search
/// would (falls stop runs early when the spec says stop_on_fall), timing each run on its thread, and counts
/// what `out_dir` holds.
[[nodiscard]] SearchEstimate estimate_search(const sim::A1Model& model, const SearchSpec& spec,
                                             const Shard& shard, const std::filesystem::path& out_dir,
                                             int threads);

}  // namespace gaitsweep::search
