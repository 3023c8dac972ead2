// Table XI beside the seed's (reports/energy_table.hpp).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "reports/energy_table.hpp"
#include "tests/reports/report_fixtures.hpp"

namespace gaitsweep::reports {
namespace {
using namespace test_fixtures;

// Table XI: policies grouped by w_e, mean ± sd over each group of the policies' means, deterministic and
// stochastic apart, the seed's value beside, and a weight the seed did not train gets a column of its own.
TEST(EnergyTable, GroupsPoliciesByWeightBesideTheSeed) {
  std::vector<TrainedPolicy> p(4);
  auto eval = [](double v, std::optional<double> cot, int falls) {
    return PolicyEvaluation{10, falls, v, cot, cot ? std::optional<double>(*cot * 0.9) : std::nullopt};
  };
  p[0].w_e = 0.008, p[0].deterministic = eval(1.0, 1.2, 0), p[0].stochastic = eval(0.8, 1.5, 2);
  p[1].w_e = 0.008, p[1].deterministic = eval(2.0, 1.4, 1), p[1].stochastic = eval(1.6, 1.7, 3);
  p[2].w_e = 0.032, p[2].deterministic = eval(0.5, 0.9, 0), p[2].stochastic = eval(0.4, 1.0, 0);
  p[3].w_e = 0.1, p[3].deterministic = eval(0.0, std::nullopt, 10),
  p[3].stochastic = eval(0.0, std::nullopt, 10);
  for (int i = 0; i < 4; ++i) {
    p[static_cast<std::size_t>(i)].folder = std::string("f") + std::to_string(i);
    p[static_cast<std::size_t>(i)].canonical = std::string("/f") + std::to_string(i);
    p[static_cast<std::size_t>(i)].env_steps = 1000;
    p[static_cast<std::size_t>(i)].seed = static_cast<std::uint64_t>(i);  // each training its own seed
  }
  const std::string md = energy_table_markdown(p);
  EXPECT_NE(md.find("| | w_e = 0.000 | w_e = 0.008 | w_e = 0.032 | w_e = 0.100 |"), std::string::npos) << md;
  // Deterministic CoT 1.2 and 1.4: mean 1.3, sample sd 0.141; stochastic 1.5 and 1.7; sampled 0.9 of them.
  EXPECT_NE(md.find("| CoT (eq. 32, every 1 ms step), deterministic | - — seed 1.383 | 1.300 ± 0.141 (2 "
                    "policies) — seed 1.400 | 0.900 (1 policy) — seed 1.166 | - |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("1.600 ± 0.141 (2 policies) — seed 1.400"), std::string::npos) << md;
  EXPECT_NE(md.find("1.170 ± 0.127 (2 policies) — seed 1.400"), std::string::npos) << md;
  EXPECT_NE(md.find("| Average speed [m/s], deterministic | - — seed 5.485 | 1.500 ± 0.707 (2 policies) — "
                    "seed 5.382 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| falls, deterministic episodes | - | 1 of 20 | 0 of 10 | 10 of 10 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| falls, stochastic episodes | - | 5 of 20 | 0 of 10 | 10 of 10 |"), std::string::npos)
      << md;
  const std::string csv = energy_table_csv(p);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
  EXPECT_NE(csv.find("f3,ppo,0.1,3,1000,stochastic,10,0,,,10\n"), std::string::npos) << csv;
  // The curves figure: per weight with policies, the mean reward and length, and the range when several.
  for (TrainedPolicy& q : p)
    q.curves = {CurvesRow{1, 500, 1, -1.0, 10.0, {}},
                CurvesRow{2, 1000, 2, q.deterministic.v_base, 20.0, {}}};
  const Figure f = energy_curves_figure(p);
  ASSERT_EQ(f.panels.size(), 2u);
  ASSERT_EQ(f.panels[0].series.size(), 3u);  // the means of 0.008, 0.032 and 0.1
  ASSERT_EQ(f.panels[0].bands.size(), 1u);   // 0.008's two policies span a band
  EXPECT_EQ(f.panels[0].series[0].label, "w_e = 0.008 (2)");
  EXPECT_DOUBLE_EQ(f.panels[0].series[0].y[1], 1.5);
  EXPECT_DOUBLE_EQ(f.panels[0].bands[0].lo[1], 1.0);
  EXPECT_DOUBLE_EQ(f.panels[0].bands[0].hi[1], 2.0);
  EXPECT_EQ(extent(f.panels[0]).y_max, 2.0);  // the band counts in the panel's range
  // How near each curve was to its end at 2/3 of the training: 45 of 50 and 40 of 50.
  p[0].curves = {CurvesRow{1, 300, 1, 5.0, 900.0, {}}, CurvesRow{2, 700, 2, 45.0, 950.0, {}},
                 CurvesRow{3, 1000, 3, 50.0, 990.0, {}}};
  p[1].curves = p[0].curves;
  p[1].curves[1].reward_mean = 40.0;
  EXPECT_NE(
      energy_table_markdown(p).find(
          "| mean episode reward at 2/3 of the training, % of its last | - | 85.0 ± 7.1 (2 policies) |"),
      std::string::npos)
      << energy_table_markdown(p);
  // Replicates of a cell differ only in their seed.
  check_energy_cells(p);
  std::vector<TrainedPolicy> twice = {p[0], p[0]};
  EXPECT_THROW(check_energy_cells(twice), std::invalid_argument);
  std::vector<TrainedPolicy> mixed = {p[0], p[1]};
  mixed[1].env_steps = 2000;
  EXPECT_THROW(check_energy_cells(mixed), std::invalid_argument);
  // A copied folder (another path, the same seed) is the same training, not a second seed of its cell.
  std::vector<TrainedPolicy> copied = {p[0], p[0]};
  copied[1].folder = "copy_of_f0";
  copied[1].canonical = "/copy_of_f0";
  try {
    check_energy_cells(copied);
    FAIL() << "a copy counted as a replicate";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("with the same seed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitsweep::reports
