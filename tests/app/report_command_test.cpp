// `gaitsweep report` end to end: a search folder's report, its baselines.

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

// Issue 26, class 5: --baseline takes a gait's own variant ("hand": trot/hand beside trot) or any preset's
// name ("pronk": the pronk preset beside every gait), where "pronk" used to be refused as "trot/pronk".
TEST(Cli, ReportBaselinesAreVariantsOrPresets) {
  const fs::path dir = work_dir() / "baselines";
  fs::remove_all(dir);
  write(work_dir() / "baselines.json", kTinySpec);
  ASSERT_EQ(run_gaitsweep("search --spec " + (work_dir() / "baselines.json").string() + " --quiet --out " +
                          dir.string())
                .code,
            0);
  const Outcome o =
      run_gaitsweep("report " + dir.string() + " --baseline pronk --baseline hand --baseline-replicates 2");
  EXPECT_EQ(o.code, 0) << o.err;
  const std::string md = slurp(dir / "report.md");
  EXPECT_NE(md.find("| trot | pronk |"), std::string::npos) << md;
  EXPECT_NE(md.find("| walk | pronk |"), std::string::npos) << md;
  EXPECT_NE(md.find("| trot | trot/hand |"), std::string::npos) << md;
  EXPECT_NE(md.find("| walk | walk/hand |"), std::string::npos) << md;
  const Outcome bad = run_gaitsweep("report " + dir.string() + " --baseline canter");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("'canter' is unknown"), std::string::npos) << bad.err;
}

TEST(CliReports, ReportOfASearchFolder) {
  const fs::path spec = work_dir() / "report_spec.json", out = work_dir() / "report_search";
  fs::remove_all(out);
  write(spec, kSmallSpec);
  ASSERT_EQ(run_gaitsweep("search --quiet --spec " + spec.string() + " --out " + out.string()).code, 0);
  const Outcome o = run_gaitsweep("report " + out.string());
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string md = slurp(out / "report.md");
  EXPECT_NE(md.find("| trot | 10 |"), std::string::npos) << md;  // 6 of the search, 4 of its validation
  EXPECT_NE(md.find("![objective against g_c](plots/sensitivity_g_c.png)"), std::string::npos);
  EXPECT_GT(fs::file_size(out / "plots" / "sensitivity_h.png"), 5000u);
  EXPECT_EQ(run_gaitsweep("report " + (work_dir() / "nowhere").string()).code, 2);
}

}  // namespace
