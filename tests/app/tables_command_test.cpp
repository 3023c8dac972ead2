// `gaitsweep tables` end to end: the seed's tables beside its numbers.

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

TEST(CliReports, TablesBesideTheSeedsNumbers) {
  const fs::path out = work_dir() / "tables";
  const Outcome o = run_gaitsweep("tables --duration 1 --replicates 2 --out " + out.string());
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
