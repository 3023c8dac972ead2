#include "engine/executor.hpp"

namespace gaitsweep::engine {

LocalExecutor::LocalExecutor(const sim::A1Model& model, int threads, bool continue_runs)
    : model_(model), scheduler_(threads, continue_runs) {}

std::vector<std::optional<RunResult>> LocalExecutor::run(const std::vector<Scenario>& batch,
                                                         const std::atomic<bool>* stop) {
  std::vector<bool> ran;
  std::vector<RunResult> results = scheduler_.run_batch(model_, batch, stop, &ran);
  std::vector<std::optional<RunResult>> out(batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i)
    if (ran[i]) out[i] = std::move(results[i]);
  return out;
}

}  // namespace gaitsweep::engine
