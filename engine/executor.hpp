#pragma once
// Where the runs of a search execute. The sweep takes an Executor from outside: the local one fans runs over
// this machine's cores (engine/scheduler.hpp); tests use a synthetic one; an MPI executor can send them to
// other machines. An executor only runs what it is given: which runs, and in which order their results are
// logged and told, is the sweep's business.

#include <atomic>
#include <optional>
#include <vector>

#include "engine/run_result.hpp"
#include "engine/scenario.hpp"
#include "engine/scheduler.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::engine {

class Executor {
 public:
  virtual ~Executor() = default;
  /// Runs every scenario of the batch; results[i] is empty where `stop` left batch[i] unrun. A run that
  /// throws is a failed result with the exception's text. Results must not depend on the number of workers.
  [[nodiscard]] virtual std::vector<std::optional<RunResult>> run(const std::vector<Scenario>& batch,
                                                                  const std::atomic<bool>* stop) = 0;
  /// How many runs it executes at once (sizes the sweep's default batch).
  [[nodiscard]] virtual int workers() const = 0;
};

/// Runs on this machine's cores, one world per run.
class LocalExecutor final : public Executor {
 public:
  /// `model` must outlive the executor. threads <= 0 means every core. With `continue_runs`, a run continues
  /// an earlier one's end state where it can (engine/continuation_store.hpp; same results).
  LocalExecutor(const sim::A1Model& model, int threads, bool continue_runs = true);
  [[nodiscard]] std::vector<std::optional<RunResult>> run(const std::vector<Scenario>& batch,
                                                          const std::atomic<bool>* stop) override;
  [[nodiscard]] int workers() const override { return scheduler_.threads(); }

 private:
  const sim::A1Model& model_;
  Scheduler scheduler_;
};

}  // namespace gaitsweep::engine
