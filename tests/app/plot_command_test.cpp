// `gaitsweep plot` end to end: a figure on a full disk names the cause and leaves no partial file.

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
  ASSERT_EQ(run_gaitsweep("run --duration 0.5 --trace " + trace.string()).code, 0);
  const TinyDisk disk;
  if (disk.dir.empty()) GTEST_SKIP() << "no tmpfs mount allowed here";
  const Outcome o = run_gaitsweep("plot " + trace.string() + " --out " + (disk.dir / "plots").string());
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
