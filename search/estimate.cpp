#include "search/estimate.hpp"

#include <algorithm>
#include <memory>

#include "engine/records/results_log.hpp"
#include "engine/scheduler.hpp"
#include "search/candidate.hpp"
#include "search/sampler.hpp"
#include "search/sweep.hpp"

namespace gaitsweep::search {

namespace {
constexpr std::uint64_t kCalibrationRunsPerThread = 16;
}  // namespace

SearchEstimate estimate_search(const sim::A1Model& model, const SearchSpec& spec, const Shard& shard,
                               const std::filesystem::path& out_dir, int threads) {
  SearchEstimate e;
  e.runs = shard_runs(spec, shard);
  e.per_gait = spec.runs_per_gait();
  engine::Scheduler scheduler(threads);
  e.threads = scheduler.threads();
  const engine::Scenario base = base_scenario(spec, 0);
  e.run_duration = base.duration;
  (void)engine::for_each_record(out_dir / "results.jsonl", [&](const engine::RunRecord&) { ++e.done; });
  e.remaining = e.runs && *e.runs > e.done ? *e.runs - e.done : 0;

  // Calibration: a sample spread evenly over the space (every k-th candidate), run as the search runs them
  // (stop_on_fall as the spec says, each thread's settled worlds reused), so falls and their early ends
  // count. (An adaptive search: its first asks, which do not depend on any result.)
  const std::uint64_t total =
      spec.total_runs().value_or(kCalibrationRunsPerThread * static_cast<std::uint64_t>(e.threads));
  const std::uint64_t n =
      std::min<std::uint64_t>(total, kCalibrationRunsPerThread * static_cast<std::uint64_t>(e.threads));
  // A fixed sequence is read at its positions k * stride (O(n), whatever the run count); an adaptive one
  // gives its first n asks.
  std::unique_ptr<Sampler> sampler = make_sampler(spec);
  const auto* fixed = dynamic_cast<const IndexedSampler*>(sampler.get());
  std::vector<engine::Scenario> sample;
  const std::uint64_t stride = n ? std::max<std::uint64_t>(1, total / n) : 1;
  for (std::uint64_t k = 0; sample.size() < n; ++k) {
    const std::optional<Candidate> c =
        fixed ? (k * stride < fixed->count() ? std::optional<Candidate>(fixed->at(k * stride)) : std::nullopt)
              : sampler->ask();
    if (!c) break;
    sample.push_back(scenario_for(spec, base_scenario(spec, c->gait_index), *c));
  }
  // Each run is timed on its own thread, while the other threads run theirs: a long search keeps every
  // thread busy, so the rate per busy thread is what it will see. The sample's wall time would also count
  // the threads left idle at its end waiting for the last run: with 4 runs per thread, that made the seed
  // grid's estimate 1.5 times what a 1/2000 shard of it then took.
  std::vector<double> seconds;
  const std::vector<engine::RunResult> results =
      scheduler.run_batch(model, sample, nullptr, nullptr, &seconds);
  double steps = 0, fallen = 0, busy = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    steps += static_cast<double>(results[i].steps);
    fallen += results[i].fallen_eq18 || results[i].fallen ? 1 : 0;
    busy += seconds[i];
  }
  e.calibration_runs = results.size();
  e.fall_fraction = results.empty() ? 0 : fallen / static_cast<double>(results.size());
  e.mean_steps = results.empty() ? 0 : steps / static_cast<double>(results.size());
  e.steps_per_second = busy > 0 ? steps / busy : 0;  // per busy thread, each thread's first settle counted in
  e.seconds = e.steps_per_second > 0
                  ? static_cast<double>(e.remaining) * e.mean_steps / (e.steps_per_second * e.threads)
                  : 0;
  return e;
}

}  // namespace gaitsweep::search
