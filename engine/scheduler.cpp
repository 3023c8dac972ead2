#include "engine/scheduler.hpp"

#include <chrono>
#include <exception>

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "engine/run.hpp"
#include "engine/world_cache.hpp"

namespace gaitsweep::engine {

Scheduler::Scheduler(int threads, bool continue_runs)
    : threads_(threads > 0 ? threads : tbb::info::default_concurrency()),
      arena_(threads_),
      continue_runs_(continue_runs) {}

void Scheduler::for_each(std::size_t n, const std::function<void(std::size_t)>& body) const {
  arena_.execute([&] {
    // One index per task: runs differ in length (falls stop early), so let TBB balance them one by one.
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
        },
        tbb::simple_partitioner());
  });
}

std::vector<RunResult> Scheduler::run_batch(const sim::A1Model& model, const std::vector<Scenario>& scenarios,
                                            const std::atomic<bool>* stop, std::vector<bool>* ran,
                                            std::vector<double>* seconds) {
  std::vector<RunResult> results(scenarios.size());
  std::vector<char> done(scenarios.size(), 0);
  if (seconds) seconds->assign(scenarios.size(), 0.0);
  for_each(scenarios.size(), [&](std::size_t i) {
    if (stop && stop->load(std::memory_order_relaxed)) return;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      results[i] = continue_runs_ ? run_continuing(model, scenarios[i], caches_.local(), continuations_)
                                  : run_scenario(model, scenarios[i], nullptr, &caches_.local());
    } catch (const std::exception& e) {  // one exception must not cancel the whole sweep
      results[i] = failed_run(e.what());
    }
    done[i] = 1;
    if (seconds) (*seconds)[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  });
  if (ran) ran->assign(done.begin(), done.end());
  return results;
}

}  // namespace gaitsweep::engine
