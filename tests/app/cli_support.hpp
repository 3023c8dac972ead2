#pragma once
// What the end-to-end tests of the gaitsweep binary share: running it, the specs several commands' tests use,
// and waiting for a search's log to reach a moment to interrupt it at.

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "test_support.hpp"

namespace gaitsweep::testing {
namespace fs = std::filesystem;

struct Outcome {
  int code = -1;
  std::string out, err;
};

inline fs::path work_dir() {
  return gaitsweep::testing::scratch_dir("cli");
}

// Runs gaitsweep ARGS; with a bound, coreutils' timeout ends it after that many seconds (exit 124).
inline Outcome run_gaitsweep(const std::string& args, int bound_seconds = 0) {
  const fs::path out = work_dir() / "stdout.txt", err = work_dir() / "stderr.txt";
  const std::string cmd = (bound_seconds > 0 ? "timeout " + std::to_string(bound_seconds) + " " : "") +
                          std::string(GAITSWEEP_BIN) + " " + args + " >" + out.string() + " 2>" +
                          err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

inline void write(const fs::path& p, const std::string& text) {
  std::ofstream o(p);
  o << text;
}

inline const char* const kSmallSpec = R"({"base": {"duration": 1.0, "stop_on_fall": true},
  "gaits": ["trot", "walk"],
  "dimensions": [{"name": "g_c", "values": [0.04, 0.05, 0.06]}, {"name": "h", "values": [0.25, 0.27]}],
  "validate": {"top": 1, "replicates": 2, "max_replicates": 2}})";

// Four half-second runs (trot and walk at two g_c), and two others: finished searches for the tests that
// need one to exist (their folders, owners, logs and reports), not its results.
inline const char* const kTinySpec = R"({"base": {"duration": 0.5}, "gaits": ["trot", "walk"],
  "dimensions": [{"name": "g_c", "values": [0.04, 0.05]}]})";
inline const char* const kOtherTinySpec = R"({"base": {"duration": 0.5}, "gaits": ["trot"],
  "dimensions": [{"name": "h", "values": [0.25, 0.27]}]})";

// The complete lines of the search log in `dir`.
inline std::size_t logged_lines(const fs::path& dir) {
  const std::string log = slurp(dir / "results.jsonl");
  return static_cast<std::size_t>(std::count(log.begin(), log.end(), '\n'));
}

// Polls (every 0.2 ms) until the log holds at least `lines` complete lines, then freezes the process at once
// with SIGSTOP: wherever the kill lands, it lands before the search can finish, however fast the machine.
inline void stop_after_lines(pid_t pid, const fs::path& dir, std::size_t lines) {
  for (int i = 0; i < 200000 && logged_lines(dir) < lines; ++i)
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  ::kill(pid, SIGSTOP);
}

// Waits (up to 20 s) until the search `pid` writing into `dir` has logged its first run, then freezes it at
// once with SIGSTOP: a signal sent next lands mid-search however loaded the machine. False when it never got
// there.
inline bool stop_at_first_result(pid_t pid, const fs::path& dir) {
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
inline const char* const kKillSpec = R"({"base": {"duration": 1.0, "stop_on_fall": true},
  "gaits": ["trot", "walk"],
  "dimensions": [{"name": "g_c", "values": [0.04, 0.05, 0.06]}, {"name": "h", "values": [0.25, 0.26, 0.27, 0.28]}],
  "validate": {"top": 1, "replicates": 2, "max_replicates": 2}})";

inline bool mentions(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

}  // namespace gaitsweep::testing
