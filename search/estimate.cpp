#include "search/estimate.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

#include "engine/executor.hpp"
#include "engine/results_log.hpp"
#include "search/candidate.hpp"
#include "search/sampler.hpp"
#include "search/sweep.hpp"

namespace gaitsweep::search {

SearchEstimate estimate_search(const sim::A1Model& model, const SearchSpec& spec, const Shard& shard,
                               const std::filesystem::path& out_dir, int threads) {
  SearchEstimate e;
  e.runs = shard_runs(spec, shard);
  e.per_gait = spec.runs_per_gait();
  engine::LocalExecutor executor(model, threads);
  e.threads = executor.workers();
  const engine::Scenario base = base_scenario(spec, 0);
  e.run_duration = base.duration;
  (void)engine::for_each_record(out_dir / "results.jsonl", [&](const engine::RunRecord&) { ++e.done; });
  e.remaining = e.runs && *e.runs > e.done ? *e.runs - e.done : 0;

  // Calibration: a sample spread evenly over the space (every k-th candidate), run as the search runs them
  // (stop_on_fall as the spec says, settled worlds reused), so falls and their early ends count.
  // (An adaptive search: its first asks, which do not depend on any result.)
  const std::uint64_t total = spec.total_runs().value_or(4 * static_cast<std::uint64_t>(e.threads));
  const std::uint64_t n = std::min<std::uint64_t>(total, 4 * static_cast<std::uint64_t>(e.threads));
  std::unique_ptr<Sampler> sampler = make_sampler(spec);
  std::vector<engine::Scenario> sample;
  const std::uint64_t stride = n ? std::max<std::uint64_t>(1, total / n) : 1;
  for (std::uint64_t i = 0; sample.size() < n; ++i) {
    const std::optional<Candidate> c = sampler->ask();
    if (!c) break;
    if (i % stride != 0) continue;
    sample.push_back(scenario_for(spec, base_scenario(spec, c->gait_index), *c));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::optional<engine::RunResult>> results = executor.run(sample, nullptr);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double steps = 0, fallen = 0;
  for (const std::optional<engine::RunResult>& r : results) {
    steps += static_cast<double>(r->steps);
    fallen += r->fallen_eq18 || r->fallen ? 1 : 0;
  }
  e.calibration_runs = results.size();
  e.fall_fraction = results.empty() ? 0 : fallen / static_cast<double>(results.size());
  e.mean_steps = results.empty() ? 0 : steps / static_cast<double>(results.size());
  e.steps_per_second = wall > 0 ? steps / wall / e.threads : 0;  // per thread, settling amortised in
  e.seconds = e.steps_per_second > 0
                  ? static_cast<double>(e.remaining) * e.mean_steps / (e.steps_per_second * e.threads)
                  : 0;
  return e;
}

}  // namespace gaitsweep::search
