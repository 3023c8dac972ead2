#pragma once
// A sweep: the engine's loop over a search space. It asks the sampler for a batch, runs the batch on the
// scheduler, appends the results to DIR/results.jsonl in candidate order, tells the sampler, and repeats.
// Killed at any moment, the same call on the same folder resumes: finished run ids are skipped, a torn last
// line is ignored.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "search/search_spec.hpp"
#include "search/shard.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::search {

struct SweepProgress {
  std::uint64_t done = 0;                   ///< runs of this shard finished so far (resumed ones included)
  std::uint64_t total = 0;                  ///< runs of this shard
  std::uint64_t resumed = 0;                ///< found finished in the log at start
  double elapsed = 0.0;                     ///< wall seconds since the start
  std::uint64_t ran = 0;                    ///< runs executed by this process
  std::vector<std::optional<double>> best;  ///< best objective so far per gait (this process and the log)
};

struct SweepOptions {
  std::filesystem::path out_dir;
  int threads = 0;  ///< 0 = every core
  Shard shard;
  std::size_t batch_size = 0;                             ///< 0 = 32 runs per thread
  const std::atomic<bool>* stop = nullptr;                ///< set (e.g. by SIGINT) to stop dispatching
  std::function<void(const SweepProgress&)> on_progress;  ///< after every batch
};

struct SweepOutcome {
  SweepProgress progress;
  bool interrupted = false;
  int torn_lines = 0;  ///< torn lines found in the log at start
};

/// Runs (or resumes) the sweep. Throws ConfigError if out_dir holds a different specification or shard.
[[nodiscard]] SweepOutcome run_sweep(const sim::A1Model& model, const SearchSpec& spec,
                                     const SweepOptions& options);

/// The search.json document of a sweep (what resume compares: spec and shard).
[[nodiscard]] nlohmann::json search_record(const SearchSpec& spec, const Shard& shard, int threads);

/// The runs of `spec` that a shard owns.
[[nodiscard]] std::uint64_t shard_runs(const SearchSpec& spec, const Shard& shard);

}  // namespace gaitsweep::search
