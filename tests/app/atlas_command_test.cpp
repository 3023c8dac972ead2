// gaitsweep atlas end to end: killed with SIGKILL at random moments and resumed, its folder's files are the
// uninterrupted run's byte for byte; bad options exit 2 naming the option.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "app/cli_support.hpp"
#include "gaits/random.hpp"

namespace {
using namespace gaitsweep::testing;

fs::path scratch() {
  return gaitsweep::testing::scratch_dir("atlas_cli");
}

Outcome atlas(const std::string& args) {
  return run_gaitsweep("atlas " + args);
}

// Two gaits, 8 points on 2 replicates (32 screen runs), a front stage of 4 + 4 points on one run per gait
// (16 runs, fewer where a child repeats a point), then the cells' fresh, hold-out and preset lines.
const char* kSpec = R"({"base": {"duration": 0.8, "stop_on_fall": true}, "gaits": ["trot/hand", "walk/hand"],
  "dimensions": [{"name": "omega_swing", "min": 25, "max": 120, "log": true},
                 {"name": "omega_stance", "min": 12, "max": 50}],
  "sampler": "lhs", "trials": 8, "replicates": 2, "starts": "per_point", "validate": false})";
const char* kSettings =
    "--band 0.2 --contenders 2 --fresh 2 --holdout 3 --front-popsize 4 --front-generations 1 "
    "--front-replicates 1";

std::size_t lines_in(const fs::path& p) {
  if (!fs::exists(p)) return 0;
  const std::string text = slurp(p);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}
std::size_t logged(const fs::path& dir) {
  return lines_in(dir / "screen" / "results.jsonl") + lines_in(dir / "front" / "results.jsonl") +
         lines_in(dir / "cells.jsonl");
}

const char* kFiles[] = {
    "atlas-spec.json",      "cells.jsonl",        "atlas.json",          "atlas.csv",        "atlas.md",
    "screen/results.jsonl", "screen/search.json", "front/results.jsonl", "front/search.json"};

TEST(AtlasCommand, KilledAtRandomMomentsAndResumedItsFilesAreTheUninterruptedOnes) {
  const fs::path spec = scratch() / "spec.json";
  std::ofstream(spec) << kSpec;
  const fs::path whole = scratch() / "whole";
  fs::remove_all(whole);
  const std::string args = "--spec " + spec.string() + " " + kSettings + " --threads 2 --out ";
  const Outcome full = atlas(args + whole.string());
  ASSERT_EQ(full.code, 0) << full.err;
  EXPECT_NE(full.out.find("| speed band | cheapest gait |"), std::string::npos) << full.out;
  const std::size_t total = logged(whole);
  ASSERT_GT(total, 46u);  // 32 screen runs, 12 or more of the front stage, and the cells' lines

  gaitsweep::gaits::SplitMix64 rng(40);  // fixed: a failing moment replays
  for (int attempt = 0; attempt < 3; ++attempt) {
    const fs::path dir = scratch() / ("killed" + std::to_string(attempt));
    fs::remove_all(dir);
    const pid_t pid = ::fork();
    if (pid == 0) {
      const std::string out = dir.string();
      ::execl(GAITSWEEP_BIN, GAITSWEEP_BIN, "atlas", "--spec", spec.c_str(), "--band", "0.2", "--contenders",
              "2", "--fresh", "2", "--holdout", "3", "--front-popsize", "4", "--front-generations", "1",
              "--front-replicates", "1", "--threads", "2", "--out", out.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // A moment anywhere in the screen or the cells' stages (short of the last tenth, so that the 2 ms after
    // it cannot finish the atlas): after some logged lines (polled), frozen at once, then up to 2 ms more of
    // whatever it does next, a write included.
    const std::size_t at = 1 + static_cast<std::size_t>(rng.uniform(0, 0.9 * static_cast<double>(total - 1)));
    for (int i = 0; i < 200000 && logged(dir) < at; ++i)
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    ::kill(pid, SIGSTOP);
    ::kill(pid, SIGCONT);
    std::this_thread::sleep_for(std::chrono::microseconds(static_cast<int>(rng.uniform(0, 2000))));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    EXPECT_LT(logged(dir), total) << "attempt " << attempt << ": the kill landed after the atlas finished";
    const Outcome resumed = atlas(args + dir.string());
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    for (const char* f : kFiles)
      EXPECT_EQ(slurp(dir / f), slurp(whole / f))
          << f << ", attempt " << attempt << " (killed after " << at << " lines)";
  }
}

TEST(AtlasCommand, BadOptionsExitTwoNamingTheOption) {
  const fs::path out = scratch() / "bad";
  Outcome o = atlas("--band -0.1 --out " + out.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--band = -0.1 is out of range; accepted: 0 < band <= 10"), std::string::npos)
      << o.err;
  o = atlas("--gait canter --out " + out.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("canter"), std::string::npos) << o.err;
  o = atlas("--preset seed-space --out " + out.string());  // an adaptive search, with a validation
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("atlas screen: the sampler must be a fixed design"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out / "cells.jsonl"));
}

}  // namespace
