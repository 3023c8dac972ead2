#pragma once
// A sweep: the engine's loop over a search space, joining a sampler (search/sampler.hpp), the folder that
// stores the search (search/search_folder.hpp) and an executor: the batch builder (search/batch_builder.hpp)
// turns the sampler's asks into runs, the executor runs them, the folder appends their records to
// DIR/results.jsonl in candidate order, the sampler is told them, and it repeats.
// Killed at any moment, the same call on the same folder resumes: the sampler is asked again from the start,
// candidates whose run is in the log are told their logged record instead of running, the rest run; a torn
// last line is ignored.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/executor.hpp"
#include "search/search_folder.hpp"
#include "search/search_spec.hpp"
#include "search/shard.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::search {

struct SweepProgress {
  std::uint64_t done = 0;              ///< runs of this shard finished so far (resumed ones included)
  std::optional<std::uint64_t> total;  ///< runs of this shard, when the sampler knows
  std::uint64_t resumed = 0;           ///< found finished in the log
  double elapsed = 0.0;                ///< wall seconds since the start
  std::uint64_t ran = 0;               ///< runs executed by this process
  double simulated = 0.0;              ///< seconds of A1 time this process simulated
  /// Seconds of A1 time its runs took over from earlier runs' end states instead of simulating them again
  /// (halving's survivors, engine/continuation_store.hpp).
  double continued = 0.0;
  std::vector<std::optional<double>> best;  ///< best objective so far per gait (this process and the log)
};

struct SweepOptions {
  std::filesystem::path out_dir;
  int threads = 0;  ///< for run_sweep(model, ...): 0 = every core
  /// For run_sweep(model, ...): halving's survivors continue their previous rung's run (the same results;
  /// false re-simulates them from t = 0, for comparison).
  bool continue_runs = true;
  Shard shard;
  std::size_t batch_size = 0;                             ///< 0 = 32 runs per worker
  const std::atomic<bool>* stop = nullptr;                ///< set (e.g. by SIGINT) to stop dispatching
  std::function<void(const SweepProgress&)> on_progress;  ///< after every batch
  /// The sampler to use; empty: the one the specification names (make_sampler). Called once per sweep.
  std::function<std::unique_ptr<class Sampler>(const SearchSpec&)> sampler;
};

struct SweepOutcome {
  SweepProgress progress;
  bool interrupted = false;
  int torn_lines = 0;                 ///< torn lines found in the log at start
  std::vector<std::string> rejected;  ///< "FILE:LINE: why" for log lines that are not run records
};

/// Runs (or resumes) the sweep on an executor. Throws ConfigError if out_dir holds a different
/// specification or shard, or for a shard of an adaptive sampler.
[[nodiscard]] SweepOutcome run_sweep(const SearchSpec& spec, engine::Executor& executor,
                                     const SweepOptions& options);
/// The same on this machine's cores (options.threads).
[[nodiscard]] SweepOutcome run_sweep(const sim::A1Model& model, const SearchSpec& spec,
                                     const SweepOptions& options);

}  // namespace gaitsweep::search
