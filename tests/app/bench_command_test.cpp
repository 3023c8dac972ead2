// `gaitsweep bench` end to end: the gait suite against its shipped expectations, JUnit, baselines.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli_support.hpp"
#include "gaits/random.hpp"

namespace {
using namespace gaitsweep::testing;

TEST(CliBench, GaitSuitePassesTheShippedExpectationsAndWritesJunit) {
  const fs::path junit = work_dir() / "bench.xml", json = work_dir() / "bench.json";
  const Outcome o =
      run_gaitsweep("bench --suite gaits --junit " + junit.string() + " --json " + json.string());
  EXPECT_EQ(o.code, 0) << o.out << o.err;
  const std::string xml = slurp(junit);
  EXPECT_NE(xml.find("name=\"trot.v_base\""), std::string::npos);
  EXPECT_EQ(xml.find("<failure"), std::string::npos);
  nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_GE(j["gait_checks"].size(), 20u);
  // Issue 26, class 5: --compare reads a gaits baseline's values; a baseline of another suite is refused.
  // The comparisons run the trot's checks only (an expectations file of one preset): the same code, a
  // fraction of the runs.
  const fs::path trot_only = work_dir() / "trot_expectations.json";
  nlohmann::json expectations = nlohmann::json::parse(
      slurp(fs::path(GAITSWEEP_SOURCE_DIR) / "engine" / "bench" / "gait_expectations.json"));
  ASSERT_EQ(expectations["checks"][0]["preset"], "trot");
  expectations["checks"] = nlohmann::json::array({expectations["checks"][0]});
  write(trot_only, expectations.dump());
  const std::string gaits = "bench --suite gaits --expectations " + trot_only.string() + " --compare ";
  Outcome c = run_gaitsweep(gaits + json.string());
  EXPECT_EQ(c.code, 0) << c.out << c.err;  // deterministic runs: every value equals its baseline
  ASSERT_EQ(j["gait_checks"][0]["name"].get<std::string>().rfind("trot.", 0), 0u) << j["gait_checks"][0];
  j["gait_checks"][0]["value"] = j["gait_checks"][0]["value"].get<double>() * 2 + 1;
  const fs::path moved = work_dir() / "bench_moved.json", other = work_dir() / "bench_throughput.json";
  write(moved, j.dump());
  c = run_gaitsweep(gaits + moved.string());
  EXPECT_EQ(c.code, 1) << c.out << c.err;
  EXPECT_NE(c.out.find("against a baseline of"), std::string::npos) << c.out;
  write(other, R"({"figures": {"standing_steps_per_s_300": {"median": 1}}})");
  c = run_gaitsweep("bench --suite gaits --compare " + other.string());
  EXPECT_EQ(c.code, 2) << c.out << c.err;
  EXPECT_NE(c.err.find("gait_checks is missing"), std::string::npos) << c.err;
  EXPECT_TRUE(c.out.empty()) << c.out;  // refused before any run
}

TEST(CliBench, AGaitLeavingItsBandFailsTheRunAndTheJunitCase) {
  const fs::path exp = work_dir() / "expectations.json", junit = work_dir() / "bench_fail.xml";
  write(exp, R"({"duration": 2.0, "checks": [{"preset": "trot", "fallen": false, "v_base": [5.0, 6.0]}]})");
  const Outcome o =
      run_gaitsweep("bench --suite gaits --expectations " + exp.string() + " --junit " + junit.string());
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.out.find("trot.v_base: v_base = "), std::string::npos) << o.out;
  const std::string xml = slurp(junit);
  EXPECT_NE(xml.find("<failure message=\"v_base = "), std::string::npos) << xml;
  EXPECT_NE(xml.find("failures=\"1\""), std::string::npos);
}

// Issue 14, class 7: a gate that cannot fail is refused. A baseline of the wrong shape exits 2 before the
// benchmark runs; one with no figure this bench measures exits 2 instead of passing with zero checks.
TEST(CliBench, ABaselineThatCannotFailIsRefused) {
  const fs::path shape = work_dir() / "wrong_shape.json", foreign = work_dir() / "foreign_figures.json";
  write(shape, R"({"figures": 3})");
  Outcome o = run_gaitsweep("bench --quick --compare " + shape.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("figures is missing or not an object"), std::string::npos) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;  // refused before any figure was measured
  write(shape, R"({"figures": {"standing_steps_per_s_300": {"median": "fast"}}})");
  o = run_gaitsweep("bench --quick --compare " + shape.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("figures.standing_steps_per_s_300.median is missing or not a number"),
            std::string::npos)
      << o.err;
  write(foreign, R"({"figures": {"nothing_like_it": {"median": 1}}})");
  const fs::path junit = work_dir() / "gate.xml";
  fs::remove(junit);
  o = run_gaitsweep("bench --quick --suite throughput --compare " + foreign.string() + " --junit " +
                    junit.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("the baseline has none of this bench's figures"), std::string::npos) << o.err;
}

TEST(CliBench, ThroughputBelowTheBaselineFails) {
  const fs::path base = work_dir() / "baseline.json";
  write(
      base,
      R"({"figures": {"standing_steps_per_s_300": {"median": 1e12}, "controller_update_ns": {"median": 1e-3}}})");
  const Outcome o =
      run_gaitsweep("bench --quick --suite throughput --compare " + base.string() + " --tolerance 10");
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.out.find("standing_steps_per_s_300 = "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("controller_update_ns = "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("2 check(s) failed"), std::string::npos) << o.out;
  // The same bench says what the self-collision pruning skipped and what it saved, measured in this process.
  EXPECT_NE(o.out.find("self-collision: 153 link pairs; 17 parent-child (never tested)"), std::string::npos)
      << o.out;
  EXPECT_NE(o.out.find("self_collision_pruning_speedup"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("trot_run_steps_per_s_300_all_pairs"), std::string::npos) << o.out;
}

// A strategy of the user's own is a row of the search bench beside (or instead of) the built-in ones: its
// spec keys run on every seed and are scored against the space's truth; keys that would change the space, or
// that make no valid spec, are refused before anything runs.
TEST(CliBench, AStrategyOfYourOwnIsARowOfTheSearchBench) {
  const fs::path keys = work_dir() / "grid2.json", json = work_dir() / "own_bench.json",
                 out = work_dir() / "own_bench";
  // Validated by 2 contenders on 2 fresh replicates each, and no incumbent: the bench spaces have none.
  write(keys, R"({"replicates": 2, "validate": {"top": 2, "replicates": 2, "max_replicates": 2}})");
  const Outcome o = run_gaitsweep("bench --suite search --space easy --seeds 2 --keys " + keys.string() +
                                  " --out " + out.string() + " --json " + json.string());
  ASSERT_EQ(o.code, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("keys of grid2.json"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("(no Optuna rows: not selected by --strategies)"), std::string::npos) << o.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json))["search"];
  ASSERT_EQ(j["strategies"].size(), 2u) << j["strategies"];  // no built-in row without --strategies
  EXPECT_EQ(j["strategies"][0]["strategy"], "keys of grid2.json");
  EXPECT_EQ(j["strategies"][1]["strategy"], "keys of grid2.json, validated");
  ASSERT_EQ(j["runs"].size(), 4u);
  for (const nlohmann::json& r : j["runs"]) {
    const bool validated = r["strategy"] == "keys of grid2.json, validated";
    // The easy space's 27 points twice each, then 2 contenders x 2 replicates (an incumbent would add 2).
    EXPECT_EQ(r["runs"], validated ? 58u : 54u) << r;
    EXPECT_GE(r["regret"].get<double>(), 0.0);
    EXPECT_GT(r["true_score"].get<double>(), 0.0) << r;  // a point of the space, not a preset
    EXPECT_LE(r["simulated_seconds"].get<double>(), (validated ? 58 : 54) * 5.0 + 1e-9);
  }
  // Each row ends with its seeds' regrets, those of the JSON.
  std::string per_seed;
  for (const nlohmann::json& r : j["runs"])
    if (r["strategy"] == "keys of grid2.json") {
      char b[16];
      std::snprintf(b, sizeof b, "%.1f", 100 * r["regret"].get<double>());
      if (!per_seed.empty()) per_seed += ' ';
      per_seed += b;
    }
  EXPECT_NE(o.out.find("regret per seed [%]"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("  " + per_seed + "\n"), std::string::npos) << per_seed << "\n" << o.out;
  // Two replicates of the whole grid: at most 2/16 of the replicated grid's simulated time.
  EXPECT_LE(j["strategies"][0]["cost_pct_of_replicated_grid"].get<double>(), 12.5 + 1e-9);
  EXPECT_GT(j["strategies"][0]["cost_pct_of_replicated_grid"].get<double>(), 5.0);

  write(keys, R"({"dimensions": [], "replicates": 2})");
  Outcome bad =
      run_gaitsweep("bench --suite search --space easy --keys " + keys.string() + " --out " + out.string());
  EXPECT_EQ(bad.code, 2) << bad.out << bad.err;
  EXPECT_NE(bad.err.find("keys of grid2.json: \"dimensions\" belongs to the bench space (easy)"),
            std::string::npos)
      << bad.err;
  EXPECT_TRUE(bad.out.empty()) << bad.out;
  write(keys, R"({"replicates": 0})");
  bad = run_gaitsweep("bench --suite search --space easy --keys " + keys.string() + " --out " + out.string());
  EXPECT_EQ(bad.code, 2) << bad.out << bad.err;
  EXPECT_NE(bad.err.find("replicates"), std::string::npos) << bad.err;
  EXPECT_TRUE(bad.out.empty()) << bad.out;
  bad = run_gaitsweep("bench --suite gaits --keys " + keys.string());
  EXPECT_EQ(bad.code, 2) << bad.out << bad.err;
  EXPECT_NE(bad.err.find("--keys runs a strategy of your own on a space with a truth"), std::string::npos)
      << bad.err;
}

}  // namespace
