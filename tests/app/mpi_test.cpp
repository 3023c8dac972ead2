// The MPI executor end to end, under mpirun: the log of an MPI search is byte for byte the single-process
// one, for a grid with replicates and for an adaptive search; and a rank killed with SIGKILL (a worker or
// rank 0) loses nothing: rerunning the command resumes to the same results, every run once.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace {
namespace fs = std::filesystem;
using gaitsweep::testing::slurp;

fs::path work() {
  return gaitsweep::testing::scratch_dir("mpi");
}

// As root, on one machine, TBB inside the ranks, no network probing (README: "Past one machine"). In the
// sanitizer build the ranks keep ASan and UBSan but not LeakSanitizer: OpenMPI's runtime keeps allocations in
// plugins it unloads at exit, which LSan can neither attribute nor suppress (a no-op in other builds).
const std::string kMpirun =
    "ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\" "
    "mpirun --allow-run-as-root --oversubscribe --bind-to none --mca pml ob1 --mca btl self,vader";

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

std::string search(const fs::path& spec, const fs::path& out, bool mpi) {
  return (mpi ? kMpirun + " -np 3 " : std::string()) + GAITSWEEP_BIN + " search --quiet --spec " +
         spec.string() + " --out " + out.string() + (mpi ? " --mpi --threads 1" : "") + " >/dev/null 2>&1";
}

class Mpi : public ::testing::Test {
 protected:
  void SetUp() override {
    if (shell("command -v mpirun >/dev/null") != 0) GTEST_SKIP() << "no mpirun (apt-get install openmpi-bin)";
    const fs::path probe = work() / "probe";
    if (shell(std::string(GAITSWEEP_BIN) + " search --preset smoke --dry-run --mpi --out " + probe.string() +
              " 2>&1 | grep -q 'built without MPI'") == 0)
      GTEST_SKIP() << "gaitsweep built without MPI";
  }
};

const char* kReplicated = R"({"base": {"duration": 0.5, "controller": "both", "stop_on_fall": true},
  "gaits": ["trot", "pace"], "replicates": 3, "validate": false,
  "dimensions": [{"name": "g_c", "values": [0.04, 0.05, 0.06]}, {"name": "h", "values": [0.25, 0.27]}]})";

const char* kHalving = R"({"base": {"duration": 1.0, "stop_on_fall": true}, "gaits": ["trot"],
  "sampler": "random", "trials": 9, "seed": 3, "halving": {"durations": [0.25, 0.5, 1.0], "eta": 3},
  "dimensions": [{"name": "g_c", "min": 0.04, "max": 0.06}, {"name": "h", "min": 0.24, "max": 0.28}]})";

TEST_F(Mpi, TheLogOfAnMpiSearchIsByteForByteTheSingleProcessOne) {
  for (const auto& [name, text] : {std::pair{"replicated", kReplicated}, std::pair{"halving", kHalving}}) {
    const fs::path spec = work() / (std::string(name) + ".json"), one = work() / (std::string(name) + "_one"),
                   many = work() / (std::string(name) + "_mpi");
    write(spec, text);
    fs::remove_all(one);
    fs::remove_all(many);
    ASSERT_EQ(shell(search(spec, one, false)), 0) << name;
    ASSERT_EQ(shell(search(spec, many, true)), 0) << name;
    const std::string log = slurp(one / "results.jsonl");
    EXPECT_GE(std::count(log.begin(), log.end(), '\n'), 13) << name;  // 36 runs; 9 + 3 + 1 rungs
    EXPECT_EQ(slurp(many / "results.jsonl"), log) << name;
    EXPECT_EQ(slurp(many / "summary.json"), slurp(one / "summary.json")) << name;
  }
}

// The pid of the gaitsweep process of MPI rank `rank` writing into `out`, or 0.
pid_t rank_pid(int rank, const fs::path& out) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = slurp(e.path() / "cmdline"), environ = slurp(e.path() / "environ");
    for (char& c : cmdline)
      if (c == '\0') c = ' ';
    if (cmdline.find("gaitsweep search") == std::string::npos ||
        cmdline.find(out.string()) == std::string::npos)
      continue;
    if (environ.find(std::string("OMPI_COMM_WORLD_RANK=") + std::to_string(rank) + '\0') != std::string::npos)
      return static_cast<pid_t>(std::stol(name));
  }
  return 0;
}

TEST_F(Mpi, ARankKilledWithSigkillLosesNothingAndTheRerunResumes) {
  const fs::path spec = work() / "kill.json", one = work() / "kill_one";
  write(spec, kReplicated);
  fs::remove_all(one);
  ASSERT_EQ(shell(search(spec, one, false)), 0);
  const std::string whole = slurp(one / "results.csv");
  for (const int victim : {1, 0}) {
    const fs::path out = work() / ("kill_rank" + std::to_string(victim));
    fs::remove_all(out);
    const pid_t mpirun = ::fork();
    if (mpirun == 0) {
      ::execl("/bin/sh", "sh", "-c",
              (kMpirun + " -np 3 " + GAITSWEEP_BIN + " search --quiet --batch 2 --spec " + spec.string() +
               " --out " + out.string() + " --mpi --threads 1 >/dev/null 2>&1")
                  .c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // Every rank found first (they exist from the launch on, whatever the machine's speed); then, the moment
    // the log holds a result, the whole job frozen with SIGSTOP, so that the kill lands mid-search however
    // fast the runs are; the victim killed, the others let go to see it.
    std::vector<pid_t> ranks(3, 0);
    for (int i = 0; i < 100000 && std::count(ranks.begin(), ranks.end(), 0) > 0; ++i) {
      for (int r = 0; r < 3; ++r)
        if (!ranks[r]) ranks[r] = rank_pid(r, out);
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ASSERT_EQ(std::count(ranks.begin(), ranks.end(), 0), 0)
        << "rank " << victim << ": not every rank started";
    for (int i = 0; i < 1000000; ++i) {
      if (fs::exists(out / "results.jsonl") && fs::file_size(out / "results.jsonl") > 0) break;
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    for (const pid_t r : ranks) ::kill(r, SIGSTOP);
    ::kill(ranks[static_cast<std::size_t>(victim)], SIGKILL);
    for (const pid_t r : ranks) ::kill(r, SIGCONT);
    int status = 0;
    ::waitpid(mpirun, &status, 0);
    const std::string cut = slurp(out / "results.jsonl");
    const long before = std::count(cut.begin(), cut.end(), '\n');
    EXPECT_LT(before, 36) << "rank " << victim << ": the search finished before the kill";
    ASSERT_EQ(shell(search(spec, out, true)), 0) << "rank " << victim;
    const std::string log = slurp(out / "results.jsonl");
    std::set<std::string> ids;
    std::istringstream lines(log);
    long n = 0;
    for (std::string line; std::getline(lines, line); ++n)
      ids.insert(nlohmann::json::parse(line).at("run_id").get<std::string>());
    EXPECT_EQ(n, 36) << "rank " << victim;  // 2 gaits x 6 points x 3 replicates, each once
    EXPECT_EQ(static_cast<long>(ids.size()), n) << "rank " << victim;
    EXPECT_EQ(slurp(out / "results.csv"), whole) << "rank " << victim;
  }
}

}  // namespace
