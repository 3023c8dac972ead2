// `gaitsweep replay` end to end: a trace without a pose is refused.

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

// Issue 26, class 5: a trace whose pose is not a number is named (row and column), not drawn as a blank page.
TEST(CliReliability, AReplayOfATraceWithoutAPoseIsRefused) {
  const fs::path dir = work_dir() / "nan_trace";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_EQ(run_gaitsweep("run --duration 0.05 --trace " + (dir / "t.csv").string()).code, 0);
  std::istringstream in(slurp(dir / "t.csv"));
  std::string header, first, rest, line;
  std::getline(in, header);
  std::getline(in, first);
  while (std::getline(in, line)) rest += line + "\n";
  // base_x of the first row becomes nan.
  std::vector<std::string> fields;
  std::stringstream h(header), f(first);
  std::string name, value;
  std::size_t column = 0, k = 0;
  while (std::getline(h, name, ',')) column = name == "base_x" ? k : column, ++k;
  while (std::getline(f, value, ',')) fields.push_back(value);
  ASSERT_GT(column, 0u);
  fields[column] = "nan";
  std::string broken = header + "\n";
  for (std::size_t i = 0; i < fields.size(); ++i) broken += (i ? "," : "") + fields[i];
  write(dir / "t.csv", broken + "\n" + rest);
  const Outcome o =
      run_gaitsweep("replay " + (dir / "t.csv").string() + " --out " + (dir / "r.html").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_TRUE(mentions(o.err, "row 2, column 'base_x' is not finite")) << o.err;
  EXPECT_FALSE(fs::exists(dir / "r.html"));
}

}  // namespace
