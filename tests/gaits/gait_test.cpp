#include "gaits/gait.hpp"
#include "engine/enum_names.hpp"

#include <array>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>

#include "gaits/config_error.hpp"

namespace gaitsweep::gaits {
namespace {

TEST(Gait, PresetsEqualTheSeedMatricesModulo2Pi) {
  // Eq. 2 (trot) and eq. 7 (gallop), entered as printed in the seed.
  PhaseOffsets trot;
  trot << 0, std::numbers::pi, std::numbers::pi, 0, -std::numbers::pi, 0, 0, -std::numbers::pi,
      -std::numbers::pi, 0, 0, -std::numbers::pi, 0, std::numbers::pi, std::numbers::pi, 0;
  PhaseOffsets gallop;
  gallop << 0, -std::numbers::pi / 5, -6 * std::numbers::pi / 5, -std::numbers::pi, std::numbers::pi / 5, 0,
      -std::numbers::pi, -4 * std::numbers::pi / 5, 6 * std::numbers::pi / 5, std::numbers::pi, 0,
      std::numbers::pi / 5, std::numbers::pi, 4 * std::numbers::pi / 5, -std::numbers::pi / 5, 0;
  PhaseOffsets walk;
  walk << 0, std::numbers::pi, 3 * std::numbers::pi / 2, std::numbers::pi / 2, -std::numbers::pi, 0,
      std::numbers::pi / 2, -std::numbers::pi / 2, -3 * std::numbers::pi / 2, -std::numbers::pi / 2, 0,
      -std::numbers::pi, -std::numbers::pi / 2, std::numbers::pi / 2, std::numbers::pi, 0;
  for (auto [g, m] :
       {std::pair{Gait::trot, trot}, std::pair{Gait::gallop, gallop}, std::pair{Gait::walk, walk}}) {
    const PhaseOffsets p = phase_offsets(g);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        EXPECT_NEAR(wrap_pi(p(i, j) - m(i, j)), 0.0, 1e-12) << engine::name_of(g) << i << j;
    EXPECT_NO_THROW(validate_phase_offsets(m));
  }
}

// All six matrices, entered row by row as the seed prints eq. 2-7, against the presets entry by entry.
TEST(Gait, AllSixPresetsAreEquations2To7EntryByEntry) {
  const double p = std::numbers::pi;
  const std::pair<Gait, std::array<double, 16>> seed[] = {
      {Gait::trot, {0, p, p, 0, -p, 0, 0, -p, -p, 0, 0, -p, 0, p, p, 0}},  // eq. 2
      {Gait::walk,
       {0, p, 3 * p / 2, p / 2, -p, 0, p / 2, -p / 2, -3 * p / 2, -p / 2, 0, -p, -p / 2,  // eq. 3
        p / 2, p, 0}},
      {Gait::bound, {0, 0, -p, -p, 0, 0, -p, -p, p, p, 0, 0, p, p, 0, 0}},  // eq. 4
      {Gait::pace, {0, p, 0, p, -p, 0, -p, 0, 0, p, 0, p, -p, 0, -p, 0}},   // eq. 5
      {Gait::pronk, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}},      // eq. 6
      {Gait::gallop,
       {0, -p / 5, -6 * p / 5, -p, p / 5, 0, -p, -4 * p / 5, 6 * p / 5, p, 0, p / 5, p,  // eq. 7
        4 * p / 5, -p / 5, 0}},
  };
  for (const auto& [g, m] : seed) {
    const PhaseOffsets phi = phase_offsets(g);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        EXPECT_NEAR(wrap_pi(phi(i, j) - m[4 * i + j]), 0.0, 1e-12)
            << engine::name_of(g) << " (" << i << ", " << j << ")";
  }
  // The test can fail: bound's front legs are in phase with each other and half a cycle from the rear.
  EXPECT_GT(std::abs(wrap_pi(phase_offsets(Gait::bound)(0, 2))), 3.0);
  EXPECT_LT(std::abs(wrap_pi(phase_offsets(Gait::bound)(0, 1))), 1e-12);
}

TEST(Gait, EverySeedGaitIsConsistent) {
  for (Gait g : kSeedGaits) EXPECT_NO_THROW(validate_phase_offsets(phase_offsets(g))) << engine::name_of(g);
}

TEST(Gait, NonAntisymmetricMatrixIsRefused) {
  PhaseOffsets p = phase_offsets(Gait::trot);
  p(1, 0) = 0.5;
  try {
    validate_phase_offsets(p);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("antisymmetric"), std::string::npos);
  }
}

TEST(Gait, InconsistentMatrixIsRefused) {
  PhaseOffsets p = phase_offsets(Gait::walk);
  p(0, 3) += 0.3;
  p(3, 0) -= 0.3;  // still antisymmetric, no longer consistent
  try {
    validate_phase_offsets(p);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("inconsistent"), std::string::npos);
  }
}

TEST(Gait, UnknownNameListsTheAcceptedOnes) {
  try {
    (void)engine::parse_enum<Gait>("gait", "canter");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'canter'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("trot, walk, bound, pace, pronk, gallop"), std::string::npos);
  }
  EXPECT_EQ(engine::parse_enum<Gait>("gait", "gallop"), Gait::gallop);
}

TEST(Gait, SynchronizedPairsFollowTheFootfallPatterns) {
  EXPECT_EQ(synchronized_groups(Gait::trot), (std::vector<std::vector<int>>{{0, 3}, {1, 2}}));
  EXPECT_EQ(synchronized_groups(Gait::pace), (std::vector<std::vector<int>>{{0, 2}, {1, 3}}));
  EXPECT_TRUE(synchronized_groups(Gait::walk).empty());
  // A synchronised pair has a zero phase offset in its gait matrix.
  for (Gait g : kSeedGaits)
    for (const auto& group : synchronized_groups(g))
      for (int leg : group) EXPECT_NEAR(wrap_pi(phase_offsets(g)(group[0], leg)), 0.0, 1e-12);
}

TEST(Gait, WrapKeepsAnglesInRange) {
  EXPECT_DOUBLE_EQ(wrap_2pi(-0.5), 2 * std::numbers::pi - 0.5);
  EXPECT_DOUBLE_EQ(wrap_2pi(2 * std::numbers::pi), 0.0);
  EXPECT_NEAR(wrap_pi(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
}

}  // namespace
}  // namespace gaitsweep::gaits
