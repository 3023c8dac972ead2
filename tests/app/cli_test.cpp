// The gaitsweep binary across its commands: one search per folder, foreign lines, files checked before any
// run and every write checked, parsers' limits, ambiguity named, links and folders of another kind refused.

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
  const Outcome second =
      run_gaitsweep("search --spec " + spec.string() + " --out " + dir.string() + " --quiet");
  EXPECT_EQ(second.code, 2);
  EXPECT_NE(second.err.find("is in use by another gaitsweep (pid " + std::to_string(pid) + ")"),
            std::string::npos)
      << second.err;
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const Outcome resumed =
      run_gaitsweep("search --spec " + spec.string() + " --out " + dir.string() + " --quiet");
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
  ASSERT_EQ(run_gaitsweep("search --quiet --spec " + spec.string() + " --out " + dir.string()).code, 0);
  const std::string clean = slurp(dir / "results.csv");
  // A line from a different search (another duration): same index, another run id, a huge objective.
  write(
      work_dir() / "other.json",
      R"({"base": {"duration": 0.3}, "gaits": ["trot"], "dimensions": [{"name": "g_c", "values": [0.05]}]})");
  ASSERT_EQ(run_gaitsweep("search --quiet --no-validate --spec " + (work_dir() / "other.json").string() +
                          " --out " + other.string())
                .code,
            0);
  nlohmann::json foreign = nlohmann::json::parse(slurp(other / "results.jsonl"));
  foreign["objective"] = 1e9;
  std::ofstream(dir / "results.jsonl", std::ios::app) << foreign.dump() << '\n';
  const Outcome o = run_gaitsweep("search --spec " + spec.string() + " --out " + dir.string());
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("not counted"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("results.jsonl:"), std::string::npos) << o.err;
  EXPECT_EQ(slurp(dir / "results.csv"), clean);  // the CSV and the best are those of the search alone
  EXPECT_EQ(o.out.find("1000000000"), std::string::npos) << o.out;
}

// Issue 14, class 5: files. A folder where a file is expected, or an output location that cannot exist, is
// refused before any run (exit 2, naming the option and the path); a write that fails (a full device) is
// exit 1 naming the path and the cause; a regular file is written through a temporary file and renamed.
TEST(CliReliability, FilesAreCheckedBeforeAnyRunAndEveryWriteIsChecked) {
  const fs::path dir = work_dir() / "files";
  fs::remove_all(dir);
  fs::create_directories(dir / "a_folder");
  write(dir / "a_file", "x");
  Outcome o =
      run_gaitsweep("search --spec " + (dir / "a_folder").string() + " --out " + (dir / "s").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "--spec = '" + (dir / "a_folder").string() + "': is a folder")) << o.err;
  o = run_gaitsweep("search --preset smoke --out " + (dir / "a_file" / "sub").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "--out = ") && mentions(o.err, "is not a folder")) << o.err;
  EXPECT_FALSE(fs::exists(dir / "s"));
  // Checked before the run: nothing was simulated, nothing printed on stdout.
  o = run_gaitsweep("run --duration 0.1 --json " + (dir / "missing" / "r.json").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "--json = ") && mentions(o.err, "does not exist")) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
  o = run_gaitsweep("run --duration 0.1 --trace " + (dir / "a_folder").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "--trace = ") && mentions(o.err, "is a folder")) << o.err;
  o = run_gaitsweep("bench --quick --suite gaits --junit " + (dir / "a_folder").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "--junit = ")) << o.err;
  // A full device: exit 1 with the path and the cause, for the JSON and for the trace.
  for (const char* option : {"--json", "--trace"}) {
    o = run_gaitsweep(std::string("run --duration 0.1 ") + option + " /dev/full");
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
  o = run_gaitsweep("run --duration 0.1 --json " + (dir / "r.json").string() + " --trace " +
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
  Outcome o =
      run_gaitsweep("search --spec " + (dir / "deep.json").string() + " --out " + (dir / "s").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "nested deeper than 64 levels")) << o.err;
  write(dir / "deep_params.json", std::string(depth, '[') + std::string(depth, ']'));
  o = run_gaitsweep("run --params " + (dir / "deep_params.json").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "nested deeper than 64 levels")) << o.err;
  for (const char* bad : {"--batch -1", "--batch 0", "--threads -1", "--trials -1"}) {
    o = run_gaitsweep(std::string("search --preset smoke --dry-run --out ") + (dir / "s").string() + " " +
                      bad);
    EXPECT_EQ(o.code, 2) << bad;
    EXPECT_TRUE(mentions(o.err, std::string(bad).substr(0, std::string(bad).find(' ')) + ": Value"))
        << bad << ": " << o.err;
  }
  o = run_gaitsweep("report " + (dir / "s").string() + " --top -1");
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
      run_gaitsweep("search --spec " + (dir / "repeated.json").string() + " --out " + (dir / "r").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "values[2] = 0.05 repeats values[0]")) << o.err;
  write(dir / "labels.json",
        R"({"base": {"duration": 0.2}, "gaits": ["trot"],
            "dimensions": [{"name": "terrain", "values": ["flat", "boxes", "flat"]}]})");
  o = run_gaitsweep("search --spec " + (dir / "labels.json").string() + " --out " + (dir / "r").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "values[2] = \"flat\" repeats values[0]")) << o.err;

  write(dir / "small.json", kSmallSpec);
  const fs::path s = dir / "s";
  ASSERT_EQ(
      run_gaitsweep("search --quiet --spec " + (dir / "small.json").string() + " --out " + s.string()).code,
      0);
  const std::string log = slurp(s / "results.jsonl");
  write(s / "results.jsonl", log.substr(0, 120));  // a torn first line, nothing else
  o = run_gaitsweep("report " + s.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "ignored 1 torn line(s)")) << o.err;
  EXPECT_TRUE(mentions(o.err, "holds no run of this search")) << o.err;
  EXPECT_FALSE(fs::exists(s / "report.md"));
  fs::remove(s / "results.jsonl");
  o = run_gaitsweep("report " + s.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "holds no run of this search")) << o.err;

  write(dir / "header_only.csv", "t,theta_0\n");
  o = run_gaitsweep("plot " + (dir / "header_only.csv").string() + " --out " + (dir / "plots").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "a header but no rows")) << o.err;
  o = run_gaitsweep("plot " + (dir / "missing.csv").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(mentions(o.err, "no such file")) << o.err;
}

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
    const Outcome o = run_gaitsweep("search --preset smoke --out " + out.string());
    EXPECT_EQ(o.code, 2) << name << ": " << o.err;
    EXPECT_TRUE(mentions(o.err, (out / name).string() + " is a symbolic link")) << o.err;
    EXPECT_EQ(slurp(victim), owners) << name;
    EXPECT_FALSE(fs::exists(out / "results.csv")) << name;  // nothing ran
  }
  // A dangling link makes no file anywhere; a merge into a folder with a linked log is refused too.
  fs::create_directories(dir / "dangling");
  fs::create_symlink(dir / "nowhere.jsonl", dir / "dangling" / "results.jsonl");
  Outcome o = run_gaitsweep("search --preset smoke --out " + (dir / "dangling").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_FALSE(fs::exists(dir / "nowhere.jsonl"));
  write(dir / "tiny.json", kTinySpec);
  o = run_gaitsweep("search --spec " + (dir / "tiny.json").string() + " --no-validate --quiet --out " +
                    (dir / "shard").string());
  ASSERT_EQ(o.code, 0) << o.err;
  o = run_gaitsweep("merge " + (dir / "shard").string() + " --out " + (dir / "dangling").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "results.jsonl is a symbolic link")) << o.err;
  EXPECT_FALSE(fs::exists(dir / "nowhere.jsonl"));
  // --out itself a link to nothing, or a loop of links: named, exit 2, not a raw filesystem error.
  fs::create_symlink(dir / "no-folder", dir / "out-dangling");
  fs::create_symlink(dir / "out-loop", dir / "out-loop");
  o = run_gaitsweep("search --preset smoke --out " + (dir / "out-dangling").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "is a symbolic link to nothing")) << o.err;
  EXPECT_FALSE(fs::exists(dir / "no-folder"));
  o = run_gaitsweep("search --preset smoke --out " + (dir / "out-loop" / "sub").string());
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
  ASSERT_EQ(run_gaitsweep("search --spec " + (dir / "tiny.json").string() + " --no-validate --quiet --out " +
                          (dir / "one").string())
                .code,
            0);
  ASSERT_EQ(run_gaitsweep("search --spec " + (dir / "other.json").string() + " --no-validate --quiet --out " +
                          (dir / "other").string())
                .code,
            0);
  const std::string other_log = slurp(dir / "other" / "results.jsonl");
  Outcome o = run_gaitsweep("merge " + (dir / "one").string() + " --out " + (dir / "other").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "holds another search")) << o.err;
  EXPECT_EQ(slurp(dir / "other" / "results.jsonl"), other_log);
  o = run_gaitsweep("merge " + (dir / "one").string() + " --out " + (dir / "merged").string());
  ASSERT_EQ(o.code, 0) << o.err;
  o = run_gaitsweep("merge " + (dir / "one").string() + " --out " + (dir / "merged").string());
  EXPECT_EQ(o.code, 0) << o.err;  // the same search again
  EXPECT_EQ(slurp(dir / "merged" / "results.jsonl"), slurp(dir / "one" / "results.jsonl"));
  fs::create_directories(dir / "training");
  write(dir / "training" / "train.json", "{}");
  o = run_gaitsweep("search --preset smoke --out " + (dir / "training").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "holds a training")) << o.err;
  EXPECT_FALSE(fs::exists(dir / "training" / "results.jsonl"));
  o = run_gaitsweep("merge " + (dir / "one").string() + " --out " + (dir / "training").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "holds a training")) << o.err;
}

}  // namespace
