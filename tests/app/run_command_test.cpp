// `gaitsweep run` end to end: bad input exits 2 naming the field; schedules over replicates; the seed's
// metrics as JSON and a trace.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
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

TEST(Cli, UnknownGaitIsBadInput) {
  const Outcome o = run_gaitsweep("run --gait canter");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("'canter' is unknown"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("trot/grid-best"), std::string::npos) << o.err;
}

TEST(Cli, OutOfRangeValuesAreBadInput) {
  Outcome o = run_gaitsweep("run --dir-alpha 3");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("dir_alpha = 3 is out of range; expected -1 <= dir_alpha <= 1"), std::string::npos)
      << o.err;
  o = run_gaitsweep("run --duration -1");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("duration = -1 is out of range"), std::string::npos) << o.err;
  o = run_gaitsweep("run --set step_length=0.1");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("'step_length' is unknown; accepted:"), std::string::npos) << o.err;
  o = run_gaitsweep("run --controller mpc");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("accepted: joint, cartesian, both"), std::string::npos) << o.err;
  o = run_gaitsweep("run --duration");
  EXPECT_EQ(o.code, 2);
}

TEST(Cli, MalformedParamsFileIsBadInput) {
  const fs::path p = work_dir() / "bad_params.json";
  write(p, "{\"g_c\": 0.05,,}");
  Outcome o = run_gaitsweep("run --params " + p.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("not valid JSON"), std::string::npos) << o.err;
  write(p, "{\"g_c\": \"high\"}");
  o = run_gaitsweep("run --params " + p.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("g_c"), std::string::npos) << o.err;
}

TEST(Cli, RunFollowsAScheduleOverReplicatesAndPrintsEachSegment) {
  const fs::path json = work_dir() / "schedule_runs.json";
  Outcome o =
      run_gaitsweep("run --schedule walk-trot-bound --duration 15 --replicates 4 --json " + json.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("4 replicates (from 0): 4 finished, 0 fallen, 0 failed: no fall in 100 %"),
            std::string::npos)
      << o.out;
  EXPECT_NE(o.out.find("walk 4"), std::string::npos)
      << o.out;  // every replicate's phases, segment by segment
  EXPECT_NE(o.out.find("trot 4"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("bound 4"), std::string::npos) << o.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j["results"].size(), 4u);
  EXPECT_EQ(j["results"][3]["segments"][2]["label"], "bound/fast");
  EXPECT_EQ(j["results"][3]["segments"][2]["nearest_gait"], "bound");
  EXPECT_EQ(j["scenario"]["schedule"]["segments"].size(), 3u);
  // A file of the first form, a trace with its lags, and the errors.
  const fs::path file = work_dir() / "two_gaits.json";
  write(file, R"({"blend": 0.5, "segments": [{"t": 0, "preset": "trot"}, {"t": 1, "preset": "pace"}]})");
  const fs::path trace = work_dir() / "two_gaits.csv";
  o = run_gaitsweep("run --schedule " + file.string() + " --duration 2 --trace " + trace.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(slurp(trace).find(",segment,lag_FL,lag_RR,lag_RL"), std::string::npos);
  o = run_gaitsweep("run --schedule no-such-schedule");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("shipped: frequency-ramp, walk-trot-bound"), std::string::npos) << o.err;
  o = run_gaitsweep("run --schedule walk-trot-bound");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("is not before the run's end (duration = 10"), std::string::npos) << o.err;
  o = run_gaitsweep("run --replicates 2 --trace " + trace.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--trace and --replay record one run"), std::string::npos) << o.err;
  write(file, R"({"blend": 0.5, "segments": [{"t": 0, "preset": "trot"}, {"t": 1, "controller": "joint"}]})");
  o = run_gaitsweep("run --schedule " + file.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("segments[1].controller is unknown"), std::string::npos) << o.err;
}

TEST(Cli, RunWritesTheSeedsMetricsAsJsonAndATrace) {
  const fs::path json = work_dir() / "run.json", trace = work_dir() / "trace.csv";
  const Outcome o = run_gaitsweep("run --gait trot --duration 2 --json " + json.string() + " --trace " +
                                  trace.string() + " --trace-every 10");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("v_base"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  const nlohmann::json& r = j["result"];
  for (const char* key :
       {"v_base", "cot", "duty_cycle", "duty_ratio", "objective", "stance_time", "swing_time"})
    EXPECT_TRUE(r[key].is_number()) << key;
  EXPECT_EQ(r["fallen"], false);
  EXPECT_GT(r["v_base"].get<double>(), 0.3);
  EXPECT_EQ(j["scenario"]["params"]["gait"], "trot");
  const std::string csv = slurp(trace);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 200);
  EXPECT_EQ(csv.rfind("t,r_FR,theta_FR,r_dot_FR,theta_dot_FR", 0), 0u);
}

TEST(Cli, JsonOnStandardOutputIsTheJsonAloneAndTheSummaryGoesToStandardError) {
  for (const char* replicates : {"1", "2"}) {
    const Outcome o = run_gaitsweep(std::string("run --duration 0.1 --json - --replicates ") + replicates);
    ASSERT_EQ(o.code, 0) << o.err;
    const nlohmann::json j = nlohmann::json::parse(o.out);  // throws (fails) on a summary line mixed in
    EXPECT_TRUE(j.contains("scenario")) << replicates;
    EXPECT_NE(o.err.find("v_base"), std::string::npos) << o.err;
  }
}

// 1e-400 is read as 0 by a JSON parser: refused, on the command line as in a file, never run as 0.
TEST(Cli, ANumberTooSmallForADoubleIsRefusedNotReadAsZero) {
  const Outcome set = run_gaitsweep("run --duration 0.1 --set g_c=1e-400");
  EXPECT_EQ(set.code, 2);
  EXPECT_NE(set.err.find("--set g_c=1e-400: the number 1e-400 is too small for a double"), std::string::npos)
      << set.err;
  const fs::path spec = work_dir() / "tiny_spec.json";
  write(
      spec,
      R"({"base": {"duration": 1e-400}, "gaits": ["trot"], "dimensions": [{"name": "g_c", "values": [0.05]}]})");
  const Outcome search =
      run_gaitsweep("search --dry-run --spec " + spec.string() + " --out " + (work_dir() / "tiny").string());
  EXPECT_EQ(search.code, 2);
  EXPECT_NE(search.err.find("the number 1e-400 is too small for a double and would be read as 0"),
            std::string::npos)
      << search.err;
}

// A shipped schedule's segments each start from their preset; what the command line sets holds in all of
// them.
TEST(Cli, AScheduleKeepsTheCommandLinesControllerAndSetsInEverySegment) {
  const fs::path json = work_dir() / "schedule_overrides.json";
  const Outcome o = run_gaitsweep(
      "run --schedule walk-trot-bound --duration 12 --controller joint --set g_c=0.07 "
      "--json " +
      json.string());
  ASSERT_EQ(o.code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  const nlohmann::json& segments = j["scenario"]["schedule"]["segments"];
  ASSERT_EQ(segments.size(), 3u) << segments.dump();
  for (const nlohmann::json& seg : segments) {
    EXPECT_EQ(seg["params"]["controller"], "joint") << seg.dump();
    EXPECT_DOUBLE_EQ(seg["params"]["g_c"].get<double>(), 0.07) << seg.dump();
  }
}

}  // namespace
