#pragma once
// The job scheduler: fans runs over a fixed number of threads (a oneTBB task_arena, so the cap holds for this
// sweep only, with no global state). Each run gets its world inside its task. What the threads share is named
// and owned here: the continuation store (the end states a run leaves for its survivor on the next rung,
// engine/continuation_store.hpp: locked, each entry taken once), and through the model the self-collision
// verdicts its worlds judge (sim/self_collision.hpp: atomics, one proof at a time under its lock, verdicts
// that do not depend on the order). Each thread keeps its settled worlds (WorldCache) for the scheduler's
// lifetime, so batch after batch (and chunk after chunk on an MPI worker) starts from a snapshot instead of
// settling again; a reused world runs bit for bit like a fresh one.

#include <atomic>
#include <functional>
#include <vector>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/task_arena.h>

#include "engine/continuation_store.hpp"
#include "engine/run_result.hpp"
#include "engine/scenario.hpp"
#include "engine/world_cache.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::engine {

class Scheduler {
 public:
  /// threads <= 0 means every core. With `continue_runs`, a run that can continue another's end state does
  /// (engine/continuation_store.hpp): the same results, fewer simulated steps.
  explicit Scheduler(int threads = 0, bool continue_runs = true);

  [[nodiscard]] int threads() const { return threads_; }

  /// Calls body(i) for i in [0, n) on the scheduler's threads, one index per task (tasks differ in length).
  /// body must not throw.
  void for_each(std::size_t n, const std::function<void(std::size_t)>& body) const;

  /// Runs every scenario and returns results[i] for scenarios[i], whatever the thread count or finishing
  /// order. A run that throws is recorded as failed with the exception text; the others go on. When `stop`
  /// becomes true, runs not yet started are skipped and their slots left empty (ran[i] == false).
  /// One batch at a time per scheduler. `seconds`, when given, receives each run's wall time on its thread.
  [[nodiscard]] std::vector<RunResult> run_batch(const sim::A1Model& model,
                                                 const std::vector<Scenario>& scenarios,
                                                 const std::atomic<bool>* stop = nullptr,
                                                 std::vector<bool>* ran = nullptr,
                                                 std::vector<double>* seconds = nullptr);

 private:
  int threads_;
  mutable tbb::task_arena arena_;                       ///< made once: the cap on this scheduler's threads
  tbb::enumerable_thread_specific<WorldCache> caches_;  ///< per thread, across batches
  bool continue_runs_;
  ContinuationStore continuations_;  ///< shared by the threads, across batches
};

}  // namespace gaitsweep::engine
