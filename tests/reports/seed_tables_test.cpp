// The seed's tables beside ours (reports/seed_tables.hpp).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "reports/seed_tables.hpp"
#include "tests/reports/report_fixtures.hpp"

namespace gaitsweep::reports {
namespace {
using namespace test_fixtures;

engine::RunResult result(double v_base, double cot) {
  engine::RunResult r;
  r.v_base = v_base;
  r.cot = cot;
  return r;
}

TEST(SeedTables, MarkdownLaysOursBesideTheSeeds) {
  SeedTable t{"X",
              "A table",
              {{"Cartesian PD", "trot", std::nullopt}},
              {{"v_base [m/s]", "v_base", {0.5}}, {"CoT [-]", "cot", {2.0}}}};
  const engine::Scenario s = scenario_of(t.columns[0], 1.0);
  const TableResults results = {{{result(0.55, 1.0)}}};
  const std::string md = tables_markdown({t}, results, {{s}});
  EXPECT_EQ(md,
            "### A table\n\n|  | Cartesian PD (ours) | seed | Δ |\n|---|---:|---:|---:|\n"
            "| v_base [m/s] | 0.55 | 0.5 | +10 % |\n| CoT [-] | 1 | 2 | -50 % |\n\n");
  EXPECT_EQ(tables_csv({t}, results, {{s}}),
            "table,column,row,ours,seed,rel_diff,ours_std,ours_min,ours_max,replicates,seed_outside\n"
            "X,Cartesian PD,v_base [m/s],0.55,0.5,0.10000000000000009,0.0,0.55,0.55,1,true\n"
            "X,Cartesian PD,CoT [-],1.0,2.0,-0.5,0.0,1.0,1.0,1,true\n");
  // Over replicates: mean ± sd, and ✗ only where the seed lies outside mean ± 2 sd.
  const TableResults spread = {{{result(0.45, 1.0), result(0.55, 1.2), result(0.65, 1.1)}}};
  const std::string md3 = tables_markdown({t}, spread, {{s}});
  EXPECT_NE(md3.find("| v_base [m/s] | 0.55 ± 0.1 | 0.5 | +10 % |"), std::string::npos) << md3;
  EXPECT_NE(md3.find("| CoT [-] | 1.1 ± 0.1 | 2 | -45 % ✗ |"), std::string::npos) << md3;
  const CellStats c = cell_stats(t.rows[0], spread[0][0], s);
  EXPECT_EQ(c.n, 3u);
  EXPECT_NEAR(c.std_dev, 0.1, 1e-12);
  EXPECT_FALSE(c.outside(0.5));
  EXPECT_TRUE(c.outside(0.8));
}

TEST(SeedTables, EverySeedTableHasItsNumbers) {
  const std::vector<SeedTable> t = seed_tables();
  ASSERT_EQ(t.size(), 11u);
  EXPECT_EQ(t[0].id, "I");
  EXPECT_DOUBLE_EQ(*t[0].rows[6].seed[1], 0.6561);  // Table I, v_base, Cartesian PD
  EXPECT_DOUBLE_EQ(*t[8].rows[1].seed[0], 1.672);   // Table IX, D with VMC
  for (const SeedTable& table : t)
    for (const TableRow& r : table.rows)
      EXPECT_EQ(r.seed.size(), table.columns.size()) << table.id << r.label;
}

}  // namespace
}  // namespace gaitsweep::reports
