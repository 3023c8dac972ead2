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
// PLplot reports no write error, so a figure cut short by a full disk is told by its end: render's own PNG
// and SVG are whole, and the same bytes cut anywhere before their last chunk or tag are not.
TEST(Figure, ATruncatedFigureIsToldFromAWholeOne) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gaitsweep_figure_test";
  std::filesystem::create_directories(dir);
  Panel p{"t", "x", "y", {Series{"a", {0, 1, 2}, {0, 1, 4}}}, {}, {}, {}, {}};
  Figure f;
  f.title = "whole";
  f.panels = {p};
  render(f, dir / "whole");
  for (const char* ext : {".png", ".svg"}) {
    std::ifstream in(dir / (std::string("whole") + ext), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();
    ASSERT_GT(bytes.size(), 100u) << ext;
    EXPECT_TRUE(complete_figure(bytes, ext)) << ext;
    for (const std::size_t cut : {std::size_t{0}, bytes.size() / 2, bytes.size() - 9})
      EXPECT_FALSE(complete_figure(std::string_view(bytes).substr(0, cut), ext)) << ext << " cut at " << cut;
  }
  EXPECT_FALSE(complete_figure("<svg></svg", ".svg"));
  EXPECT_TRUE(complete_figure("<svg>\n</svg>\n", ".svg"));
  std::filesystem::remove_all(dir);
}

}  // namespace gaitsweep::reports
