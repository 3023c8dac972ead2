// The seed's presets: every one valid and traceable to the seed; trot's hand set is Table I's.

#include "engine/presets.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "engine/params_json.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scenario_json.hpp"
#include "gaits/config_error.hpp"

namespace gaitsweep::engine {
namespace {
TEST(Presets, EveryPresetIsValidAndTraceableToTheSeed) {
  const std::vector<std::string> names = preset_names();
  EXPECT_GE(names.size(), 6u + 6u * 2 + 4u * 2);
  for (const std::string& n : names) {
    EXPECT_NO_THROW(gaits::validate(preset_params(n))) << n;
    EXPECT_FALSE(preset_source(n).empty()) << n;
  }
}

TEST(Presets, TrotHandSetIsTheSeedsTableISet) {
  const gaits::GaitParams p = preset_params("trot");
  EXPECT_DOUBLE_EQ(p.hopf.omega_swing, 16 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(p.hopf.omega_stance, 8 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(p.foot.d_step, 0.04);
  EXPECT_DOUBLE_EQ(p.hopf.alpha, 70);
  EXPECT_DOUBLE_EQ(p.hopf.w, 1.2);
  EXPECT_EQ(p.cartesian_gains.kd, Eigen::Vector3d::Constant(44));
  EXPECT_EQ(p.joint_gains.kp, Eigen::Vector3d(320, 160, 160));
  const gaits::GaitParams grid = preset_params("trot/grid-best");
  EXPECT_DOUBLE_EQ(grid.foot.d_step, 0.03);
  EXPECT_DOUBLE_EQ(preset_params("trot/fast").hopf.omega_swing, 32 * std::numbers::pi);
  EXPECT_EQ(preset_params("gallop").controller, gaits::ControllerKind::both);
  EXPECT_THROW((void)preset_params("trot/turbo"), gaits::ConfigError);
}

}  // namespace
}  // namespace gaitsweep::engine
