// results.csv from a search log (reports/results_csv.hpp).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "reports/results_csv.hpp"
#include "tests/reports/report_fixtures.hpp"

namespace gaitsweep::reports {
namespace {
using namespace test_fixtures;

TEST(ResultsCsv, RowsInIndexOrderWithEveryColumn) {
  const fs::path csv = dir() / "results.csv";
  EXPECT_EQ(write_results_csv(fixed_log(), csv, {"g_c"}), 4u);
  std::istringstream text(slurp(csv));
  std::string header, row0, row1, row2, row3;
  std::getline(text, header);
  std::getline(text, row0);
  std::getline(text, row1);
  std::getline(text, row2);
  std::getline(text, row3);
  EXPECT_EQ(header.rfind("run_id,index,gait,seed,g_c,status,failure,cot,", 0), 0u) << header;
  EXPECT_NE(header.find(",legs.FR.stance_time,"), std::string::npos);
  EXPECT_NE(header.find(",objective,"), std::string::npos);
  EXPECT_EQ(row0.rfind("00000000000000a0,0,trot,0,0.04,finished,,1.5,", 0), 0u) << row0;
  EXPECT_EQ(row1.rfind("00000000000000a1,1,trot,0,0.05,finished,,1.4,", 0), 0u) << row1;
  EXPECT_EQ(row2.rfind("00000000000000b2,2,walk,0,0.05,fallen,,5.0,", 0), 0u) << row2;
  EXPECT_EQ(row3.rfind("00000000000000c3,3,walk,0,0.04,failed,\"blew up, badly\",", 0), 0u) << row3;
  // Every row has as many fields as the header (the quoted comma is one field).
  const auto fields = [](const std::string& l) {
    int n = 1;
    bool q = false;
    for (char c : l) {
      if (c == '"') q = !q;
      n += c == ',' && !q;
    }
    return n;
  };
  EXPECT_EQ(fields(row0), fields(header));
  EXPECT_EQ(fields(row3), fields(header));
}

}  // namespace
}  // namespace gaitsweep::reports
