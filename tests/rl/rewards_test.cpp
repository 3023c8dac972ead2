#include "rl/rewards.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace gaitsweep::rl {
namespace {

// Hand-computed values of eq. 28-31: 2 * min(0.03, 0.05) + 0.008 * (-1.5) + 10 * 0 = 0.048.
TEST(Rewards, StraightTermsAndTheirSum) {
  EXPECT_NEAR(progress_reward(1.00, 1.03, 0.05), 0.03, 1e-15);
  EXPECT_DOUBLE_EQ(progress_reward(1.00, 1.09, 0.05), 0.05);     // capped at d_max = 5 m/s * 0.01 s
  EXPECT_NEAR(progress_reward(1.00, 0.98, 0.05), -0.02, 1e-15);  // going back is not capped
  EXPECT_DOUBLE_EQ(energy_reward(1.5), -1.5);
  EXPECT_DOUBLE_EQ(fall_reward(false), 0.0);
  EXPECT_DOUBLE_EQ(fall_reward(true), -1.0);
  const StraightWeights w;
  EXPECT_NEAR(straight_reward(w, 0.03, -1.5, 0.0), 0.048, 1e-15);
  EXPECT_NEAR(straight_reward(w, 0.03, -1.5, -1.0), 0.048 - 10.0, 1e-13);
  StraightWeights no_energy = w;
  no_energy.w_e = 0.0;
  EXPECT_DOUBLE_EQ(straight_reward(no_energy, 0.03, -1.5, 0.0), 0.06);
}

TEST(Rewards, DirectionTermOfEq34) {
  const Eigen::Vector2d cmd(1.0, 0.0);
  EXPECT_DOUBLE_EQ(projected_direction(Eigen::Vector2d(2.0, 0.0), cmd),
                   1.0);  // normalised: speed is not direction
  EXPECT_NEAR(projected_direction(Eigen::Vector2d(1.0, 1.0), cmd), std::sqrt(0.5), 1e-15);
  EXPECT_DOUBLE_EQ(projected_direction(Eigen::Vector2d::Zero(), cmd), 0.0);
  EXPECT_DOUBLE_EQ(direction_reward(1.0), 1.0);
  EXPECT_DOUBLE_EQ(direction_reward(0.0), 0.0);  // normal to the command: the worst case
  EXPECT_NEAR(direction_reward(-1.0), std::exp(-8.0), 1e-15);
  EXPECT_NEAR(direction_reward(0.5), std::exp(-0.5), 1e-15);
}

TEST(Rewards, AdvancementRatioOfEq35) {
  EXPECT_DOUBLE_EQ(advancement_reward(0.005, 0.01, false), 0.5);
  EXPECT_DOUBLE_EQ(advancement_reward(0.01, 0.01, false), 1.0);
  EXPECT_DOUBLE_EQ(advancement_reward(0.015, 0.01, false), 0.5);   // 2 - 1.5: faster than asked is lowered
  EXPECT_DOUBLE_EQ(advancement_reward(0.03, 0.01, false), -1.0);   // three times too fast: negative
  EXPECT_DOUBLE_EQ(advancement_reward(-0.01, 0.01, false), -1.0);  // backwards
  EXPECT_NEAR(advancement_reward(0.2, 0.0, true), std::exp(-1.5 * 0.04), 1e-15);
  EXPECT_DOUBLE_EQ(advancement_reward(0.0, 0.0, true), 1.0);
}

TEST(Rewards, StabilisationAndHeightOfEq36To38) {
  EXPECT_DOUBLE_EQ(roll_pitch_reward(0.0, 0.0), 1.0);
  EXPECT_NEAR(roll_pitch_reward(0.3, 0.4), std::exp(-1.5 * 0.25), 1e-15);
  const Eigen::Vector2d cmd(1.0, 0.0);
  // Along the command there is no drift: exp(0) + r_pr.
  EXPECT_DOUBLE_EQ(stabilisation_reward(Eigen::Vector2d(0.7, 0.0), cmd, 0.5), 1.5);
  // At 45 degrees: v_pr = sqrt(1/2), v_0 = |(s, s) - (s, 0)| = s = sqrt(1/2), v_0^2 = 1/2.
  EXPECT_NEAR(stabilisation_reward(Eigen::Vector2d(1.0, 1.0), cmd, 0.0), std::exp(-0.75), 1e-15);
  EXPECT_NEAR(height_reward(0.4), std::exp(0.6), 1e-15);
  EXPECT_DOUBLE_EQ(height_reward(0.0), 1.0);
}

// Eq. 39 with the seed's weights: 0.08 * 1 + 0.03 * 0.5 + 0.04 * 1.5 + 0.02 * e^0.45 + 2 * 0.
TEST(Rewards, RoughSumOfEq39) {
  const RoughWeights w;
  EXPECT_NEAR(rough_reward(w, 1.0, 0.5, 1.5, std::exp(0.45), 0.0),
              0.08 + 0.015 + 0.06 + 0.02 * std::exp(0.45), 1e-15);
  EXPECT_NEAR(rough_reward(w, 0.0, 0.0, 0.0, 0.0, -1.0), -2.0, 1e-15);
}

}  // namespace
}  // namespace gaitsweep::rl
