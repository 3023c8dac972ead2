// The gait-quality checks: replicated bands judged on the mean, exact ones on the run.

#include "engine/bench/gait_checks.hpp"

#include <atomic>
#include <chrono>

#include <gtest/gtest.h>

#include "engine/presets.hpp"
#include "engine/run.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scheduler.hpp"

namespace gaitsweep::engine {
namespace {
// Replicated checks are on the mean and the fall rate over independent CPG starts; exact checks catch any
// change of a stable run.
TEST(GaitChecks, ReplicatedBandsAreOnTheMeanAndExactOnesOnTheRun) {
  const sim::A1Model model = sim::default_a1_model();
  Scenario s;
  s.params = preset_params("trot");
  s.duration = 1.0;
  double mean = 0;
  for (std::uint64_t r = 0; r < 3; ++r) {
    s.replicate = r;
    mean += run_scenario(model, s).v_base / 3;
  }
  s.replicate = 0;
  const double exact = run_scenario(model, s).v_base;
  const nlohmann::json expectations = {
      {"duration", 1.0},
      {"checks",
       {{{"preset", "trot"}, {"replicates", 3}, {"v_base", {0.0, 10.0}}, {"fall_rate", {0.0, 0.0}}},
        {{"preset", "trot"}, {"exact", {{"v_base", exact}}}},
        {{"preset", "trot"}, {"exact", {{"v_base", exact * (1 + 1e-6)}}}}}}};
  const std::vector<GaitCheck> checks = run_gait_checks(model, expectations, 2, 0.0);
  ASSERT_EQ(checks.size(), 4u);
  EXPECT_EQ(checks[0].name, "trot.fall_rate (3 replicates)");
  EXPECT_TRUE(checks[0].passed);
  EXPECT_EQ(checks[1].name, "trot.v_base (mean of 3)");
  EXPECT_DOUBLE_EQ(checks[1].value, mean);
  EXPECT_NE(checks[1].value, exact);  // the replicates really differ
  EXPECT_TRUE(checks[2].passed);      // the exact value, to 1e-9
  EXPECT_FALSE(checks[3].passed);     // 1e-6 off is a change
}

}  // namespace
}  // namespace gaitsweep::engine
