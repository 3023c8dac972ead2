// The envelope's table, CSV and figure (reports/envelope_report.hpp).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "reports/envelope_report.hpp"
#include "tests/reports/report_fixtures.hpp"

namespace gaitsweep::reports {
namespace {
using namespace test_fixtures;

TEST(EnvelopeReport, TheTableSaysWhereEachGaitCrossesFiftyPercentOrThatItNeverDoes) {
  using engine::EnvelopeCell;
  EnvelopeCell bound{"bound", engine::Disturbance::payload, {0, 16, "kg", "payload"}, {}, {}, {}};
  bound.levels = {{0, 16, 0, 0, 0.4}, {8, 16, 12, 1, 0.2}, {16, 16, 14, 0, 0.3}, {4, 16, 2, 0, 0.3}};
  bound.verdict = EnvelopeCell::Verdict::crossed;
  bound.bracket = std::make_pair(4.0, 8.0);
  EnvelopeCell trot{"trot", engine::Disturbance::payload, {0, 16, "kg", "payload"}, {}, {}, {}};
  trot.levels = {{0, 16, 0, 0, 0.8}, {16, 16, 6, 0, 0.5}};
  trot.verdict = EnvelopeCell::Verdict::holds_throughout;
  EnvelopeCell pronk{"pronk", engine::Disturbance::friction, {1, 0.05, "-", "friction"}, {}, {}, {}};
  pronk.levels = {{1, 16, 16, 0, 0}, {0.05, 16, 16, 0, 0}};
  pronk.verdict = EnvelopeCell::Verdict::falls_undisturbed;
  const std::vector<EnvelopeCell> cells = {bound, trot, pronk};
  const std::string table = reports::envelope_table(cells);
  EXPECT_NE(table.find("| bound | 6 kg (4 to 8) |"), std::string::npos) << table;  // no level near 50 %
  EXPECT_NE(table.find("| trot | holds to 16 kg (38 %) |"), std::string::npos) << table;
  EXPECT_NE(table.find("falls undisturbed (100 % at 1)"), std::string::npos) << table;
  const std::string csv = reports::envelope_csv(cells);
  EXPECT_NE(csv.find("bound,payload,4,16,2,0,0.125,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("pronk,friction,1,16,16,0,1,0.806"), std::string::npos) << csv;  // Wilson's lower end
  // Curves easy to hard; no speed where every run fell.
  const reports::Figure f = reports::envelope_figure(cells);
  ASSERT_EQ(f.panels.size(), 4u);  // payload and friction, fall rate over speed
  EXPECT_EQ(f.panels[0].series[0].x, (std::vector<double>{0, 4, 8, 16}));
  EXPECT_EQ(f.panels[0].series[0].y, (std::vector<double>{0, 0.125, 0.75, 0.875}));
  EXPECT_TRUE(f.panels[3].series[0].x.empty());
}

}  // namespace
}  // namespace gaitsweep::reports
