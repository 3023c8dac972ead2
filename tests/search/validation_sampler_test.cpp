// The validation stage as a sampler: its race on fresh replicates, its budget, its hold-out.

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "engine/records/results_log.hpp"
#include "engine/records/validation.hpp"
#include "gaits/random.hpp"
#include "model_support.hpp"
#include "reports/results_csv.hpp"
#include "reports/search_outputs.hpp"
#include "search/candidate.hpp"
#include "search/merge.hpp"
#include "search/record_filter.hpp"
#include "search/sweep.hpp"
#include "test_support.hpp"

namespace gaitsweep::search {
namespace {
namespace fs = std::filesystem;
using engine::Contender;

using testing::fresh_dir;

using testing::model;

SearchSpec spec_of(const std::string& text) {
  return parse_search_spec(nlohmann::json::parse(text), "test");
}

// The fresh objectives of one point of gait 0, by replicate, read from the log by hand.
std::vector<double> fresh_objectives(const fs::path& dir, std::uint64_t point) {
  std::vector<std::pair<std::uint64_t, double>> runs;
  (void)engine::for_each_record(dir / "results.jsonl", [&](const engine::RunRecord& r) {
    if (r.gait_index == 0 && r.candidate == point && r.replicate >= engine::kFreshReplicates)
      runs.emplace_back(r.replicate, engine::replicate_objective(r));
  });
  std::sort(runs.begin(), runs.end());
  std::vector<double> out;
  for (const auto& [k, v] : runs) out.push_back(v);
  return out;
}

nlohmann::json outputs(const fs::path& dir, const SearchSpec& spec) {
  return reports::to_json(reports::write_search_outputs(dir, outputs_spec(spec)));
}

// In a real search: two points a hair apart race on the same starts (a chaotic tracker). Without futility the
// race doubles to its budget of 64; with it, it stops before (here at 32: on 16 the estimate, about 30, was
// still within the budget), undecided, and says about how many replicates would decide.
TEST(ValidationStage, FutilityStopsARaceTheBudgetCannotDecide) {
  const std::string keys =
      R"({"base": {"duration": 2.0, "controller": "both", "stop_on_fall": true}, "gaits": ["trot"],
    "dimensions": [{"name": "g_c", "values": [0.05, 0.05001]}],
    "validate": {"top": 2, "replicates": 16, "max_replicates": 64, "incumbent": false)";
  auto fresh_runs = [](const fs::path& dir) {
    std::map<std::uint64_t, int> runs;
    (void)engine::for_each_record(dir / "results.jsonl", [&](const engine::RunRecord& r) {
      if (engine::is_validation_run(r)) ++runs[r.candidate];
    });
    return runs;
  };
  SweepOptions o;
  o.out_dir = fresh_dir("futility");
  const SearchSpec spec = spec_of(keys + R"(, "futility": true}})");
  (void)run_sweep(model(), spec, o);
  const std::map<std::uint64_t, int> stopped = fresh_runs(o.out_dir);
  ASSERT_EQ(stopped.size(), 2u);
  const int n_stopped = stopped.begin()->second;
  EXPECT_LT(n_stopped, 64);
  for (const auto& [point, n] : stopped) EXPECT_EQ(n, n_stopped) << point;
  const nlohmann::json v = outputs(o.out_dir, spec)["by_gait"][0]["validation"];
  EXPECT_FALSE(v["decided"].get<bool>()) << v.dump(2);
  ASSERT_TRUE(v["runner_up"].is_object()) << v.dump(2);
  EXPECT_GT(v["runner_up"]["replicates_to_decide"].get<std::uint64_t>(), 128u) << v.dump(2);
  EXPECT_EQ(v["fresh_replicates"], n_stopped);

  SweepOptions full;
  full.out_dir = fresh_dir("no_futility");
  (void)run_sweep(model(), spec_of(keys + "}}"), full);
  for (const auto& [point, n] : fresh_runs(full.out_dir)) EXPECT_EQ(n, 64) << point;
}

TEST(ValidationStage, ThreadsAndInterruptionsDoNotChangeIt) {
  const SearchSpec spec = spec_of(R"({"base": {"duration": 1.0, "stop_on_fall": true}, "gaits": ["trot"],
    "dimensions": [{"name": "g_c", "values": [0.04, 0.05, 0.06]}],
    "validate": {"top": 2, "replicates": 3, "max_replicates": 6}})");
  SweepOptions whole;
  whole.out_dir = fresh_dir("whole");
  whole.threads = 1;
  const SweepOutcome w = run_sweep(model(), spec, whole);
  // The search's 3 runs, then its 2 best points and the incumbent on 3 fresh replicates each, 6 at most.
  std::map<std::uint64_t, int> fresh_runs;
  int searched = 0;
  (void)engine::for_each_record(whole.out_dir / "results.jsonl", [&](const engine::RunRecord& r) {
    if (engine::is_validation_run(r))
      ++fresh_runs[r.candidate];
    else
      ++searched;
  });
  EXPECT_EQ(searched, 3);
  ASSERT_EQ(fresh_runs.size(), 3u);
  EXPECT_EQ(fresh_runs.count(engine::incumbent_point(0)), 1u);
  for (const auto& [point, runs] : fresh_runs) {
    EXPECT_GE(runs, 3) << point;
    EXPECT_LE(runs, 6) << point;
  }
  EXPECT_EQ(w.progress.done, 3u + fresh_runs.begin()->second + std::next(fresh_runs.begin())->second +
                                 fresh_runs.rbegin()->second);
  const std::string reference = testing::slurp(whole.out_dir / "results.jsonl");

  SweepOptions cut;
  cut.out_dir = fresh_dir("cut");
  cut.threads = 2;
  cut.batch_size = 2;
  for (int stops = 0;; ++stops) {
    std::atomic<bool> stop{false};
    cut.stop = &stop;
    // Stopped once this process has run 3 (a batch and a half): at every stage of the search.
    cut.on_progress = [&](const SweepProgress& p) { stop = p.ran >= 3; };
    if (!run_sweep(model(), spec, cut).interrupted) {
      EXPECT_GE(stops, 5);  // stopped in the search and in the validation
      break;
    }
    ASSERT_LT(stops, 100);
  }
  EXPECT_EQ(testing::slurp(cut.out_dir / "results.jsonl"), reference);
}

TEST(ValidationStage, ThePresetStandsWhenNoPointBeatsIt) {
  // Short steps: every point walks slower than the hand-tuned trot (d_step 0.04).
  const SearchSpec spec = spec_of(R"({"base": {"duration": 2.0, "stop_on_fall": true}, "gaits": ["trot"],
    "dimensions": [{"name": "d_step", "values": [0.01, 0.015]}],
    "validate": {"top": 2, "replicates": 4, "max_replicates": 8}})");
  SweepOptions o;
  o.out_dir = fresh_dir("preset_stands");
  (void)run_sweep(model(), spec, o);
  const nlohmann::json v = outputs(o.out_dir, spec)["by_gait"][0]["validation"];
  ASSERT_TRUE(v.is_object()) << v;
  EXPECT_TRUE(v["preset_stands"].get<bool>()) << v.dump(2);
  EXPECT_EQ(v["verdict"], "the preset stands");
  const nlohmann::json& r = v["recommended"];
  EXPECT_TRUE(r["incumbent"].get<bool>());
  EXPECT_EQ(r["label"], "trot/hand (incumbent)");
  // The validated score is the fresh runs' mean, nothing of the search in it.
  const std::vector<double> fresh = fresh_objectives(o.out_dir, engine::incumbent_point(0));
  ASSERT_EQ(fresh.size(), r["runs"].get<std::size_t>());
  EXPECT_GE(fresh.size(), 4u);
  EXPECT_NEAR(r["mean"].get<double>(), engine::mean_interval(fresh, 0.95).mean, 1e-9);
  EXPECT_TRUE(r["search"].is_null());  // the incumbent is not a point of the search
  // The points it beat are out of the race, not listed as indistinguishable.
  EXPECT_TRUE(v["indistinguishable"].empty()) << v.dump(2);
}

TEST(ValidationStage, APointThatBeatsThePresetOnPairedRunsReplacesIt) {
  // The hand-tuned trot with longer steps runs faster in 2 s.
  const SearchSpec spec = spec_of(R"({"base": {"duration": 2.0, "stop_on_fall": true}, "gaits": ["trot"],
    "dimensions": [{"name": "d_step", "values": [0.05, 0.06]}],
    "validate": {"top": 2, "replicates": 4, "max_replicates": 16}})");
  SweepOptions o;
  o.out_dir = fresh_dir("preset_beaten");
  (void)run_sweep(model(), spec, o);
  const nlohmann::json v = outputs(o.out_dir, spec)["by_gait"][0]["validation"];
  ASSERT_TRUE(v.is_object());
  EXPECT_FALSE(v["preset_stands"].get<bool>()) << v.dump(2);
  const nlohmann::json& r = v["recommended"];
  EXPECT_FALSE(r["incumbent"].get<bool>());
  EXPECT_GT(v["difference"]["ci"][0].get<double>(), 0.0) << v.dump(2);
  EXPECT_GT(r["mean"].get<double>(), v["incumbent"]["mean"].get<double>());
  const std::vector<double> fresh = fresh_objectives(o.out_dir, r["candidate"].get<std::uint64_t>());
  EXPECT_NEAR(r["mean"].get<double>(), engine::mean_interval(fresh, 0.95).mean, 1e-9);
  EXPECT_FALSE(r["search"].is_null());
  EXPECT_EQ(r["search"]["runs"], 1);
}

// The incumbent is the incumbent whatever its twin among the search points is called: searching trot/hand
// itself, with d_step 0.04 the preset's own, the preset still runs (under an id of its own), the verdict has
// an incumbent, and its twin, with the very same runs, cannot beat it.
TEST(ValidationStage, APointIdenticalToThePresetDoesNotTakeItsPlace) {
  const SearchSpec spec = spec_of(R"({"base": {"duration": 1.0, "stop_on_fall": true}, "gaits": ["trot/hand"],
    "dimensions": [{"name": "d_step", "values": [0.03, 0.04]}],
    "validate": {"top": 2, "replicates": 3, "max_replicates": 3}})");
  SweepOptions o;
  o.out_dir = fresh_dir("twin");
  (void)run_sweep(model(), spec, o);
  const std::vector<double> preset = fresh_objectives(o.out_dir, engine::incumbent_point(0));
  ASSERT_EQ(preset.size(), 3u);
  const nlohmann::json v = outputs(o.out_dir, spec)["by_gait"][0]["validation"];
  EXPECT_EQ(v["verdict"], "the preset stands") << v.dump(2);
  EXPECT_TRUE(v["recommended"]["incumbent"].get<bool>());
  bool twin = false;
  for (const nlohmann::json& c : v["contenders"])
    if (!c["incumbent"].get<bool>() && c["point"]["d_step"] == 0.04) {
      twin = true;
      EXPECT_EQ(fresh_objectives(o.out_dir, c["candidate"].get<std::uint64_t>()), preset);
    }
  EXPECT_TRUE(twin) << v.dump(2);
}

// A folder written before incumbents had run ids of their own (their lines carry the scenario's run_id)
// resumes as it was: nothing re-run, nothing refused.
TEST(ValidationStage, AnEarlierFoldersIncumbentRunsAreStillItsOwn) {
  const SearchSpec spec = spec_of(R"({"base": {"duration": 1.0, "stop_on_fall": true}, "gaits": ["trot"],
    "dimensions": [{"name": "g_c", "values": [0.04, 0.06]}],
    "validate": {"top": 1, "replicates": 2, "max_replicates": 2}})");
  SweepOptions o;
  o.out_dir = fresh_dir("earlier_ids");
  (void)run_sweep(model(), spec, o);
  const engine::Scenario inc = *incumbent_scenario(spec, 0);
  std::string log;
  int rewritten = 0;
  (void)engine::for_each_record(o.out_dir / "results.jsonl", [&](const engine::RunRecord& r) {
    nlohmann::json line = engine::to_json(r);
    if (r.candidate == engine::incumbent_point(0)) {
      Candidate c;
      c.incumbent = true;
      c.point_id = r.candidate;
      c.replicate = r.replicate;
      c.values = coordinates_of(spec, inc);
      const std::string earlier = run_id(scenario_for(spec, inc, c));
      EXPECT_NE(earlier, r.run_id);
      line["run_id"] = earlier;
      ++rewritten;
    }
    log += line.dump() + "\n";
  });
  ASSERT_EQ(rewritten, 2);
  {
    std::ofstream f(o.out_dir / "results.jsonl", std::ios::trunc);
    f << log;
  }
  const SweepOutcome again = run_sweep(model(), spec, o);
  EXPECT_EQ(again.progress.ran, 0u);
  EXPECT_TRUE(again.rejected.empty()) << again.rejected.front();
  EXPECT_EQ(testing::slurp(o.out_dir / "results.jsonl"), log);
}

TEST(ValidationStage, AMergedShardedSearchValidatesAsTheUnshardedOne) {
  const SearchSpec spec =
      spec_of(R"({"base": {"duration": 1.0, "stop_on_fall": true}, "gaits": ["trot", "walk"],
    "dimensions": [{"name": "g_c", "values": [0.04, 0.06]}, {"name": "h", "values": [0.25, 0.27]}],
    "validate": {"top": 1, "replicates": 2, "max_replicates": 2}})");
  SweepOptions whole;
  whole.out_dir = fresh_dir("unsharded");
  (void)run_sweep(model(), spec, whole);
  std::vector<fs::path> shards;
  for (std::uint64_t i = 0; i < 2; ++i) {
    SweepOptions o;
    o.out_dir = fresh_dir("shard" + std::to_string(i));
    o.shard = Shard{i, 2};
    EXPECT_EQ(run_sweep(model(), spec, o).progress.done, 4u);  // a shard runs the search alone
    shards.push_back(o.out_dir);
  }
  SweepOptions merged;
  merged.out_dir = fresh_dir("merged");
  EXPECT_EQ(merge_searches(shards, merged.out_dir), 8u);
  const SweepOutcome m = run_sweep(model(), spec, merged);
  EXPECT_EQ(m.progress.resumed, 8u);
  EXPECT_EQ(m.progress.ran, 8u);  // 2 gaits x (its best point and its incumbent) x 2 fresh replicates
  EXPECT_EQ(testing::slurp(merged.out_dir / "results.jsonl"),
            testing::slurp(whole.out_dir / "results.jsonl"));
  // The same shards merged again into the merged, validated folder: its validation is kept (it once went,
  // 16 lines becoming 8), and a resume then has nothing to run.
  EXPECT_EQ(merge_searches(shards, merged.out_dir), 8u);
  EXPECT_EQ(testing::slurp(merged.out_dir / "results.jsonl"),
            testing::slurp(whole.out_dir / "results.jsonl"));
  EXPECT_EQ(run_sweep(model(), spec, merged).progress.ran, 0u);
}

}  // namespace
}  // namespace gaitsweep::search
