// End-to-end tests of the gaitsweep binary: exit codes, messages, files, kill-and-resume.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <algorithm>

#include <nlohmann/json.hpp>

#include "gaits/random.hpp"
#include "test_support.hpp"

namespace {
namespace fs = std::filesystem;

struct Outcome {
  int code = -1;
  std::string out, err;
};

fs::path work_dir() {
  return gaitsweep::testing::scratch_dir("cli");
}
using gaitsweep::testing::slurp;

// Runs gaitsweep ARGS; with a bound, coreutils' timeout ends it after that many seconds (exit 124).
Outcome gaitsweep(const std::string& args, int bound_seconds = 0) {
  const fs::path out = work_dir() / "stdout.txt", err = work_dir() / "stderr.txt";
  const std::string cmd = (bound_seconds > 0 ? "timeout " + std::to_string(bound_seconds) + " " : "") +
                          std::string(GAITSWEEP_BIN) + " " + args + " >" + out.string() + " 2>" +
                          err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream o(p);
  o << text;
}

TEST(Cli, UnknownGaitIsBadInput) {
  const Outcome o = gaitsweep("run --gait canter");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("'canter' is unknown"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("trot/grid-best"), std::string::npos) << o.err;
}

TEST(Cli, OutOfRangeValuesAreBadInput) {
  Outcome o = gaitsweep("run --dir-alpha 3");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("dir_alpha = 3 is out of range; expected -1 <= dir_alpha <= 1"), std::string::npos)
      << o.err;
  o = gaitsweep("run --duration -1");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("duration = -1 is out of range"), std::string::npos) << o.err;
  o = gaitsweep("run --set step_length=0.1");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("'step_length' is unknown; accepted:"), std::string::npos) << o.err;
  o = gaitsweep("run --controller mpc");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("accepted: joint, cartesian, both"), std::string::npos) << o.err;
  o = gaitsweep("run --duration");
  EXPECT_EQ(o.code, 2);
}

TEST(Cli, MalformedParamsFileIsBadInput) {
  const fs::path p = work_dir() / "bad_params.json";
  write(p, "{\"g_c\": 0.05,,}");
  Outcome o = gaitsweep("run --params " + p.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("not valid JSON"), std::string::npos) << o.err;
  write(p, "{\"g_c\": \"high\"}");
  o = gaitsweep("run --params " + p.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("g_c"), std::string::npos) << o.err;
}

TEST(Cli, RunFollowsAScheduleOverReplicatesAndPrintsEachSegment) {
  const fs::path json = work_dir() / "schedule_runs.json";
  Outcome o =
      gaitsweep("run --schedule walk-trot-bound --duration 15 --replicates 4 --json " + json.string());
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
  o = gaitsweep("run --schedule " + file.string() + " --duration 2 --trace " + trace.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(slurp(trace).find(",segment,lag_FL,lag_RR,lag_RL"), std::string::npos);
  o = gaitsweep("run --schedule no-such-schedule");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("shipped: frequency-ramp, walk-trot-bound"), std::string::npos) << o.err;
  o = gaitsweep("run --schedule walk-trot-bound");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("is not before the run's end (duration = 10"), std::string::npos) << o.err;
  o = gaitsweep("run --replicates 2 --trace " + trace.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--trace and --replay record one run"), std::string::npos) << o.err;
  write(file, R"({"blend": 0.5, "segments": [{"t": 0, "preset": "trot"}, {"t": 1, "controller": "joint"}]})");
  o = gaitsweep("run --schedule " + file.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("segments[1].controller is unknown"), std::string::npos) << o.err;
}

TEST(Cli, EnvelopeWritesItsTableCsvAndFigureAndRefusesBadInput) {
  const fs::path dir = work_dir() / "envelope";
  fs::remove_all(dir);
  Outcome o = gaitsweep(
      "envelope --gait trot --vary push --range push=0:30 --replicates 4 --grid 3 "
      "--bisections 1 --duration 3 --out " +
      dir.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("| trot | "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("16 runs simulated"), std::string::npos) << o.out;  // 3 grid levels + 1 bisection
  const std::string md = slurp(dir / "envelope.md");
  EXPECT_NE(md.find("N s ("), std::string::npos) << md;
  EXPECT_NE(md.find("--range push=0:30"), std::string::npos) << md;
  const std::string csv = slurp(dir / "envelope.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // the header and 4 levels
  EXPECT_TRUE(fs::exists(dir / "envelope.png"));
  EXPECT_TRUE(fs::exists(dir / "envelope.svg"));
  o = gaitsweep("envelope --vary mud --out " + dir.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("accepted: payload, friction, box-height, push"), std::string::npos) << o.err;
  o = gaitsweep("envelope --vary push --range push=0:x --out " + dir.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--range push=0:x: x is not a decimal number"), std::string::npos) << o.err;
  for (const char* bound : {"0x1e", "inf", "nan", "1e400"}) {  // strtod would take each of these
    o = gaitsweep(std::string("envelope --vary push --range push=0:") + bound + " --out " + dir.string());
    EXPECT_EQ(o.code, 2) << bound;
    EXPECT_NE(o.err.find(std::string(bound) + " is not a decimal number"), std::string::npos) << o.err;
  }
  o = gaitsweep("envelope --gait trot --gait walk --gait trot --vary push --out " + dir.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--gait trot is given twice"), std::string::npos) << o.err;
  o = gaitsweep("envelope --gait trot --vary payload --range payload=0:30 --out " + (dir / "x").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("payload = 30 is out of range"), std::string::npos) << o.err;
  o = gaitsweep(
      "envelope --gait trot --vary push --range push=0:30 --replicates 8 --grid 3 --bisections 1 "
      "--duration 3 --out " +
      dir.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("holds another envelope (replicates 4 (8))"), std::string::npos) << o.err;
}

TEST(Cli, RunWritesTheSeedsMetricsAsJsonAndATrace) {
  const fs::path json = work_dir() / "run.json", trace = work_dir() / "trace.csv";
  const Outcome o = gaitsweep("run --gait trot --duration 2 --json " + json.string() + " --trace " +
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

const char* kSmallSpec = R"({"base": {"duration": 1.0, "stop_on_fall": true},
  "gaits": ["trot", "walk"],
  "dimensions": [{"name": "g_c", "values": [0.04, 0.05, 0.06]}, {"name": "h", "values": [0.25, 0.27]}],
  "validate": {"top": 1, "replicates": 2, "max_replicates": 2}})";

// Four half-second runs (trot and walk at two g_c), and two others: finished searches for the tests that
// need one to exist (their folders, owners, logs and reports), not its results.
const char* kTinySpec = R"({"base": {"duration": 0.5}, "gaits": ["trot", "walk"],
  "dimensions": [{"name": "g_c", "values": [0.04, 0.05]}]})";
const char* kOtherTinySpec = R"({"base": {"duration": 0.5}, "gaits": ["trot"],
  "dimensions": [{"name": "h", "values": [0.25, 0.27]}]})";

// The complete lines of the search log in `dir`.
std::size_t logged_lines(const fs::path& dir) {
  const std::string log = slurp(dir / "results.jsonl");
  return static_cast<std::size_t>(std::count(log.begin(), log.end(), '\n'));
}

// Polls (every 0.2 ms) until the log holds at least `lines` complete lines, then freezes the process at once
// with SIGSTOP: wherever the kill lands, it lands before the search can finish, however fast the machine.
void stop_after_lines(pid_t pid, const fs::path& dir, std::size_t lines) {
  for (int i = 0; i < 200000 && logged_lines(dir) < lines; ++i)
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  ::kill(pid, SIGSTOP);
}

// Waits (up to 20 s) until the search `pid` writing into `dir` has logged its first run, then freezes it at
// once with SIGSTOP: a signal sent next lands mid-search however loaded the machine. False when it never got
// there.
bool stop_at_first_result(pid_t pid, const fs::path& dir) {
  for (int i = 0; i < 2000; ++i) {
    if (fs::exists(dir / "results.jsonl") && fs::file_size(dir / "results.jsonl") > 0) {
      ::kill(pid, SIGSTOP);
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Twice the runs of kSmallSpec: a second or so of work to interrupt; 24 runs of the search, then 8 of its
// validation (the best point and the incumbent of each gait on 2 fresh replicates).
const char* kKillSpec = R"({"base": {"duration": 1.0, "stop_on_fall": true},
  "gaits": ["trot", "walk"],
  "dimensions": [{"name": "g_c", "values": [0.04, 0.05, 0.06]}, {"name": "h", "values": [0.25, 0.26, 0.27, 0.28]}],
  "validate": {"top": 1, "replicates": 2, "max_replicates": 2}})";

TEST(Cli, JsonOnStandardOutputIsTheJsonAloneAndTheSummaryGoesToStandardError) {
  for (const char* replicates : {"1", "2"}) {
    const Outcome o = gaitsweep(std::string("run --duration 0.1 --json - --replicates ") + replicates);
    ASSERT_EQ(o.code, 0) << o.err;
    const nlohmann::json j = nlohmann::json::parse(o.out);  // throws (fails) on a summary line mixed in
    EXPECT_TRUE(j.contains("scenario")) << replicates;
    EXPECT_NE(o.err.find("v_base"), std::string::npos) << o.err;
  }
}

// 1e-400 is read as 0 by a JSON parser: refused, on the command line as in a file, never run as 0.
TEST(Cli, ANumberTooSmallForADoubleIsRefusedNotReadAsZero) {
  const Outcome set = gaitsweep("run --duration 0.1 --set g_c=1e-400");
  EXPECT_EQ(set.code, 2);
  EXPECT_NE(set.err.find("--set g_c=1e-400: the number 1e-400 is too small for a double"), std::string::npos)
      << set.err;
  const fs::path spec = work_dir() / "tiny_spec.json";
  write(
      spec,
      R"({"base": {"duration": 1e-400}, "gaits": ["trot"], "dimensions": [{"name": "g_c", "values": [0.05]}]})");
  const Outcome search =
      gaitsweep("search --dry-run --spec " + spec.string() + " --out " + (work_dir() / "tiny").string());
  EXPECT_EQ(search.code, 2);
  EXPECT_NE(search.err.find("the number 1e-400 is too small for a double and would be read as 0"),
            std::string::npos)
      << search.err;
}

// A shipped schedule's segments each start from their preset; what the command line sets holds in all of
// them.
TEST(Cli, AScheduleKeepsTheCommandLinesControllerAndSetsInEverySegment) {
  const fs::path json = work_dir() / "schedule_overrides.json";
  const Outcome o = gaitsweep(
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

TEST(Cli, MalformedSpecIsRefusedBeforeAnyRun) {
  const fs::path spec = work_dir() / "bad_spec.json", out = work_dir() / "bad_out";
  fs::remove_all(out);
  write(spec,
        R"({"gaits": ["trot"], "dimensions": [{"name": "g_c", "min": 0.06, "max": 0.04, "step": 0.01}]})");
  const Outcome o = gaitsweep("search --spec " + spec.string() + " --out " + out.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("min = 0.06 > max = 0.04"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out / "results.jsonl"));
}

// Runs the search of `spec_text` whole, then three times killed with SIGKILL at a random moment (after 1 to
// `latest` logged lines of its `lines`, plus up to 2 ms) and resumed: each resumed folder has the whole
// search's results.
// `also`: another file of the folder that must come out the same (a multi-objective search's front.csv).
void expect_kills_resume_to_the_same_results(const std::string& name, const char* spec_text,
                                             std::size_t lines, std::size_t latest, std::uint64_t seed,
                                             const char* also = nullptr) {
  const fs::path spec = work_dir() / (name + ".json");
  write(spec, spec_text);
  const fs::path whole = work_dir() / (name + "_whole");
  fs::remove_all(whole);
  ASSERT_EQ(gaitsweep("search --spec " + spec.string() + " --out " + whole.string() + " --quiet").code, 0);
  const std::string expected = slurp(whole / "results.csv");
  ASSERT_EQ(static_cast<std::size_t>(std::count(expected.begin(), expected.end(), '\n')), lines + 1);

  gaitsweep::gaits::SplitMix64 rng(seed);  // fixed: a failing kill moment replays
  int cut_short = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const fs::path dir = work_dir() / (name + "_killed" + std::to_string(attempt));
    fs::remove_all(dir);
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::execl(GAITSWEEP_BIN, GAITSWEEP_BIN, "search", "--spec", spec.c_str(), "--out", dir.c_str(), "--quiet",
              "--batch", "2", "--threads", "2", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // A random moment: after some logged lines, plus up to 2 ms into whatever the search does next
    // (running, or writing a batch: a torn line is part of what resume must handle).
    stop_after_lines(pid, dir, 1 + static_cast<std::size_t>(rng.uniform(0, static_cast<double>(latest))));
    ::kill(pid, SIGCONT);
    std::this_thread::sleep_for(std::chrono::microseconds(static_cast<int>(rng.uniform(0, 2000))));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    cut_short += logged_lines(dir) < lines ? 1 : 0;
    const Outcome resumed =
        gaitsweep("search --spec " + spec.string() + " --out " + dir.string() + " --quiet");
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    EXPECT_EQ(slurp(dir / "results.csv"), expected) << name << ", attempt " << attempt;
    if (also) {
      EXPECT_EQ(slurp(dir / also), slurp(whole / also)) << name << ", attempt " << attempt;
    }
  }
  EXPECT_EQ(cut_short, 3) << name << ": a kill landed after the search had finished";
}

TEST(Cli, SearchKilledAtARandomMomentResumesToTheSameResults) {
  // 24 runs of the search, then 8 of the validation: the kills span both.
  expect_kills_resume_to_the_same_results("kill", kKillSpec, 32, 30, 26);
}

TEST(Cli, HalvingKilledAtARandomMomentResumesToTheSameResults) {
  // Survivors continue their previous rung's run in memory; a killed search's resume has none of those end
  // states and simulates them again, to the same results. 18 + 6 + 2 runs over three rungs.
  expect_kills_resume_to_the_same_results("kill_halving", R"({
    "base": {"controller": "both", "duration": 2.0, "stop_on_fall": true},
    "gaits": ["trot"],
    "dimensions": [{"name": "g_c", "values": [0.04, 0.05, 0.06]}, {"name": "h", "values": [0.25, 0.26, 0.27]}],
    "replicates": 2, "halving": {"durations": [0.5, 1.0, 2.0], "eta": 3}, "validate": false})",
                                          26, 24, 27);
}

const char* kFrontSpec = R"({"base": {"duration": 1.0, "stop_on_fall": true}, "gaits": ["trot/hand"],
  "dimensions": [{"name": "omega_swing", "min": 12.566, "max": 188.5, "log": true},
                 {"name": "omega_stance", "min": 6.283, "max": 75.4, "log": true}, {"name": "d_step", "min": 0.02, "max": 0.04}],
  "sampler": "nsga2", "nsga2": {"generations": 2, "popsize": 4}, "replicates": 2, "starts": "per_point",
  "objectives": [{"metric": "v_forward", "goal": "max", "reference": 0}, {"metric": "cot", "goal": "min", "reference": 3}],
  "constraints": [{"metric": "fall_rate", "max": 0.05}], "front": {"holdout": 3, "max_points": 3}})";

TEST(Cli, AMultiObjectiveSearchWritesItsValidatedFrontAndRefusesBadObjectives) {
  const fs::path spec = work_dir() / "front.json", dir = work_dir() / "front";
  write(spec, kFrontSpec);
  fs::remove_all(dir);
  const Outcome o = gaitsweep("search --spec " + spec.string() + " --out " + dir.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("validated points on the front"), std::string::npos) << o.out;
  // Every validated point's row: its status, and its fresh speed and cost as numbers, over 3 fresh runs.
  const std::string csv = slurp(dir / "front.csv");
  EXPECT_EQ(
      csv.rfind("gait,candidate,status,dominated_by,v_forward,v_forward_half_width,v_forward_screen,cot,", 0),
      0u)
      << csv;
  std::istringstream rows(csv);
  std::string row;
  std::getline(rows, row);
  int points = 0;
  while (std::getline(rows, row)) {
    ++points;
    EXPECT_EQ(row.rfind("trot/hand,", 0), 0u) << row;
    EXPECT_TRUE(row.find(",front,") != std::string::npos || row.find(",tied,") != std::string::npos ||
                row.find(",dominated,") != std::string::npos || row.find(",infeasible,") != std::string::npos)
        << row;
    const auto cells = [&] {
      std::vector<std::string> c;
      std::istringstream in(row);
      for (std::string cell; std::getline(in, cell, ',');) c.push_back(cell);
      return c;
    }();
    ASSERT_GE(cells.size(), 12u) << row;
    EXPECT_EQ(cells[10], "3") << row;  // runs
    if (cells[2] != "infeasible") {
      EXPECT_GT(std::stod(cells[4]), 0.0) << row;  // v_forward
      EXPECT_GT(std::stod(cells[7]), 0.0) << row;  // cot
    }
  }
  EXPECT_GE(points, 1);
  EXPECT_LE(points, 3);  // front.max_points
  EXPECT_NE(slurp(dir / "front.md").find("| point | status | v_forward (max) ± 95 % | cot (min) ± 95 % |"),
            std::string::npos);
  EXPECT_NE(slurp(dir / "front.json").find("\"hypervolume\""), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "front.png") && fs::exists(dir / "results.csv"));

  // The same search on one thread: the same bytes.
  const fs::path one = work_dir() / "front_one_thread";
  fs::remove_all(one);
  ASSERT_EQ(
      gaitsweep("search --spec " + spec.string() + " --out " + one.string() + " --threads 1 --quiet").code,
      0);
  for (const char* f : {"results.jsonl", "front.csv", "front.json", "front.md"})
    EXPECT_EQ(slurp(one / f), slurp(dir / f)) << f;

  std::string misspelt = kFrontSpec;
  misspelt.replace(misspelt.find("\"cot\""), 5, "\"coat\"");
  write(spec, misspelt);
  const Outcome bad =
      gaitsweep("search --spec " + spec.string() + " --out " + (work_dir() / "front_bad").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("objectives[1].metric = \"coat\" is not a run metric; accepted: "),
            std::string::npos)
      << bad.err;
}

TEST(Cli, AMultiObjectiveSearchKilledAtARandomMomentResumesToTheSameFront) {
  // NSGA-II's 24 runs (22 logged: two children repeat a point already run), then its front's 9 fresh runs:
  // the kills span both, and the resumed front.csv is the uninterrupted one.
  expect_kills_resume_to_the_same_results("kill_front", kFrontSpec, 31, 29, 28, "front.csv");
}

TEST(Cli, SigintStopsWithExit130AndSaysHowToResume) {
  const fs::path spec = work_dir() / "small_int.json";
  write(spec, kSmallSpec);
  const fs::path dir = work_dir() / "interrupted";
  fs::remove_all(dir);
  const fs::path err = work_dir() / "sigint_err.txt";
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen(err.c_str(), "w", stderr);
    ::execl(GAITSWEEP_BIN, GAITSWEEP_BIN, "search", "--spec", spec.c_str(), "--out", dir.c_str(), "--quiet",
            "--batch", "1", "--threads", "1", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  EXPECT_TRUE(stop_at_first_result(pid, dir)) << "no run logged in 20 s";
  ::kill(pid, SIGINT);  // pending while frozen, delivered as it resumes
  ::kill(pid, SIGCONT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_NE(slurp(err).find("Run the same command again to resume"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "results.csv"));
}

// The smoke search ends validated: each gait's answer scored on fresh replicates beside its search-time
// score, the hand-tuned preset on the same replicates, printed and in summary.json.
TEST(Cli, ASearchEndsValidatedOnFreshReplicates) {
  const fs::path dir = work_dir() / "validated";
  fs::remove_all(dir);
  const Outcome o = gaitsweep("search --preset smoke --out " + dir.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("validated on fresh replicates"), std::string::npos) << o.out;
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  for (const nlohmann::json& g : summary["by_gait"]) {
    const nlohmann::json& v = g["validation"];
    ASSERT_TRUE(v.is_object()) << g.dump();
    const nlohmann::json& r = v["recommended"];
    EXPECT_GE(r["runs"].get<int>(), 8);
    EXPECT_EQ(r["runs"], v["fresh_replicates"]);
    EXPECT_LE(r["ci"][0].get<double>(), r["mean"].get<double>());
    EXPECT_EQ(v["incumbent"]["label"], g["gait"].get<std::string>() + "/hand (incumbent)");
    EXPECT_NE(o.out.find(r["label"].get<std::string>() + ": "), std::string::npos) << o.out;
    // The preset stands, or the answer beat it on paired replicates.
    if (!v["preset_stands"].get<bool>()) {
      EXPECT_GT(v["difference"]["ci"][0].get<double>(), 0.0) << v.dump(2);
    }
  }
  // The search's own best run is still the search's: no fresh replicate in it.
  EXPECT_LT(summary["by_gait"][0]["best"]["index"].get<std::uint64_t>(), 12u);
}

// The answer on a face of its range, said so, and "expand" searching past it: a trot of 1 s runs faster with
// longer steps, so d_step's upper bound binds; the grown search goes past it and the two answers are compared
// on the hold-out replicates both ran.
TEST(Cli, ABindingBoundIsNamedAndExpandSearchesPastIt) {
  const fs::path dir = work_dir() / "expand";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write(dir.string() + ".json", R"({"base": {"duration": 1.0, "stop_on_fall": true}, "gaits": ["trot"],
    "dimensions": [{"name": "d_step", "values": [0.02, 0.03]}], "starts": "per_point", "expand": true,
    "refine": {"keep": [2], "replicates": [2]},
    "validate": {"top": 2, "replicates": 2, "max_replicates": 4, "holdout": 3, "incumbent": false}})");
  fs::remove_all(dir);
  const Outcome o =
      gaitsweep("search --spec " + dir.string() + ".json --out " + dir.string() + " --threads 2");
  ASSERT_EQ(o.code, 0) << o.err << o.out;
  const nlohmann::json v = nlohmann::json::parse(slurp(dir / "summary.json"))["by_gait"][0]["validation"];
  EXPECT_EQ(v["recommended"]["point"]["d_step"], 0.03) << v.dump(1);
  ASSERT_FALSE(v["bounds"].empty()) << v.dump(1);
  EXPECT_EQ(v["bounds"][0]["dimension"], "d_step");
  EXPECT_NE(o.out.find("d_step at its upper bound 0.03 for the answer"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("claimed on 3 hold-out replicates"), std::string::npos) << o.out;
  // The grown search: d_step up to 0.05, its own folder, and the comparison on paired hold-out runs.
  EXPECT_NE(o.out.find("d_step: upper bound 0.03 -> 0.05"), std::string::npos) << o.out;
  const nlohmann::json grown = nlohmann::json::parse(slurp(dir / "expand" / "search.json"));
  EXPECT_EQ(grown["spec"]["dimensions"][0]["values"], nlohmann::json({0.02, 0.03, 0.04, 0.05}));
  const nlohmann::json rows = nlohmann::json::parse(slurp(dir / "expansion.json"));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0]["replicates"], "hold-out");
  EXPECT_EQ(rows[0]["difference"]["runs"], 3);
  EXPECT_GT(rows[0]["grown"]["point"]["d_step"].get<double>(), 0.03);  // longer steps again
  EXPECT_TRUE(rows[0]["grown"]["outside_original_ranges"].get<bool>());
  EXPECT_FALSE(rows[0]["verdict"].get<std::string>().empty());
  // Run again: everything is found in the folders, nothing simulated twice, the same comparison.
  const std::string before = slurp(dir / "expansion.json");
  const Outcome again =
      gaitsweep("search --spec " + dir.string() + ".json --out " + dir.string() + " --threads 1");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(slurp(dir / "expansion.json"), before);
}

// A raced search end to end: the candidate table, the best candidate with its uncertainty, the report.
TEST(Cli, ARacedSearchReportsCandidatesOverReplicates) {
  const fs::path dir = work_dir() / "race";
  fs::remove_all(dir);
  const Outcome o = gaitsweep("search --preset smoke-race --no-validate --out " + dir.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("score +- std. error"), std::string::npos) << o.out;
  const std::string csv = slurp(dir / "candidates.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 10);  // header + the 3 x 3 points
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  const nlohmann::json& best = summary["by_gait"][0]["best_candidate"];
  EXPECT_EQ(best["runs"], 8);  // a last survivor of the race
  EXPECT_GT(best["std_error"].get<double>(), 0.0);
  EXPECT_EQ(summary["runs"], 9 * 2 + 5 * 2 + 3 * 4);
  ASSERT_EQ(gaitsweep("report " + dir.string()).code, 0);
  EXPECT_NE(slurp(dir / "report.md").find("Best candidates per gait, over their replicates"),
            std::string::npos);
}

TEST(Cli, DryRunCountsTheSeedGrid) {
  const Outcome o = gaitsweep("search --preset seed-grid --out " + (work_dir() / "dry").string() +
                              " --dry-run --threads 2");
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("calibration: 32 runs spread over the space"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("472392 runs (78732 per gait x 6 gaits"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("estimated time"), std::string::npos);
  EXPECT_NE(o.out.find("% fell"), std::string::npos) << o.out;
}

// Issue 26, class 5: --baseline takes a gait's own variant ("hand": trot/hand beside trot) or any preset's
// name ("pronk": the pronk preset beside every gait), where "pronk" used to be refused as "trot/pronk".
TEST(Cli, ReportBaselinesAreVariantsOrPresets) {
  const fs::path dir = work_dir() / "baselines";
  fs::remove_all(dir);
  write(work_dir() / "baselines.json", kTinySpec);
  ASSERT_EQ(gaitsweep("search --spec " + (work_dir() / "baselines.json").string() + " --quiet --out " +
                      dir.string())
                .code,
            0);
  const Outcome o =
      gaitsweep("report " + dir.string() + " --baseline pronk --baseline hand --baseline-replicates 2");
  EXPECT_EQ(o.code, 0) << o.err;
  const std::string md = slurp(dir / "report.md");
  EXPECT_NE(md.find("| trot | pronk |"), std::string::npos) << md;
  EXPECT_NE(md.find("| walk | pronk |"), std::string::npos) << md;
  EXPECT_NE(md.find("| trot | trot/hand |"), std::string::npos) << md;
  EXPECT_NE(md.find("| walk | walk/hand |"), std::string::npos) << md;
  const Outcome bad = gaitsweep("report " + dir.string() + " --baseline canter");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("'canter' is unknown"), std::string::npos) << bad.err;
}

// Issue 26, class 6: a search in which runs failed (their simulation blew up) says so in its exit code, as
// run does: 1, after writing every output, the failures counted in summary.json. Here one logged run is
// made a failure (a blown-up simulation is hard to provoke on purpose) and the completed search resumed.
TEST(Cli, ASearchWithFailedRunsExitsOne) {
  const fs::path dir = work_dir() / "failed_runs";
  fs::remove_all(dir);
  ASSERT_EQ(gaitsweep("search --preset smoke --no-validate --quiet --out " + dir.string()).code, 0);
  std::string log = slurp(dir / "results.jsonl");
  const std::size_t at = log.find("\"status\":\"finished\"");
  ASSERT_NE(at, std::string::npos);
  log.replace(at, 19, "\"failure\":\"a blown-up simulation\",\"status\":\"failed\"");
  write(dir / "results.jsonl", log);
  const Outcome o = gaitsweep("search --preset smoke --no-validate --out " + dir.string());
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("1 of 24 runs failed"), std::string::npos) << o.err;
  const std::string summary = slurp(dir / "summary.json");
  EXPECT_NE(summary.find("\"failed\": 1"), std::string::npos) << summary;
  EXPECT_NE(o.out.find("24 runs in"), std::string::npos) << o.out;  // the outputs were written
}

// A dry run costs what its calibration costs, whatever the run count: 9.6e8 runs are counted and sampled in
// the time of 32 short runs (30 s is a bound no working dry run comes near; the run-by-run walk took
// minutes), and a count past the cap is refused before anything runs.
TEST(Cli, DryRunOfHugeCountsIsBoundedAndTheCapIsNamed) {
  const fs::path spec = work_dir() / "huge.json";
  write(spec, R"({"gaits": ["trot"], "base": {"duration": 0.05}, "replicates": 240000000,
                  "dimensions": [{"name": "g_c", "values": [0.04, 0.05]}, {"name": "h", "values": [0.25, 0.26]}]})");
  Outcome o = gaitsweep("search --spec " + spec.string() + " --out " + (work_dir() / "huge").string() +
                            " --dry-run --threads 2",
                        30);
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("960000000 runs (960000000 per gait x 1 gaits"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("calibration: 32 runs spread over the space"), std::string::npos) << o.out;
  write(
      spec,
      R"({"gaits": ["trot"], "replicates": 4294967296, "dimensions": [{"name": "g_c", "values": [0.04]}]})");
  o = gaitsweep("search --spec " + spec.string() + " --out " + (work_dir() / "huge2").string() +
                " --dry-run");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("more than 1000000000 runs"), std::string::npos) << o.err;
}

}  // namespace

namespace {

TEST(CliBench, GaitSuitePassesTheShippedExpectationsAndWritesJunit) {
  const fs::path junit = work_dir() / "bench.xml", json = work_dir() / "bench.json";
  const Outcome o = gaitsweep("bench --suite gaits --junit " + junit.string() + " --json " + json.string());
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
  Outcome c = gaitsweep(gaits + json.string());
  EXPECT_EQ(c.code, 0) << c.out << c.err;  // deterministic runs: every value equals its baseline
  ASSERT_EQ(j["gait_checks"][0]["name"].get<std::string>().rfind("trot.", 0), 0u) << j["gait_checks"][0];
  j["gait_checks"][0]["value"] = j["gait_checks"][0]["value"].get<double>() * 2 + 1;
  const fs::path moved = work_dir() / "bench_moved.json", other = work_dir() / "bench_throughput.json";
  write(moved, j.dump());
  c = gaitsweep(gaits + moved.string());
  EXPECT_EQ(c.code, 1) << c.out << c.err;
  EXPECT_NE(c.out.find("against a baseline of"), std::string::npos) << c.out;
  write(other, R"({"figures": {"standing_steps_per_s_300": {"median": 1}}})");
  c = gaitsweep("bench --suite gaits --compare " + other.string());
  EXPECT_EQ(c.code, 2) << c.out << c.err;
  EXPECT_NE(c.err.find("gait_checks is missing"), std::string::npos) << c.err;
  EXPECT_TRUE(c.out.empty()) << c.out;  // refused before any run
}

TEST(CliBench, AGaitLeavingItsBandFailsTheRunAndTheJunitCase) {
  const fs::path exp = work_dir() / "expectations.json", junit = work_dir() / "bench_fail.xml";
  write(exp, R"({"duration": 2.0, "checks": [{"preset": "trot", "fallen": false, "v_base": [5.0, 6.0]}]})");
  const Outcome o =
      gaitsweep("bench --suite gaits --expectations " + exp.string() + " --junit " + junit.string());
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
  Outcome o = gaitsweep("bench --quick --compare " + shape.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("figures is missing or not an object"), std::string::npos) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;  // refused before any figure was measured
  write(shape, R"({"figures": {"standing_steps_per_s_300": {"median": "fast"}}})");
  o = gaitsweep("bench --quick --compare " + shape.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("figures.standing_steps_per_s_300.median is missing or not a number"),
            std::string::npos)
      << o.err;
  write(foreign, R"({"figures": {"nothing_like_it": {"median": 1}}})");
  const fs::path junit = work_dir() / "gate.xml";
  fs::remove(junit);
  o = gaitsweep("bench --quick --suite throughput --compare " + foreign.string() + " --junit " +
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
      gaitsweep("bench --quick --suite throughput --compare " + base.string() + " --tolerance 10");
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

}  // namespace

namespace {

TEST(CliReports, ReportOfASearchFolder) {
  const fs::path spec = work_dir() / "report_spec.json", out = work_dir() / "report_search";
  fs::remove_all(out);
  write(spec, kSmallSpec);
  ASSERT_EQ(gaitsweep("search --quiet --spec " + spec.string() + " --out " + out.string()).code, 0);
  const Outcome o = gaitsweep("report " + out.string());
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string md = slurp(out / "report.md");
  EXPECT_NE(md.find("| trot | 10 |"), std::string::npos) << md;  // 6 of the search, 4 of its validation
  EXPECT_NE(md.find("![objective against g_c](plots/sensitivity_g_c.png)"), std::string::npos);
  EXPECT_GT(fs::file_size(out / "plots" / "sensitivity_h.png"), 5000u);
  EXPECT_EQ(gaitsweep("report " + (work_dir() / "nowhere").string()).code, 2);
}

TEST(CliReports, TablesBesideTheSeedsNumbers) {
  const fs::path out = work_dir() / "tables";
  const Outcome o = gaitsweep("tables --duration 1 --replicates 2 --out " + out.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("(2 replicates per cell)"), std::string::npos) << o.out;
  const std::string md = slurp(out / "tables.md");
  EXPECT_NE(md.find(" ± "), std::string::npos);  // mean ± sd over the replicates
  EXPECT_NE(md.find("Every figure shows one run: replicate 0"), std::string::npos);
  EXPECT_NE(md.find("### Seed Table I: trot"), std::string::npos);
  EXPECT_NE(md.find("| v_base [m/s] |"), std::string::npos);
  EXPECT_NE(md.find("| 0.6561 |"), std::string::npos);  // the seed's Table I Cartesian PD speed
  EXPECT_NE(md.find("Froude"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(slurp(out / "tables.json"));
  EXPECT_EQ(j.size(), 11u);
  EXPECT_TRUE(j[0]["cells"][6]["ours"].is_number());
  EXPECT_EQ(j[0]["cells"][6]["replicates"], 2);
  EXPECT_TRUE(j[0]["cells"][6]["ours_std"].is_number());
  for (const char* f :
       {"fig10_cpg_states_trot", "fig11_footfall_trot", "fig26_heading", "fig27_attitude_boxes"})
    EXPECT_GT(fs::file_size(out / "plots" / (std::string(f) + ".png")), 5000u) << f;
}

}  // namespace

namespace {

// Issue 14, class 1: one search per folder. A second search into a folder in use exits 2 naming the holder;
// the lock dies with its process (kill -9 leaves none behind).
TEST(CliReliability, ASecondSearchIntoAFolderInUseIsRefused) {
  const fs::path spec = work_dir() / "lock.json", dir = work_dir() / "locked";
  write(spec, kKillSpec);
  fs::remove_all(dir);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(GAITSWEEP_BIN, GAITSWEEP_BIN, "search", "--spec", spec.c_str(), "--out", dir.c_str(), "--quiet",
            "--batch", "1", "--threads", "1", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  EXPECT_TRUE(stop_at_first_result(pid, dir)) << "no run logged in 20 s";  // holding the lock, frozen
  const Outcome second = gaitsweep("search --spec " + spec.string() + " --out " + dir.string() + " --quiet");
  EXPECT_EQ(second.code, 2);
  EXPECT_NE(second.err.find("is in use by another gaitsweep (pid " + std::to_string(pid) + ")"),
            std::string::npos)
      << second.err;
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const Outcome resumed = gaitsweep("search --spec " + spec.string() + " --out " + dir.string() + " --quiet");
  EXPECT_EQ(resumed.code, 0) << resumed.err;
  const std::string log = slurp(dir / "results.jsonl");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 32);  // every run once
}

// Issue 14, class 2: a line of another search appended to the log is named and never counted.
TEST(CliReliability, AForeignLineInTheLogIsNotCounted) {
  const fs::path spec = work_dir() / "foreign.json", dir = work_dir() / "foreign",
                 other = work_dir() / "other";
  write(spec, kSmallSpec);
  fs::remove_all(dir);
  fs::remove_all(other);
  ASSERT_EQ(gaitsweep("search --quiet --spec " + spec.string() + " --out " + dir.string()).code, 0);
  const std::string clean = slurp(dir / "results.csv");
  // A line from a different search (another duration): same index, another run id, a huge objective.
  write(
      work_dir() / "other.json",
      R"({"base": {"duration": 0.3}, "gaits": ["trot"], "dimensions": [{"name": "g_c", "values": [0.05]}]})");
  ASSERT_EQ(gaitsweep("search --quiet --no-validate --spec " + (work_dir() / "other.json").string() +
                      " --out " + other.string())
                .code,
            0);
  nlohmann::json foreign = nlohmann::json::parse(slurp(other / "results.jsonl"));
  foreign["objective"] = 1e9;
  std::ofstream(dir / "results.jsonl", std::ios::app) << foreign.dump() << '\n';
  const Outcome o = gaitsweep("search --spec " + spec.string() + " --out " + dir.string());
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("not counted"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("results.jsonl:"), std::string::npos) << o.err;
  EXPECT_EQ(slurp(dir / "results.csv"), clean);  // the CSV and the best are those of the search alone
  EXPECT_EQ(o.out.find("1000000000"), std::string::npos) << o.out;
}

}  // namespace

namespace {

bool mentions(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

// Issue 14, class 5: files. A folder where a file is expected, or an output location that cannot exist, is
// refused before any run (exit 2, naming the option and the path); a write that fails (a full device) is
// exit 1 naming the path and the cause; a regular file is written through a temporary file and renamed.
TEST(CliReliability, FilesAreCheckedBeforeAnyRunAndEveryWriteIsChecked) {
  const fs::path dir = work_dir() / "files";
  fs::remove_all(dir);
  fs::create_directories(dir / "a_folder");
  write(dir / "a_file", "x");
  Outcome o = gaitsweep("search --spec " + (dir / "a_folder").string() + " --out " + (dir / "s").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "--spec = '" + (dir / "a_folder").string() + "': is a folder")) << o.err;
  o = gaitsweep("search --preset smoke --out " + (dir / "a_file" / "sub").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "--out = ") && mentions(o.err, "is not a folder")) << o.err;
  EXPECT_FALSE(fs::exists(dir / "s"));
  // Checked before the run: nothing was simulated, nothing printed on stdout.
  o = gaitsweep("run --duration 0.1 --json " + (dir / "missing" / "r.json").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "--json = ") && mentions(o.err, "does not exist")) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
  o = gaitsweep("run --duration 0.1 --trace " + (dir / "a_folder").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "--trace = ") && mentions(o.err, "is a folder")) << o.err;
  o = gaitsweep("bench --quick --suite gaits --junit " + (dir / "a_folder").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "--junit = ")) << o.err;
  // A full device: exit 1 with the path and the cause, for the JSON and for the trace.
  for (const char* option : {"--json", "--trace"}) {
    o = gaitsweep(std::string("run --duration 0.1 ") + option + " /dev/full");
    EXPECT_EQ(o.code, 1) << option;
    EXPECT_TRUE(mentions(o.err, "cannot write '/dev/full': No space left on device")) << option << o.err;
  }
  // Standard output on a full device: what the command printed is lost, so it fails (exit 1) and says so.
  {
    const fs::path err = dir / "stdout_full_err.txt";
    const int status = std::system(
        (std::string(GAITSWEEP_BIN) + " run --duration 0.1 >/dev/full 2>" + err.string()).c_str());
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 1);
    EXPECT_TRUE(mentions(slurp(err), "cannot write to standard output: No space left on device"))
        << slurp(err);
    const int fine =
        std::system((std::string(GAITSWEEP_BIN) + " run --duration 0.1 >/dev/null 2>&1").c_str());
    EXPECT_EQ(WIFEXITED(fine) ? WEXITSTATUS(fine) : -1, 0);
  }
  // A completed write leaves the file and no temporary beside it.
  o = gaitsweep("run --duration 0.1 --json " + (dir / "r.json").string() + " --trace " +
                (dir / "t.csv").string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "r.json"))["scenario"]["duration"], 0.1);
  const std::string trace = slurp(dir / "t.csv");
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), 101);  // header + 100 steps
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_FALSE(mentions(e.path().filename().string(), ".tmp-")) << e.path();
}

// Issue 14, class 4: parsers with limits. Deep nesting is refused by depth, not by a stack overflow; negative
// counts are refused instead of wrapping.
TEST(CliReliability, ParsersHaveLimits) {
  const fs::path dir = work_dir() / "limits";
  fs::create_directories(dir);
  const std::size_t depth = 100000;
  write(dir / "deep.json", "{\"base\": " + std::string(depth, '[') + std::string(depth, ']') + "}");
  Outcome o = gaitsweep("search --spec " + (dir / "deep.json").string() + " --out " + (dir / "s").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "nested deeper than 64 levels")) << o.err;
  write(dir / "deep_params.json", std::string(depth, '[') + std::string(depth, ']'));
  o = gaitsweep("run --params " + (dir / "deep_params.json").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "nested deeper than 64 levels")) << o.err;
  for (const char* bad : {"--batch -1", "--batch 0", "--threads -1", "--trials -1"}) {
    o = gaitsweep(std::string("search --preset smoke --dry-run --out ") + (dir / "s").string() + " " + bad);
    EXPECT_EQ(o.code, 2) << bad;
    EXPECT_TRUE(mentions(o.err, std::string(bad).substr(0, std::string(bad).find(' ')) + ": Value"))
        << bad << ": " << o.err;
  }
  o = gaitsweep("report " + (dir / "s").string() + " --top -1");
  EXPECT_EQ(o.code, 2);
}

// Issue 14, class 8: nothing ambiguous passes silently. Repeated values in a dimension are refused; a report
// of an empty or torn log says so (exit 2) instead of writing an empty page; a trace without rows cannot be
// plotted (exit 2).
TEST(CliReliability, SilentAmbiguityIsNamed) {
  const fs::path dir = work_dir() / "ambiguity";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write(dir / "repeated.json",
        R"({"base": {"duration": 0.2}, "gaits": ["trot"],
            "dimensions": [{"name": "g_c", "values": [0.05, 0.06, 0.05]}]})");
  Outcome o =
      gaitsweep("search --spec " + (dir / "repeated.json").string() + " --out " + (dir / "r").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "values[2] = 0.05 repeats values[0]")) << o.err;
  write(dir / "labels.json",
        R"({"base": {"duration": 0.2}, "gaits": ["trot"],
            "dimensions": [{"name": "terrain", "values": ["flat", "boxes", "flat"]}]})");
  o = gaitsweep("search --spec " + (dir / "labels.json").string() + " --out " + (dir / "r").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "values[2] = \"flat\" repeats values[0]")) << o.err;

  write(dir / "small.json", kSmallSpec);
  const fs::path s = dir / "s";
  ASSERT_EQ(gaitsweep("search --quiet --spec " + (dir / "small.json").string() + " --out " + s.string()).code,
            0);
  const std::string log = slurp(s / "results.jsonl");
  write(s / "results.jsonl", log.substr(0, 120));  // a torn first line, nothing else
  o = gaitsweep("report " + s.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "ignored 1 torn line(s)")) << o.err;
  EXPECT_TRUE(mentions(o.err, "holds no run of this search")) << o.err;
  EXPECT_FALSE(fs::exists(s / "report.md"));
  fs::remove(s / "results.jsonl");
  o = gaitsweep("report " + s.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "holds no run of this search")) << o.err;

  write(dir / "header_only.csv", "t,theta_0\n");
  o = gaitsweep("plot " + (dir / "header_only.csv").string() + " --out " + (dir / "plots").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "a header but no rows")) << o.err;
  o = gaitsweep("plot " + (dir / "missing.csv").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "no such file")) << o.err;
}

}  // namespace

namespace {

// Issue 26, class 1: a results folder cannot be turned against its owner. Whoever can write into a shared
// folder may plant links; a search, a merge or a training refuses them by name (exit 2) before it writes,
// and every link's target is left exactly as it was.
TEST(CliReliability, LinksInAResultsFolderAreRefusedAndTheirTargetsKept) {
  const fs::path dir = work_dir() / "links";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string owners = "the owner's file\nits last line, without a newline";
  for (const char* name : {"results.jsonl", ".gaitsweep.lock", "search.json"}) {
    const fs::path victim = dir / (std::string("victim-") + name);
    write(victim, owners);
    const fs::path out = dir / (std::string("out-") + name);
    fs::create_directories(out);
    fs::create_symlink(victim, out / name);
    const Outcome o = gaitsweep("search --preset smoke --out " + out.string());
    EXPECT_EQ(o.code, 2) << name << ": " << o.err;
    EXPECT_TRUE(mentions(o.err, (out / name).string() + " is a symbolic link")) << o.err;
    EXPECT_EQ(slurp(victim), owners) << name;
    EXPECT_FALSE(fs::exists(out / "results.csv")) << name;  // nothing ran
  }
  // A dangling link makes no file anywhere; a merge into a folder with a linked log is refused too.
  fs::create_directories(dir / "dangling");
  fs::create_symlink(dir / "nowhere.jsonl", dir / "dangling" / "results.jsonl");
  Outcome o = gaitsweep("search --preset smoke --out " + (dir / "dangling").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_FALSE(fs::exists(dir / "nowhere.jsonl"));
  write(dir / "tiny.json", kTinySpec);
  o = gaitsweep("search --spec " + (dir / "tiny.json").string() + " --no-validate --quiet --out " +
                (dir / "shard").string());
  ASSERT_EQ(o.code, 0) << o.err;
  o = gaitsweep("merge " + (dir / "shard").string() + " --out " + (dir / "dangling").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "results.jsonl is a symbolic link")) << o.err;
  EXPECT_FALSE(fs::exists(dir / "nowhere.jsonl"));
  // --out itself a link to nothing, or a loop of links: named, exit 2, not a raw filesystem error.
  fs::create_symlink(dir / "no-folder", dir / "out-dangling");
  fs::create_symlink(dir / "out-loop", dir / "out-loop");
  o = gaitsweep("search --preset smoke --out " + (dir / "out-dangling").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "is a symbolic link to nothing")) << o.err;
  EXPECT_FALSE(fs::exists(dir / "no-folder"));
  o = gaitsweep("search --preset smoke --out " + (dir / "out-loop" / "sub").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "is a loop of symbolic links")) << o.err;
}

// Issue 26, class 3: commands never overwrite a folder they do not own. A merge into another complete search
// is refused (its results stay), as a search into a training folder is; the same search merged again is not.
TEST(CliReliability, CommandsRefuseFoldersOfAnotherKindOrSearch) {
  const fs::path dir = work_dir() / "owners";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write(dir / "tiny.json", kTinySpec);
  write(dir / "other.json", kOtherTinySpec);
  ASSERT_EQ(gaitsweep("search --spec " + (dir / "tiny.json").string() + " --no-validate --quiet --out " +
                      (dir / "one").string())
                .code,
            0);
  ASSERT_EQ(gaitsweep("search --spec " + (dir / "other.json").string() + " --no-validate --quiet --out " +
                      (dir / "other").string())
                .code,
            0);
  const std::string other_log = slurp(dir / "other" / "results.jsonl");
  Outcome o = gaitsweep("merge " + (dir / "one").string() + " --out " + (dir / "other").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "holds another search")) << o.err;
  EXPECT_EQ(slurp(dir / "other" / "results.jsonl"), other_log);
  o = gaitsweep("merge " + (dir / "one").string() + " --out " + (dir / "merged").string());
  ASSERT_EQ(o.code, 0) << o.err;
  o = gaitsweep("merge " + (dir / "one").string() + " --out " + (dir / "merged").string());
  EXPECT_EQ(o.code, 0) << o.err;  // the same search again
  EXPECT_EQ(slurp(dir / "merged" / "results.jsonl"), slurp(dir / "one" / "results.jsonl"));
  fs::create_directories(dir / "training");
  write(dir / "training" / "train.json", "{}");
  o = gaitsweep("search --preset smoke --out " + (dir / "training").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "holds a training")) << o.err;
  EXPECT_FALSE(fs::exists(dir / "training" / "results.jsonl"));
  o = gaitsweep("merge " + (dir / "one").string() + " --out " + (dir / "training").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "holds a training")) << o.err;
}

// Issue 26, class 5: a trace whose pose is not a number is named (row and column), not drawn as a blank page.
TEST(CliReliability, AReplayOfATraceWithoutAPoseIsRefused) {
  const fs::path dir = work_dir() / "nan_trace";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_EQ(gaitsweep("run --duration 0.05 --trace " + (dir / "t.csv").string()).code, 0);
  std::istringstream in(slurp(dir / "t.csv"));
  std::string header, first, rest, line;
  std::getline(in, header);
  std::getline(in, first);
  while (std::getline(in, line)) rest += line + "\n";
  // base_x of the first row becomes nan.
  std::vector<std::string> fields;
  std::stringstream h(header), f(first);
  std::string name, value;
  std::size_t column = 0, k = 0;
  while (std::getline(h, name, ',')) column = name == "base_x" ? k : column, ++k;
  while (std::getline(f, value, ',')) fields.push_back(value);
  ASSERT_GT(column, 0u);
  fields[column] = "nan";
  std::string broken = header + "\n";
  for (std::size_t i = 0; i < fields.size(); ++i) broken += (i ? "," : "") + fields[i];
  write(dir / "t.csv", broken + "\n" + rest);
  const Outcome o = gaitsweep("replay " + (dir / "t.csv").string() + " --out " + (dir / "r.html").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "row 2, column 'base_x' is not finite")) << o.err;
  EXPECT_FALSE(fs::exists(dir / "r.html"));
}

}  // namespace

namespace {

// A 300 kB file system of its own (tmpfs), where a test may run a disk full; empty where mounting is not
// allowed (not root, or a container without the capability), and the test then skips.
struct TinyDisk {
  fs::path dir;
  TinyDisk() {
    const fs::path d = work_dir() / "tiny_disk";
    fs::create_directories(d);
    if (std::system(("mount -t tmpfs -o size=300k tmpfs " + d.string() + " >/dev/null 2>&1").c_str()) == 0)
      dir = d;
  }
  ~TinyDisk() {
    if (!dir.empty()) (void)std::system(("umount " + dir.string() + " >/dev/null 2>&1").c_str());
  }
};

// PLplot reports no write error: on a full disk a figure was cut short (and committed), or blamed on a
// missing driver. Now a figure that is not whole is refused with the system's reason, and nothing is left
// half-written.
TEST(Cli, AFigureOnAFullDiskNamesTheCauseAndLeavesNoPartialFile) {
  const fs::path trace = work_dir() / "full_disk_trace.csv";
  ASSERT_EQ(gaitsweep("run --duration 0.5 --trace " + trace.string()).code, 0);
  const TinyDisk disk;
  if (disk.dir.empty()) GTEST_SKIP() << "no tmpfs mount allowed here";
  const Outcome o = gaitsweep("plot " + trace.string() + " --out " + (disk.dir / "plots").string());
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_TRUE(mentions(o.err, "No space left on device")) << o.err;
  EXPECT_FALSE(mentions(o.err, "driver")) << o.err;
  for (const fs::directory_entry& e : fs::directory_iterator(disk.dir / "plots")) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
    const std::string ext = e.path().extension().string();
    const std::string bytes = slurp(e.path());
    if (ext == ".svg") {
      EXPECT_NE(bytes.rfind("</svg>"), std::string::npos) << e.path() << " is cut short";
    }
    if (ext == ".png") {
      EXPECT_EQ(bytes.substr(bytes.size() - 8, 4), "IEND") << e.path() << " is cut short";
    }
  }
}

}  // namespace
