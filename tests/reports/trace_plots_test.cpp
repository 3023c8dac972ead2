// The plots of a run's trace (reports/trace_plots.hpp).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "reports/trace_plots.hpp"
#include "tests/reports/report_fixtures.hpp"

namespace gaitsweep::reports {
namespace {
using namespace test_fixtures;

Trace synthetic_trace() {
  const fs::path p = dir() / "trace.csv";
  {
    std::ofstream o(p);
    o << "t,r_FR,theta_FR,contact_FR,contact_FL,contact_RR,contact_RL,roll,pitch,yaw,vmc\n";
    for (int i = 0; i < 100; ++i)
      o << i * 0.01 << ',' << 0.5 + i * 0.005 << ',' << (i % 20) * 0.3 << ',' << ((i / 10) % 2) << ",1,0,"
        << (i < 50) << ',' << 0.001 * i << ',' << -0.002 * i << ',' << 0.004 * i << ',' << (i % 2) << '\n';
  }
  return read_trace(p);
}

TEST(TracePlots, PlottedDataMatchesTheTrace) {
  const Trace t = synthetic_trace();
  const Figure att = attitude_figure(t, "run");
  const Extent roll = extent(att.panels[0]);
  EXPECT_DOUBLE_EQ(roll.x_min, 0.0);
  EXPECT_DOUBLE_EQ(roll.x_max, 0.99);
  EXPECT_DOUBLE_EQ(roll.y_max, 0.099);
  EXPECT_DOUBLE_EQ(extent(att.panels[1]).y_min, -0.198);
  const Figure foot = footfall_figure(t, {0.0});
  const Panel& p = foot.panels[0];
  ASSERT_EQ(p.bars.size(), 4u);
  EXPECT_EQ(p.bars[0].spans.size(), 5u);              // FR in contact on 5 of the 10 blocks of 10 rows
  EXPECT_EQ(p.bars[1].spans.size(), 1u);              // FL always
  EXPECT_TRUE(p.bars[2].spans.empty());               // RR never
  EXPECT_NEAR(p.bars[3].spans[0].second, 0.5, 1e-9);  // RL until t = 0.49 + dt
  const Figure yaw = yaw_figure(t, 0.3);
  EXPECT_DOUBLE_EQ(yaw.panels[1].series[0].y.front(), 0.3);
  EXPECT_DOUBLE_EQ(extent(yaw.panels[1]).y_max, 0.396);
}

TEST(TracePlots, RenderWritesPngAndSvgWithTheData) {
  const Trace t = synthetic_trace();
  const fs::path stem = dir() / "plots" / "attitude";
  render(attitude_figure(t, "open loop"), stem);
  ASSERT_TRUE(fs::exists(stem.string() + ".png"));
  EXPECT_GT(fs::file_size(stem.string() + ".png"), 5000u);
  const std::string png = slurp(stem.string() + ".png");
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const std::string svg = slurp(stem.string() + ".svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("polyline"), std::string::npos);
  EXPECT_THROW((void)read_trace(dir() / "missing.csv"), std::invalid_argument);
  EXPECT_THROW((void)t.column("tau_FR_hip"), std::invalid_argument);
}

}  // namespace
}  // namespace gaitsweep::reports
