// Where a figure's legend goes (reports/figure.hpp).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "reports/figure.hpp"
#include "tests/reports/report_fixtures.hpp"

namespace gaitsweep::reports {
namespace {
using namespace test_fixtures;

// A legend sits where the data is not: upper right by default, lower right for curves that rise to the right
// (learning curves), upper right again for those that fall, and a band counts as data.
TEST(Figure, TheLegendTakesTheFreerRightCorner) {
  Panel rising{"t", "x", "y", {Series{"a", {0, 1, 2, 3, 4}, {0, 5, 8, 9, 10}}}, {}, {}, {}, {}};
  EXPECT_EQ(legend_corner(rising), LegendCorner::bottom_right);
  Panel falling = rising;
  falling.series[0].y = {10, 5, 2, 1, 0};
  EXPECT_EQ(legend_corner(falling), LegendCorner::top_right);
  Panel empty{"t", "x", "y", {}, {}, {}, {}, {}};
  EXPECT_EQ(legend_corner(empty), LegendCorner::top_right);
  // A band that fills the lower right corner more than the curve fills the upper: the upper is freer.
  rising.bands.push_back(Band{{2.5, 3, 3.5, 4}, {0, 0, 0, 0}, {5, 5, 5, 5}, Color::blue});
  EXPECT_EQ(legend_corner(rising), LegendCorner::top_right);
}

}  // namespace
}  // namespace gaitsweep::reports
