// `gaitsweep search` end to end: bad specs refused before any run, kills at random moments resumed to the
// same results, SIGINT, the validated answer, bounds and expand, multi-objective fronts, dry runs.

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

TEST(Cli, MalformedSpecIsRefusedBeforeAnyRun) {
  const fs::path spec = work_dir() / "bad_spec.json", out = work_dir() / "bad_out";
  fs::remove_all(out);
  write(spec,
        R"({"gaits": ["trot"], "dimensions": [{"name": "g_c", "min": 0.06, "max": 0.04, "step": 0.01}]})");
  const Outcome o = run_gaitsweep("search --spec " + spec.string() + " --out " + out.string());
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
  ASSERT_EQ(run_gaitsweep("search --spec " + spec.string() + " --out " + whole.string() + " --quiet").code,
            0);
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
        run_gaitsweep("search --spec " + spec.string() + " --out " + dir.string() + " --quiet");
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
  const Outcome o = run_gaitsweep("search --spec " + spec.string() + " --out " + dir.string());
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
      run_gaitsweep("search --spec " + spec.string() + " --out " + one.string() + " --threads 1 --quiet")
          .code,
      0);
  for (const char* f : {"results.jsonl", "front.csv", "front.json", "front.md"})
    EXPECT_EQ(slurp(one / f), slurp(dir / f)) << f;

  std::string misspelt = kFrontSpec;
  misspelt.replace(misspelt.find("\"cot\""), 5, "\"coat\"");
  write(spec, misspelt);
  const Outcome bad =
      run_gaitsweep("search --spec " + spec.string() + " --out " + (work_dir() / "front_bad").string());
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
  const Outcome o = run_gaitsweep("search --preset smoke --out " + dir.string());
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
      run_gaitsweep("search --spec " + dir.string() + ".json --out " + dir.string() + " --threads 2");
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
      run_gaitsweep("search --spec " + dir.string() + ".json --out " + dir.string() + " --threads 1");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(slurp(dir / "expansion.json"), before);
}

// A raced search end to end: the candidate table, the best candidate with its uncertainty, the report.
TEST(Cli, ARacedSearchReportsCandidatesOverReplicates) {
  const fs::path dir = work_dir() / "race";
  fs::remove_all(dir);
  const Outcome o = run_gaitsweep("search --preset smoke-race --no-validate --out " + dir.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("score +- std. error"), std::string::npos) << o.out;
  const std::string csv = slurp(dir / "candidates.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 10);  // header + the 3 x 3 points
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  const nlohmann::json& best = summary["by_gait"][0]["best_candidate"];
  EXPECT_EQ(best["runs"], 8);  // a last survivor of the race
  EXPECT_GT(best["std_error"].get<double>(), 0.0);
  EXPECT_EQ(summary["runs"], 9 * 2 + 5 * 2 + 3 * 4);
  ASSERT_EQ(run_gaitsweep("report " + dir.string()).code, 0);
  EXPECT_NE(slurp(dir / "report.md").find("Best candidates per gait, over their replicates"),
            std::string::npos);
}

TEST(Cli, DryRunCountsTheSeedGrid) {
  const Outcome o = run_gaitsweep("search --preset seed-grid --out " + (work_dir() / "dry").string() +
                                  " --dry-run --threads 2");
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("calibration: 32 runs spread over the space"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("472392 runs (78732 per gait x 6 gaits"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("estimated time"), std::string::npos);
  EXPECT_NE(o.out.find("% fell"), std::string::npos) << o.out;
}

// Issue 26, class 6: a search in which runs failed (their simulation blew up) says so in its exit code, as
// run does: 1, after writing every output, the failures counted in summary.json. Here one logged run is
// made a failure (a blown-up simulation is hard to provoke on purpose) and the completed search resumed.
TEST(Cli, ASearchWithFailedRunsExitsOne) {
  const fs::path dir = work_dir() / "failed_runs";
  fs::remove_all(dir);
  ASSERT_EQ(run_gaitsweep("search --preset smoke --no-validate --quiet --out " + dir.string()).code, 0);
  std::string log = slurp(dir / "results.jsonl");
  const std::size_t at = log.find("\"status\":\"finished\"");
  ASSERT_NE(at, std::string::npos);
  log.replace(at, 19, "\"failure\":\"a blown-up simulation\",\"status\":\"failed\"");
  write(dir / "results.jsonl", log);
  const Outcome o = run_gaitsweep("search --preset smoke --no-validate --out " + dir.string());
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
  Outcome o = run_gaitsweep("search --spec " + spec.string() + " --out " + (work_dir() / "huge").string() +
                                " --dry-run --threads 2",
                            30);
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("960000000 runs (960000000 per gait x 1 gaits"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("calibration: 32 runs spread over the space"), std::string::npos) << o.out;
  write(
      spec,
      R"({"gaits": ["trot"], "replicates": 4294967296, "dimensions": [{"name": "g_c", "values": [0.04]}]})");
  o = run_gaitsweep("search --spec " + spec.string() + " --out " + (work_dir() / "huge2").string() +
                    " --dry-run");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("more than 1000000000 runs"), std::string::npos) << o.err;
}

}  // namespace
