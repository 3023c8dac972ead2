#include "search/estimate.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

#include "engine/results_log.hpp"
#include "engine/run.hpp"
#include "engine/scheduler.hpp"
#include "search/candidate.hpp"
#include "search/sampler.hpp"
#include "search/sweep.hpp"

namespace gaitsweep::search {
namespace {

// Single-thread steps per second of the space's first candidate over one simulated second (settling
// included), best of two so that the first run's warm-up does not count.
double calibrate(const sim::A1Model& model, const SearchSpec& spec) {
  std::unique_ptr<Sampler> sampler = make_sampler(spec);
  const Candidate c = *sampler->ask();
  engine::Scenario s = scenario_for(spec, base_scenario(spec, c.gait_index), c);
  s.duration = 1.0;
  s.stop_on_fall = false;
  double best = 0;
  for (int i = 0; i < 2; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const engine::RunResult r = engine::run_scenario(model, s);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::max(best, (r.steps + 1000.0) / wall);
  }
  return best;
}

}  // namespace

SearchEstimate estimate_search(const sim::A1Model& model, const SearchSpec& spec, const Shard& shard,
                               const std::filesystem::path& out_dir, int threads) {
  SearchEstimate e;
  e.runs = shard_runs(spec, shard);
  e.per_gait = spec.runs_per_gait();
  e.threads = engine::Scheduler(threads).threads();
  const engine::Scenario base = base_scenario(spec, 0);
  e.run_duration = base.duration;
  (void)engine::for_each_record(out_dir / "results.jsonl", [&](const engine::RunRecord&) { ++e.done; });
  e.remaining = e.runs && *e.runs > e.done ? *e.runs - e.done : 0;
  e.steps_per_second = calibrate(model, spec);
  const double efficiency = 0.95;
  const double steps_per_run = 1000.0 + base.duration / base.dt;
  e.seconds =
      static_cast<double>(e.remaining) * steps_per_run / (e.steps_per_second * e.threads * efficiency);
  return e;
}

}  // namespace gaitsweep::search
