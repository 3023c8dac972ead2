#include "search/sweep.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "engine/records/results_log.hpp"
#include "engine/run.hpp"
#include "model_support.hpp"
#include "reports/results_csv.hpp"
#include "reports/summary.hpp"
#include "search/candidate.hpp"
#include "search/merge.hpp"
#include "search/sampler.hpp"
#include "test_support.hpp"

namespace gaitsweep::search {
namespace {
namespace fs = std::filesystem;

using testing::fresh_dir;
using testing::slurp;

using testing::model;

SearchSpec trot_grid() {
  return parse_search_spec(nlohmann::json::parse(R"({"base": {"duration": 1.5, "stop_on_fall": true},
    "gaits": ["trot", "bound"],
    "dimensions": [{"name": "g_c", "values": [0.04, 0.05]}, {"name": "d_step", "values": [0.03, 0.04, 0.05]}],
    "validate": false})"),
                           "test");
}

std::string csv_of(const fs::path& dir) {
  reports::write_results_csv(dir / "results.jsonl", dir / "results.csv", {"g_c", "d_step"});
  return slurp(dir / "results.csv");
}

TEST(Sweep, ThreadCountDoesNotChangeTheResults) {
  const SearchSpec spec = trot_grid();
  std::string reference;
  for (int threads : {1, 2, 4}) {
    SweepOptions o;
    o.out_dir = fresh_dir("threads" + std::to_string(threads));
    o.threads = threads;
    o.batch_size = 5;  // several batches
    const SweepOutcome out = run_sweep(model(), spec, o);
    EXPECT_EQ(out.progress.done, 12u);
    EXPECT_FALSE(out.interrupted);
    const std::string csv = csv_of(o.out_dir);
    if (reference.empty()) reference = csv;
    EXPECT_EQ(csv, reference) << threads << " threads";
  }
  EXPECT_EQ(std::count(reference.begin(), reference.end(), '\n'), 13);
}

TEST(Sweep, ResumeSkipsFinishedRunsAndLosesNothing) {
  const SearchSpec spec = trot_grid();
  SweepOptions full;
  full.out_dir = fresh_dir("full");
  (void)run_sweep(model(), spec, full);

  // Stop after the first batch, as SIGINT would, then resume.
  SweepOptions part;
  part.out_dir = fresh_dir("resumed");
  part.batch_size = 4;
  std::atomic<bool> stop{false};
  part.stop = &stop;
  part.on_progress = [&](const SweepProgress&) { stop = true; };
  const SweepOutcome first = run_sweep(model(), spec, part);
  EXPECT_TRUE(first.interrupted);
  EXPECT_EQ(first.progress.done, 4u);
  // A torn line, as a kill during a write leaves it.
  {
    std::ofstream log(part.out_dir / "results.jsonl", std::ios::app);
    log << R"({"run_id":"dead)";
  }
  stop = false;
  part.on_progress = nullptr;
  const SweepOutcome second = run_sweep(model(), spec, part);
  EXPECT_FALSE(second.interrupted);
  EXPECT_EQ(second.torn_lines, 1);
  EXPECT_EQ(second.progress.resumed, 4u);
  EXPECT_EQ(second.progress.ran, 8u);
  EXPECT_EQ(engine::read_results_log(part.out_dir / "results.jsonl").size(), 12u);
  EXPECT_EQ(csv_of(part.out_dir), csv_of(full.out_dir));
}

TEST(Sweep, ADifferentSpecificationOnTheSameFolderIsRefused) {
  SweepOptions o;
  o.out_dir = fresh_dir("refuse");
  (void)run_sweep(model(), trot_grid(), o);
  nlohmann::json other = to_json(trot_grid());
  other["dimensions"][0]["values"] = {0.04, 0.06};
  try {
    (void)run_sweep(model(), parse_search_spec(other, "other"), o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("different search"), std::string::npos);
  }
}

TEST(Sweep, ShardsMergeIntoTheUnshardedSearch) {
  const SearchSpec spec = trot_grid();
  SweepOptions full;
  full.out_dir = fresh_dir("unsharded");
  (void)run_sweep(model(), spec, full);
  std::vector<fs::path> shards;
  for (std::uint64_t i = 0; i < 3; ++i) {
    SweepOptions o;
    o.out_dir = fresh_dir("shard" + std::to_string(i));
    o.shard = Shard{i, 3};
    EXPECT_EQ(run_sweep(model(), spec, o).progress.done, 4u);
    shards.push_back(o.out_dir);
  }
  const fs::path merged = fresh_dir("merged");
  EXPECT_EQ(merge_searches(shards, merged), 12u);
  EXPECT_EQ(csv_of(merged), csv_of(full.out_dir));
  // A missing shard and a duplicated shard are both refused.
  EXPECT_THROW((void)merge_searches({shards[0], shards[1]}, fresh_dir("m2")), std::invalid_argument);
  EXPECT_THROW((void)merge_searches({shards[0], shards[1], shards[2], shards[2]}, fresh_dir("m3")),
               std::invalid_argument);
}

// Around the trot preset: a grid that contains the preset's own point scores at least what the preset scores
// alone.
TEST(Sweep, BestOfAGridAroundThePresetIsAtLeastThePreset) {
  const SearchSpec spec =
      parse_search_spec(nlohmann::json::parse(R"({"base": {"duration": 3, "stop_on_fall": true},
    "gaits": ["trot"], "dimensions": [{"name": "g_c", "values": [0.04, 0.05, 0.06]},
                                      {"name": "d_step", "values": [0.035, 0.04, 0.045]}]})"),
                        "around");
  SweepOptions o;
  o.out_dir = fresh_dir("around");
  const SweepOutcome out = run_sweep(model(), spec, o);
  ASSERT_TRUE(out.progress.best[0].has_value());
  engine::Scenario preset = base_scenario(spec, 0);
  const double own = engine::run_scenario(model(), preset).objective;
  EXPECT_GE(*out.progress.best[0], own);
  EXPECT_GT(own, 0.0);
}

}  // namespace
}  // namespace gaitsweep::search

namespace gaitsweep::search {
namespace {

// `gaitsweep search --preset smoke` as version 0.1.0 wrote it (tests/fixtures/v0.1/, recorded before the
// rollout, the typed records and the sampler contract): the same results.csv byte for byte, the same
// summary.json.
TEST(Sweep, TheSmokeSearchReproducesVersion01Outputs) {
  nlohmann::json smoke = search_preset("smoke");
  smoke["validate"] = false;  // 0.1 had no validation stage
  const SearchSpec spec = parse_search_spec(smoke, "preset smoke");
  SweepOptions o;
  o.out_dir = fresh_dir("smoke_v01");
  o.threads = 2;
  const SweepOutcome out =
      run_sweep(sim::default_a1_model(sim::InertiaMode::aabb), spec, o);  // 0.1's inertia
  EXPECT_EQ(out.progress.done, 24u);
  std::vector<std::string> dims;
  for (const Dimension& d : spec.dimensions) dims.push_back(d.name);
  reports::write_results_csv(o.out_dir / "results.jsonl", o.out_dir / "results.csv", dims);
  const std::string fixtures = std::string(GAITSWEEP_SOURCE_DIR) + "/tests/fixtures/v0.1/";
  EXPECT_EQ(slurp(o.out_dir / "results.csv"), slurp(fixtures + "smoke_results.csv"));
  EXPECT_EQ(reports::to_json(reports::search_summary(o.out_dir / "results.jsonl", spec.gaits)),
            nlohmann::json::parse(slurp(fixtures + "smoke_summary.json")));
}

// A dimension swept over a scenario field: the backend, like any other.
TEST(Sweep, TheBackendIsADimensionLikeAnyField) {
  if (!sim::backend_available(sim::Backend::mujoco)) GTEST_SKIP() << "mujoco is not built in";
  const SearchSpec spec = parse_search_spec(nlohmann::json::parse(R"({"base": {"duration": 1.0},
    "gaits": ["trot"], "dimensions": [{"name": "backend", "values": ["bullet", "mujoco"]},
                                      {"name": "friction", "values": [0.8, 1.0]}],
    "validate": false})"),
                                            "test");
  SweepOptions o;
  o.out_dir = fresh_dir("backend_dimension");
  (void)run_sweep(model(), spec, o);
  std::vector<engine::RunRecord> runs;
  (void)engine::for_each_record(o.out_dir / "results.jsonl",
                                [&](const engine::RunRecord& r) { runs.push_back(r); });
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].point[0], (std::pair<std::string, nlohmann::json>{"backend", "bullet"}));
  EXPECT_EQ(runs[2].point[0], (std::pair<std::string, nlohmann::json>{"backend", "mujoco"}));
  EXPECT_NE(runs[0].run_id, runs[2].run_id);
  EXPECT_NE(runs[0].result.displacement_x, runs[2].result.displacement_x);
  const nlohmann::json record = nlohmann::json::parse(slurp(o.out_dir / "search.json"));
  ASSERT_EQ(record["physics"].size(), 2u);
  EXPECT_EQ(record["physics"][0]["backend"], "bullet");
  EXPECT_EQ(record["physics"][1]["backend"], "mujoco");
  EXPECT_EQ(record["physics"][0]["settings"]["solver_iterations"], 300);
}

}  // namespace
}  // namespace gaitsweep::search
