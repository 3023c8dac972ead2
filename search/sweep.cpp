#include "search/sweep.hpp"

#include <chrono>

#include "engine/config_error.hpp"
#include "engine/records/run_record.hpp"
#include "search/batch_builder.hpp"
#include "search/record_filter.hpp"
#include "search/sampler.hpp"
#include "search/search_folder.hpp"

namespace gaitsweep::search {

SweepOutcome run_sweep(const sim::A1Model& model, const SearchSpec& spec, const SweepOptions& opt) {
  engine::LocalExecutor executor(model, opt.threads, opt.continue_runs);
  return run_sweep(spec, executor, opt);
}

SweepOutcome run_sweep(const SearchSpec& spec, engine::Executor& executor, const SweepOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  // A shard runs the search alone: the validation stage needs every shard's results (run the unsharded
  // search on the merged folder to validate).
  std::unique_ptr<Sampler> sampler = opt.sampler           ? opt.sampler(spec)
                                     : opt.shard.count > 1 ? make_search_stage(spec)
                                                           : make_sampler(spec);
  if (sampler->adaptive() && opt.shard.count > 1)
    throw engine::ConfigError("--shard " + opt.shard.to_string() +
                              ": this sampler adapts to every result, so its search cannot be split into "
                              "independent shards; run it in one process (--shard 0/1)");
  SearchFolder folder(opt.out_dir, spec, opt.shard, executor.workers(), sampler->adaptive());
  SweepOutcome outcome;
  SweepProgress& p = outcome.progress;
  p.total = shard_runs(spec, opt.shard);
  p.best.assign(spec.gaits.size(), std::nullopt);
  engine::BestPerGait best(spec.gaits.size());
  auto note = [&](const engine::RunRecord& r) {
    best.offer(r);
    if (r.gait_index < spec.gaits.size() && best.best(r.gait_index))
      p.best[r.gait_index] = best.best(r.gait_index)->result.objective;
  };
  // The spec's own sampler: every line must be one it could have written (search/record_filter.hpp); a
  // sampler given from outside (a test's) is not checked.
  const engine::LogScan scan =
      folder.replay(note, opt.sampler ? engine::RecordFilter{} : record_filter(spec));
  outcome.torn_lines = scan.torn;
  outcome.rejected = scan.rejected;

  BatchBuilder batches(spec, *sampler, opt.shard,
                       opt.batch_size ? opt.batch_size : 32 * static_cast<std::size_t>(executor.workers()));
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  for (Batch batch = batches.next(folder); !batch.empty(); batch = batches.next(folder)) {
    for (const BatchEntry& e : batch.entries) {
      p.done += e.from_log ? 1 : 0;
      p.resumed += e.from_log ? 1 : 0;
    }
    if (opt.stop && opt.stop->load()) {
      outcome.interrupted = true;
      break;
    }
    const std::vector<engine::Scenario> scenarios = batch.scenarios();
    std::vector<std::optional<engine::RunResult>> results = executor.run(scenarios, opt.stop);
    for (std::size_t i = 0; i < results.size(); ++i)
      if (results[i]) {
        p.simulated += static_cast<double>(results[i]->steps - results[i]->continued_steps) * scenarios[i].dt;
        p.continued += static_cast<double>(results[i]->continued_steps) * scenarios[i].dt;
      }
    const std::vector<engine::RunRecord> fresh =
        batches.complete(batch, std::move(results), &outcome.interrupted);
    folder.append(fresh);
    for (const engine::RunRecord& r : fresh) note(r);
    for (const BatchEntry& e : batch.entries) p.done += (e.same_as && e.record) ? 1 : 0;
    p.done += fresh.size();
    p.ran += fresh.size();
    p.elapsed = seconds();
    if (opt.on_progress) opt.on_progress(p);
    if (outcome.interrupted) break;
    // Tell in candidate order, logged and new alike: the sequence an uninterrupted search tells.
    if (sampler->adaptive())
      for (const BatchEntry& e : batch.entries) sampler->tell(e.candidate, *e.record);
  }
  p.elapsed = seconds();
  return outcome;
}

}  // namespace gaitsweep::search
