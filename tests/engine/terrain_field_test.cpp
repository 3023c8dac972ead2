// The box field: the framework's random boxes and its two walls.

#include "engine/terrain_field.hpp"

#include <gtest/gtest.h>

#include "engine/enum_names.hpp"
#include "engine/presets.hpp"
#include "engine/run.hpp"
#include "engine/scenario.hpp"
#include "gaits/random.hpp"

namespace gaitsweep::engine {
namespace {
TEST(TerrainField, TheFrameworksRandomBoxesAndTwoWalls) {
  const sim::Terrain t = random_box_field(5);
  ASSERT_EQ(t.boxes.size(), 102u);
  for (std::size_t i = 0; i < 100; ++i) {
    const sim::TerrainBox& b = t.boxes[i];
    EXPECT_GE(b.center.x(), 0.5);
    EXPECT_LE(b.center.x(), 20.0);
    EXPECT_LE(std::abs(b.center.y()), 3.0);
    EXPECT_GE(2 * b.half_extents.x(), 0.1);
    EXPECT_LE(2 * b.half_extents.y(), 1.0);
    EXPECT_GE(2 * b.half_extents.z(), 0.005);
    EXPECT_LE(2 * b.half_extents.z(), 0.04);
    EXPECT_DOUBLE_EQ(b.center.z(), b.half_extents.z());  // resting on the ground
    EXPECT_LE(std::abs(b.rpy.x()), 0.01);
    EXPECT_LE(std::abs(b.rpy.y()), 0.01);
  }
  EXPECT_DOUBLE_EQ(std::abs(t.boxes[100].center.y()), 3.0);  // the walls
  EXPECT_DOUBLE_EQ(2 * t.boxes[101].half_extents.x(), 20.0);
  EXPECT_EQ(random_box_field(5).boxes[17].center, t.boxes[17].center);
  // The default draws the framework's heights, uniform in [0.005, 0.04], bit for bit: the first box's
  // height is the stream's first draw.
  gaits::SplitMix64 rng(5);
  EXPECT_EQ(2 * t.boxes[0].half_extents.z(), rng.uniform(0.005, 0.04));
  const sim::Terrain tall = random_box_field(5, 0.2);
  for (std::size_t i = 0; i < 100; ++i) {
    EXPECT_GE(2 * tall.boxes[i].half_extents.z(), 0.2 / 8);
    EXPECT_LE(2 * tall.boxes[i].half_extents.z(), 0.2);
    EXPECT_EQ(tall.boxes[i].center.x(), t.boxes[i].center.x());  // the same field, taller
  }
  EXPECT_NE(random_box_field(6).boxes[17].center, t.boxes[17].center);
}

}  // namespace
}  // namespace gaitsweep::engine
