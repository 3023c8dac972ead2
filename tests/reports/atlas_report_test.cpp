// The atlas as a user reads it: the bands table, the switches, the CSV of every cell, the figure's curves.

#include "reports/atlas_report.hpp"

#include <gtest/gtest.h>

namespace gaitsweep::reports {
namespace {

using engine::AtlasCell;

AtlasCell cell(const std::string& gait, int band, double v, double cot, double se) {
  AtlasCell c;
  c.gait = gait;
  c.band = band;
  c.v_lo = band * 0.1;
  c.v_hi = (band + 1) * 0.1;
  engine::AtlasPoint p;
  p.candidate = 7;
  p.point = {{"omega_swing", 50.5}, {"d_step", 0.04}};
  c.contenders = {p};
  c.chosen = 0;
  engine::AtlasEstimate e;
  e.runs = 24;
  e.measured = 24;
  e.v_mean = v;
  e.cot_mean = cot;
  e.cot_std_error = se;
  c.claim = e;
  c.verdict = AtlasCell::Verdict::holds;
  return c;
}

engine::Atlas two_bands() {
  engine::Atlas a;
  a.cells = {cell("walk", 3, 0.35, 1.0, 0.02), cell("trot", 3, 0.34, 1.1, 0.02),
             cell("trot", 4, 0.44, 1.15, 0.05), cell("walk", 4, 0.45, 1.2, 0.05)};
  AtlasCell failed = cell("bound", 4, 0.45, 0.3, 0.01);
  failed.verdict = AtlasCell::Verdict::claim_fell;
  a.cells.push_back(failed);
  engine::AtlasBand b3{3, 0.3, 0.4, {"walk", "trot"}, 0.1, 0.02 * std::sqrt(2.0), true, {}, {}};
  engine::AtlasBand b4{4, 0.4, 0.5, {"trot", "walk"}, 0.05, 0.05 * std::sqrt(2.0), false, {}, {}};
  a.bands = {b3, b4};
  a.switches = {{"walk", "trot", 0.35, 0.45, 0.41, false, {}, false}};
  engine::AtlasEstimate preset;
  preset.runs = 24;
  preset.measured = 24;
  preset.v_mean = 0.8;
  preset.cot_mean = 1.4;
  a.presets = {{"trot", preset}};
  return a;
}

TEST(AtlasReport, TheBandsTableNamesTheCheapestTheRunnerUpAndWhetherTheyAreSeparated) {
  const std::string t = atlas_bands_table(two_bands());
  EXPECT_NE(
      t.find("| 0.30–0.40 m/s | walk | 1.000 ± 0.020 [0.961, 1.039] | 0.350 m/s | trot | 1.100 ± 0.020 | "
             "0.100 [0.045, 0.155] | **yes** |"),
      std::string::npos)
      << t;
  EXPECT_NE(t.find("| 0.40–0.50 m/s | trot | 1.150 ± 0.050"), std::string::npos) << t;
  EXPECT_NE(t.find("0.050 [-0.089, 0.189] | no |"), std::string::npos) << t;
  const std::string s = atlas_switches_text(two_bands());
  EXPECT_EQ(s,
            "- walk → trot between 0.35 and 0.45 m/s (their claims cross at 0.41 m/s); undecided: a band's "
            "cheapest is not separated from its runner-up\n");
}

TEST(AtlasReport, TheCsvHasEveryCellWithItsClaimAndWhetherItIsTheCheapest) {
  const std::string csv = atlas_csv(two_bands());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "gait,band,v_lo,v_hi,verdict,cheapest,candidate,point,runs,falls,v_mean,v_std_error,cot_mean,"
            "cot_std_error,cot_low,cot_high,check_falls,check_v_mean,check_cot_mean,check_cot_std_error,"
            "engines_agree");
  EXPECT_NE(csv.find("walk,3,0.3,0.4,\"holds\",yes,7,\"omega_swing=50.5 d_step=0.04\",24,0,0.35,0,1,0.02,"
                     "0.960801,1.0392,,,,,\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("trot,3,0.3,0.4,\"holds\",no,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("bound,4,0.4,0.5,\"the hold-out fell too often\",no,"), std::string::npos) << csv;
}

TEST(AtlasReport, TheCheckTableSetsEachClaimBesideTheOtherEnginesAndTheBandsSayWhetherTheyAgree) {
  engine::Atlas a = two_bands();
  EXPECT_EQ(atlas_check_table(a), "");  // no check backend
  a.settings.check_backend = "mujoco";
  engine::AtlasEstimate check = *a.cells[0].claim;
  check.cot_mean = 1.3;
  a.cells[0].check = check;
  a.cells[0].engines_agree = false;
  a.bands[0].engines_agree = false;
  a.bands[0].check_cheapest = "trot";
  a.bands[1].engines_agree = true;
  const std::string t = atlas_check_table(a);
  EXPECT_NE(t.find("| walk | 0.30–0.40 m/s | 0.350, 0.350 | 1.000 ± 0.020 [0.961, 1.039] | 1.300 ± 0.020 "
                   "[1.261, 1.339] | 1.30 | 0/24 | **no** |"),
            std::string::npos)
      << t;
  const std::string bands = atlas_bands_table(a);
  EXPECT_NE(bands.find("| mujoco agrees |"), std::string::npos) << bands;
  EXPECT_NE(bands.find("| **no**: trot is its cheapest |"), std::string::npos) << bands;
  EXPECT_NE(atlas_csv(a).find(",0,0.35,1.3,0.02,no\n"), std::string::npos) << atlas_csv(a);
}

TEST(AtlasReport, TheRampTableSetsEachScheduleBesideTheOthersBandByBandAndWhole) {
  engine::Atlas a = two_bands();
  EXPECT_EQ(atlas_ramp_table(a), "");  // no ramp
  const auto segment = [](const std::string& label, double v_command, double cot, int falls, int in_switch) {
    engine::AtlasRampSegment g;
    g.label = label;
    g.v_command = v_command;
    g.estimate.runs = 8;
    g.estimate.falls = falls;
    g.estimate.measured = 8 - falls;
    g.estimate.cot_mean = cot;
    g.switch_falls = in_switch;
    return g;
  };
  engine::AtlasRamp atlas{
      "atlas",
      {segment("walk 0.3-0.4 m/s", 0.3, 1.0, 0, 0), segment("trot 0.4-0.5 m/s", 0.4, 1.1, 0, 0)},
      {}};
  atlas.whole.runs = 8;
  atlas.whole.measured = 8;
  atlas.whole.cot_mean = 1.05;
  atlas.whole.v_mean = 0.4;
  engine::AtlasRamp walk{
      "walk", {segment("walk 0.3-0.4 m/s", 0.3, 1.0, 1, 1)}, {}};  // walk has no 0.4-0.5 point
  walk.whole.runs = 8;
  walk.whole.falls = 1;
  walk.whole.measured = 7;
  walk.whole.cot_mean = 1.2;
  walk.whole.v_mean = 0.33;
  a.ramps = {atlas, walk};
  const std::string t = atlas_ramp_table(a);
  EXPECT_NE(t.find("| 0.30–0.40 m/s | 0.35 | walk 0.3-0.4 m/s: 1.000 ± 0.000, 0/8 | 1.000 ± 0.000, 1/8 (1 in "
                   "the switch) |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| 0.40–0.50 m/s | 0.45 | trot 0.4-0.5 m/s: 1.100 ± 0.000, 0/8 | ↑ 1.000 ± 0.000, 1/8 (1 "
                   "in the switch) |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| whole ramp | | **1.050 ± 0.000** at 0.40 m/s, 0/8 fell, 0 in a switch | **1.200 ± "
                   "0.000** at 0.33 "
                   "m/s, 1/8 fell, 1 in a switch |"),
            std::string::npos)
      << t;
}

TEST(AtlasReport, TheFigureHasACurvePerGaitOfTheCellsThatHoldAndThePresetsAsPoints) {
  engine::Atlas gap = two_bands();
  gap.cells.push_back(
      cell("walk", 6, 0.65, 1.3, 0.05));  // bands 4 and 6: a gap between them breaks the curve
  const Figure g = atlas_figure(gap);
  ASSERT_EQ(g.panels[0].series.size(), 4u);
  EXPECT_EQ(g.panels[0].series[0].x, (std::vector<double>{0.35, 0.45}));
  EXPECT_EQ(g.panels[0].series[1].x, (std::vector<double>{0.65}));
  EXPECT_EQ(g.panels[0].series[1].label, "");  // one legend entry per gait

  const Figure f = atlas_figure(two_bands());
  ASSERT_EQ(f.panels.size(), 1u);
  const Panel& p = f.panels[0];
  std::vector<std::string> labels;
  for (const Series& s : p.series) labels.push_back(s.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"walk", "trot", ""}));  // bound's cell did not hold
  EXPECT_EQ(p.series[2].marker, "o");                                 // the preset, out of the legend
  EXPECT_EQ(p.series[1].x, (std::vector<double>{0.34, 0.44}));
  EXPECT_EQ(p.series[1].y, (std::vector<double>{1.1, 1.15}));
  ASSERT_EQ(p.bands.size(), 2u);
  EXPECT_NEAR(p.bands[1].hi[1] - p.bands[1].lo[1], 2 * 1.959964 * 0.05, 1e-5);
  EXPECT_EQ(p.series[2].x, (std::vector<double>{0.8}));
}

}  // namespace
}  // namespace gaitsweep::reports
