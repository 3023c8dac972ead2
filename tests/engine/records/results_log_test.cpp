#include "engine/records/results_log.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace gaitsweep::engine {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  const auto p = testing::scratch_dir("results_log") / name;
  std::filesystem::remove(p);
  return p;
}

TEST(ResultsLog, AppendsAndReadsBack) {
  const auto path = temp_file("a.jsonl");
  {
    ResultsLog log(path);
    log.append({R"({"run_id":"a","v":1})", R"({"run_id":"b","v":2})"});
    log.append({R"({"run_id":"c","v":3})"});
  }
  int torn = -1;
  const auto rows = read_results_log(path, &torn);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2]["run_id"], "c");
  EXPECT_EQ(torn, 0);
}

TEST(ResultsLog, TornLastLineIsIgnoredAndCutBeforeTheNextAppend) {
  const auto path = temp_file("torn.jsonl");
  {
    std::ofstream out(path);
    out << R"({"run_id":"a","v":1})" << '\n' << R"({"run_id":"b","v)";  // killed mid-write
  }
  int torn = 0;
  EXPECT_EQ(read_results_log(path, &torn).size(), 1u);
  EXPECT_EQ(torn, 1);
  {
    ResultsLog log(path);
    log.append({R"({"run_id":"b","v":2})"});
  }
  const auto rows = read_results_log(path, &torn);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1]["v"], 2);
  EXPECT_EQ(torn, 0);
}

TEST(ResultsLog, CorruptMiddleLineIsSkipped) {
  const auto path = temp_file("mid.jsonl");
  {
    std::ofstream out(path);
    out << R"({"run_id":"a"})"
        << "\n{garbage\n"
        << R"({"run_id":"c"})" << '\n';
  }
  int torn = 0;
  EXPECT_EQ(read_results_log(path, &torn).size(), 2u);
  EXPECT_EQ(torn, 1);
}

}  // namespace
}  // namespace gaitsweep::engine
