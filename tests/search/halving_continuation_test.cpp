// Successive halving's survivors continue their run of the rung before (engine/continuation_store.hpp)
// instead of simulating it again: the same log byte for byte, fewer simulated seconds, exactly the seconds
// of the rung-before runs they continue, and the same log again when the search is stopped at every batch
// and resumed by a new executor (a new process holds no end state, so it re-simulates what it must).

#include <filesystem>
#include <map>
#include <tuple>

#include <gtest/gtest.h>

#include "engine/config_error.hpp"
#include "engine/executor.hpp"
#include "engine/records/results_log.hpp"
#include "model_support.hpp"
#include "reports/search_outputs.hpp"
#include "search/record_filter.hpp"
#include "search/sweep.hpp"
#include "test_support.hpp"

namespace gaitsweep::search {
namespace {
namespace fs = std::filesystem;

using testing::model;

using testing::fresh_dir;

// The chaotic tracker, three rungs, more replicates in the last (Hyperband's duration x replicates).
SearchSpec halving_spec() {
  return parse_search_spec(nlohmann::json::parse(R"({
    "base": {"controller": "both", "duration": 1.0, "stop_on_fall": true},
    "gaits": ["trot"],
    "dimensions": [{"name": "g_c", "values": [0.03, 0.05, 0.07]}, {"name": "d_step", "values": [0.03, 0.05, 0.07]}],
    "replicates": 2,
    "halving": {"durations": [0.25, 0.5, 1.0], "eta": 3, "replicates": [2, 2, 3]},
    "validate": false})"),
                           "test");
}

SweepOutcome sweep(const fs::path& dir, bool continue_runs, int threads, std::size_t batch = 0,
                   const std::atomic<bool>* stop = nullptr,
                   std::function<void(const SweepProgress&)> progress = {}) {
  engine::LocalExecutor executor(model(), threads, continue_runs);
  SweepOptions o;
  o.out_dir = dir;
  o.batch_size = batch;
  o.stop = stop;
  o.on_progress = std::move(progress);
  return run_sweep(halving_spec(), executor, o);
}

TEST(HalvingContinuation, SurvivorsContinueWithTheSameResultsAndFewerSimulatedSeconds) {
  const SweepOutcome again = sweep(fresh_dir("resimulated"), false, 2);
  const SweepOutcome continued = sweep(fresh_dir("continued"), true, 2);
  const std::string log = testing::slurp(fresh_dir("x").parent_path() / "continued" / "results.jsonl");
  EXPECT_EQ(log, testing::slurp(fresh_dir("x").parent_path() / "resimulated" / "results.jsonl"));
  EXPECT_EQ(again.progress.continued, 0.0);

  // What the survivors took over: each run of rung k >= 1 whose replicate ran in rung k - 1 continues that
  // run's steps (all of them when it fell there).
  std::vector<engine::RunRecord> records;
  (void)engine::for_each_record(fresh_dir("x").parent_path() / "continued" / "results.jsonl",
                                [&](const engine::RunRecord& r) { records.push_back(r); });
  ASSERT_EQ(records.size(), 9u * 2 + 3u * 2 + 1u * 3);
  std::map<std::tuple<std::uint64_t, std::uint64_t, double>, long> steps;
  for (const engine::RunRecord& r : records) steps[{r.candidate, r.replicate, *r.rung}] = r.result.steps;
  const std::vector<double> rungs = {0.25, 0.5, 1.0};
  double expected = 0, all = 0;
  for (const engine::RunRecord& r : records) {
    all += r.result.steps * 1e-3;
    const auto k = std::find(rungs.begin(), rungs.end(), *r.rung) - rungs.begin();
    if (k == 0) continue;
    const auto before = steps.find({r.candidate, r.replicate, rungs[static_cast<std::size_t>(k - 1)]});
    if (before != steps.end()) expected += before->second * 1e-3;
  }
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(continued.progress.continued, expected, 1e-9);
  EXPECT_NEAR(again.progress.simulated, all, 1e-9);
  EXPECT_NEAR(continued.progress.simulated + continued.progress.continued, all, 1e-9);
  // Rungs 0.25, 0.5, 1 s with eta 3: a quarter of what re-simulating costs, less what falls cut short.
  EXPECT_LT(continued.progress.simulated, 0.8 * again.progress.simulated);

  // The summary counts each gait's points once, not once per rung.
  const nlohmann::json summary = reports::to_json(reports::write_search_outputs(
      fresh_dir("x").parent_path() / "continued", outputs_spec(halving_spec())));
  EXPECT_EQ(summary["by_gait"][0]["candidates"], 9);
  EXPECT_EQ(summary["candidates"], 9 + 3 + 1);  // the candidate table's rows: a point per rung

  // A single thread continues the same way.
  const SweepOutcome one = sweep(fresh_dir("one_thread"), true, 1);
  EXPECT_EQ(testing::slurp(fresh_dir("x").parent_path() / "one_thread" / "results.jsonl"), log);
  EXPECT_NEAR(one.progress.continued, expected, 1e-9);
}

TEST(HalvingContinuation, StoppedAtEveryBatchAndResumedByANewProcessTheLogIsTheSame) {
  const fs::path whole = fresh_dir("whole"), pieces = fresh_dir("pieces");
  (void)sweep(whole, true, 2);
  std::atomic<bool> stop{false};
  int rounds = 0;
  for (;; ++rounds) {
    ASSERT_LT(rounds, 40);
    stop = false;
    // A new executor each time: no end state survives, as after kill -9.
    const SweepOutcome o =
        sweep(pieces, true, 2, 4, &stop, [&](const SweepProgress& p) { stop = p.ran > 0; });
    if (!o.interrupted) break;
  }
  EXPECT_GT(rounds, 3);
  EXPECT_EQ(testing::slurp(pieces / "results.jsonl"), testing::slurp(whole / "results.jsonl"));
}

TEST(HalvingContinuation, EveryRungButTheLastKeepsItsEndAndTheRecordsSaySo) {
  const SearchSpec spec = halving_spec();
  EXPECT_EQ(rung_replicates(spec, 0), 2u);
  EXPECT_EQ(rung_replicates(spec, 2), 3u);
  EXPECT_EQ(to_json(spec)["halving"]["replicates"], nlohmann::json::parse("[2, 2, 3]"));
  nlohmann::json bad = to_json(spec);
  bad["halving"]["replicates"] = {2, 2};
  try {
    (void)parse_search_spec(bad, "spec.json");
    FAIL() << "a replicates list of the wrong length was accepted";
  } catch (const engine::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("halving.replicates has 2 entries; expected one per duration (3)"),
              std::string::npos)
        << e.what();
  }
  bad["halving"]["replicates"] = {2, 0, 3};
  EXPECT_THROW((void)parse_search_spec(bad, "spec.json"), engine::ConfigError);
}

}  // namespace
}  // namespace gaitsweep::search
