#include "gaits/foot_mapping.hpp"
#include "engine/enum_names.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "gaits/config_error.hpp"

namespace gaitsweep::gaits {
namespace {

FootMappingParams params(Direction d, double a = 1, double b = 0) {
  FootMappingParams p;
  p.d_step = 0.04;
  p.h = 0.27;
  p.g_c = 0.05;
  p.g_p = 0.01;
  p.direction = d;
  p.dir_alpha = a;
  p.dir_beta = b;
  return p;
}

TEST(FootMapping, ForwardStanceMovesTheFootBackwards) {
  const FootMappingParams p = params(Direction::forward);
  double last_x = 1;
  for (double th = std::numbers::pi + 0.01; th < 2 * std::numbers::pi; th += 0.1) {
    const Eigen::Vector3d f = foot_position(p, 1.0, th, -1);
    EXPECT_LT(f.x(), last_x);
    last_x = f.x();
    EXPECT_LE(f.z(), -0.27);           // stance: penetration below h
    EXPECT_DOUBLE_EQ(f.y(), -0.0838);  // right leg at -hip length
  }
  const Eigen::Vector3d swing_top = foot_position(p, 1.0, std::numbers::pi / 2, 1);
  EXPECT_NEAR(swing_top.z(), -0.27 + 0.05, 1e-12);
  EXPECT_NEAR(foot_position(p, 1.0, 3 * std::numbers::pi / 2, 1).z(), -0.27 - 0.01, 1e-12);
}

TEST(FootMapping, BackwardMirrorsForward) {
  for (double th = 0; th < 2 * std::numbers::pi; th += 0.3) {
    const Eigen::Vector3d f = foot_position(params(Direction::forward), 0.8, th, 1);
    const Eigen::Vector3d b = foot_position(params(Direction::backward), 0.8, th, 1);
    EXPECT_DOUBLE_EQ(b.x(), -f.x());
    EXPECT_DOUBLE_EQ(b.y(), f.y());
    EXPECT_DOUBLE_EQ(b.z(), f.z());
  }
}

TEST(FootMapping, LateralHasNoXAndSwingsY) {
  for (double th = 0; th < 2 * std::numbers::pi; th += 0.3) {
    const Eigen::Vector3d f = foot_position(params(Direction::forward), 1.0, th, 1);
    const Eigen::Vector3d l = foot_position(params(Direction::left), 1.0, th, 1);
    const Eigen::Vector3d r = foot_position(params(Direction::right), 1.0, th, 1);
    EXPECT_DOUBLE_EQ(l.x(), 0.0);
    EXPECT_DOUBLE_EQ(r.x(), 0.0);
    EXPECT_NEAR(l.y(), 0.0838 + f.x(), 1e-15);
    EXPECT_NEAR(r.y(), 0.0838 - f.x(), 1e-15);
  }
}

TEST(FootMapping, DiagonalOneZeroIsForward) {
  for (double th = 0; th < 2 * std::numbers::pi; th += 0.2)
    EXPECT_EQ(foot_position(params(Direction::diagonal, 1, 0), 0.9, th, -1),
              foot_position(params(Direction::forward), 0.9, th, -1));
  const Eigen::Vector3d d = foot_position(params(Direction::diagonal, 0.5, 0.5), 1.0, 0.0, 1);
  EXPECT_NEAR(d.x(), 0.5 * -0.04, 1e-15);
  EXPECT_NEAR(d.y(), 0.0838 + 0.5 * -0.04, 1e-15);
}

TEST(FootMapping, UnknownDirectionIsNamed) {
  EXPECT_THROW((void)engine::parse_enum<Direction>("direction", "up"), ConfigError);
  EXPECT_EQ(engine::parse_enum<Direction>("direction", "left"), Direction::left);
}

}  // namespace
}  // namespace gaitsweep::gaits
