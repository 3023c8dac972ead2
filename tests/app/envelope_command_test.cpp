// `gaitsweep envelope` end to end: its table, CSV and figure; bad input exits 2.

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

TEST(Cli, EnvelopeWritesItsTableCsvAndFigureAndRefusesBadInput) {
  const fs::path dir = work_dir() / "envelope";
  fs::remove_all(dir);
  Outcome o = run_gaitsweep(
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
  o = run_gaitsweep("envelope --vary mud --out " + dir.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("accepted: payload, friction, box-height, push"), std::string::npos) << o.err;
  o = run_gaitsweep("envelope --vary push --range push=0:x --out " + dir.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--range push=0:x: x is not a decimal number"), std::string::npos) << o.err;
  for (const char* bound : {"0x1e", "inf", "nan", "1e400"}) {  // strtod would take each of these
    o = run_gaitsweep(std::string("envelope --vary push --range push=0:") + bound + " --out " + dir.string());
    EXPECT_EQ(o.code, 2) << bound;
    EXPECT_NE(o.err.find(std::string(bound) + " is not a decimal number"), std::string::npos) << o.err;
  }
  o = run_gaitsweep("envelope --gait trot --gait walk --gait trot --vary push --out " + dir.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("--gait trot is given twice"), std::string::npos) << o.err;
  o = run_gaitsweep("envelope --gait trot --vary payload --range payload=0:30 --out " + (dir / "x").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("payload = 30 is out of range"), std::string::npos) << o.err;
  o = run_gaitsweep(
      "envelope --gait trot --vary push --range push=0:30 --replicates 8 --grid 3 --bisections 1 "
      "--duration 3 --out " +
      dir.string());
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("holds another envelope (replicates 4 (8))"), std::string::npos) << o.err;
}

}  // namespace
