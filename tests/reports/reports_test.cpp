// Golden tests of the report outputs on small fixed inputs: CSV columns and cells, summary, Markdown layouts,
// the data the plots draw.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "engine/records/run_record.hpp"
#include "reports/candidates.hpp"
#include "reports/energy_table.hpp"
#include "reports/envelope_report.hpp"
#include "reports/figure.hpp"
#include "reports/flatten.hpp"
#include "reports/results_csv.hpp"
#include "reports/search_report.hpp"
#include "reports/seed_tables.hpp"
#include "reports/summary.hpp"
#include "reports/trace_plots.hpp"
#include "reports/training_curves.hpp"
#include "test_support.hpp"

namespace gaitsweep::reports {
namespace {
namespace fs = std::filesystem;

fs::path dir() {
  return testing::scratch_dir("reports");
}
using testing::slurp;

// Four runs of two gaits, written out of order (as a resumed search leaves them), plus a torn tail.
// Ids: 16 hex digits ending in the run's tag (a0, a1, b2, c3).
std::string id(const std::string& tag) {
  return std::string(16 - tag.size(), '0') + tag;
}

engine::RunRecord record(const std::string& tag, std::uint64_t index, const std::string& gait, double g_c,
                         engine::RunStatus status, double objective, double v_base, std::optional<double> cot,
                         std::optional<double> duty_ratio) {
  engine::RunRecord r;
  r.run_id = id(tag);
  r.index = index;
  r.gait = gait;
  r.gait_index = gait == "trot" ? 0 : 1;
  r.point = {{"g_c", g_c}};
  r.result.status = status;
  r.result.objective = objective;
  r.result.v_base = v_base;
  r.result.cot = cot;
  r.result.duty_ratio = duty_ratio;
  if (status == engine::RunStatus::failed) r.result.failure = "blew up, badly";
  return r;
}

fs::path fixed_log() {
  using engine::RunStatus;
  const fs::path p = dir() / "results.jsonl";
  std::ofstream o(p);
  for (const engine::RunRecord& r :
       {record("b2", 2, "walk", 0.05, RunStatus::fallen, 0.0, 0.1, 5.0, std::nullopt),
        record("a0", 0, "trot", 0.04, RunStatus::finished, 120.5, 0.8, 1.5, 1.5),
        record("a1", 1, "trot", 0.05, RunStatus::finished, 130.25, 0.85, 1.4, 1.4),
        record("c3", 3, "walk", 0.04, RunStatus::failed, 0.0, 0.0, std::nullopt, std::nullopt)})
    o << engine::to_json(r).dump() << "\n";
  o << R"({"run_id":"torn","ind)";
  return p;
}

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

TEST(Flatten, NamesNestedFieldsAndLegs) {
  const Columns c =
      flatten(nlohmann::json::parse(R"({"a":1,"p":{"g_c":0.05},"legs":[{"leg":"FR","s":2}],"t":[7,8]})"));
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].first, "a");
  EXPECT_EQ(c[1].first, "legs.FR.s");
  EXPECT_EQ(c[2].first, "p.g_c");
  EXPECT_EQ(c[4].first, "t.1");
  EXPECT_EQ(csv_field("x,y"), "\"x,y\"");
  EXPECT_EQ(csv_field(nullptr), "");
  EXPECT_EQ(csv_field(0.1), "0.1");
}

TEST(ResultsCsv, RowsInIndexOrderWithEveryColumn) {
  const fs::path csv = dir() / "results.csv";
  EXPECT_EQ(write_results_csv(fixed_log(), csv, {"g_c"}), 4u);
  std::istringstream text(slurp(csv));
  std::string header, row0, row1, row2, row3;
  std::getline(text, header);
  std::getline(text, row0);
  std::getline(text, row1);
  std::getline(text, row2);
  std::getline(text, row3);
  EXPECT_EQ(header.rfind("run_id,index,gait,seed,g_c,status,failure,cot,", 0), 0u) << header;
  EXPECT_NE(header.find(",legs.FR.stance_time,"), std::string::npos);
  EXPECT_NE(header.find(",objective,"), std::string::npos);
  EXPECT_EQ(row0.rfind("00000000000000a0,0,trot,0,0.04,finished,,1.5,", 0), 0u) << row0;
  EXPECT_EQ(row1.rfind("00000000000000a1,1,trot,0,0.05,finished,,1.4,", 0), 0u) << row1;
  EXPECT_EQ(row2.rfind("00000000000000b2,2,walk,0,0.05,fallen,,5.0,", 0), 0u) << row2;
  EXPECT_EQ(row3.rfind("00000000000000c3,3,walk,0,0.04,failed,\"blew up, badly\",", 0), 0u) << row3;
  // Every row has as many fields as the header (the quoted comma is one field).
  const auto fields = [](const std::string& l) {
    int n = 1;
    bool q = false;
    for (char c : l) {
      if (c == '"') q = !q;
      n += c == ',' && !q;
    }
    return n;
  };
  EXPECT_EQ(fields(row0), fields(header));
  EXPECT_EQ(fields(row3), fields(header));
}

TEST(Summary, BestRunAndOutcomesPerGait) {
  const nlohmann::json s = to_json(search_summary(fixed_log(), {"trot", "walk"}));
  EXPECT_EQ(s["runs"], 4);
  EXPECT_EQ(s["by_gait"][0]["best"]["run_id"], id("a1"));
  EXPECT_EQ(s["by_gait"][0]["finished"], 2);
  EXPECT_EQ(s["by_gait"][1]["fallen"], 1);
  EXPECT_EQ(s["by_gait"][1]["failed"], 1);
  EXPECT_EQ(s["by_gait"][1]["best"]["run_id"], id("b2"));  // a fall scores 0 but still beats a failure
  EXPECT_FALSE(s["by_gait"][0].contains("candidates"));  // one run per point: no candidate table
  EXPECT_FALSE(s["by_gait"][0].contains("validation"));
}

// The table the search command prints, from the typed summary: per gait the counts, the best run's
// objective, v_base, CoT and point, and the files written; a gait whose runs all failed shows no CoT.
TEST(Summary, TheTablePrintsCountsAndEachGaitsBestRun) {
  const SearchSummary s = search_summary(fixed_log(), {"trot", "walk"});
  EXPECT_EQ(s.failed(), 1u);
  const std::string t = search_table(s, "out/x");
  std::istringstream lines(t);
  std::vector<std::string> l;
  for (std::string line; std::getline(lines, line);) l.push_back(line);
  ASSERT_EQ(l.size(), 5u) << t;
  EXPECT_EQ(l[0], "4 runs in out/x");
  EXPECT_EQ(l[1].rfind("gait", 0), 0u);
  EXPECT_EQ(l[2], "trot                    2        2      0      0     130.25    0.850   1.400  g_c=0.05") << t;
  EXPECT_EQ(l[3], "walk                    2        0      1      1       0.00    0.100   5.000  g_c=0.05") << t;
  EXPECT_EQ(l[4], "wrote out/x/results.jsonl, out/x/results.csv, out/x/summary.json");
}

TEST(SearchReport, SensitivityMeansAndBestsPerValue) {
  const SearchReport r = build_search_report(fixed_log(), {"trot", "walk"}, {{"g_c", {0.04, 0.05}, 0, 0}});
  ASSERT_EQ(r.sensitivity.size(), 1u);
  EXPECT_DOUBLE_EQ(r.sensitivity[0][0][0].mean, 120.5);
  EXPECT_DOUBLE_EQ(r.sensitivity[0][0][1].best, 130.25);
  EXPECT_EQ(r.sensitivity[0][1][0].runs, 1u);  // the failed walk run counts, as 0
  EXPECT_EQ(r.top[0][0]["run_id"], id("a1"));
  const std::string md = search_report_markdown(r, "T");
  EXPECT_NE(md.find("| trot | 2 | 2 | 0 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | `00000000000000a1` | 0.05 | 130.2 | 0.85 | 1.4 | 1.4 | finished |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 0.04 | 120.50 | 120.50 | 1 | 0.00 | 0.00 | 1 |"), std::string::npos) << md;
}

TEST(SeedTables, MarkdownLaysOursBesideTheSeeds) {
  SeedTable t{"X",
              "A table",
              {{"Cartesian PD", "trot", std::nullopt}},
              {{"v_base [m/s]", "v_base", {0.5}}, {"CoT [-]", "cot", {2.0}}}};
  const engine::Scenario s = scenario_of(t.columns[0], 1.0);
  const TableResults results = {{{nlohmann::json{{"v_base", 0.55}, {"cot", 1.0}}}}};
  const std::string md = tables_markdown({t}, results, {{s}});
  EXPECT_EQ(md,
            "### A table\n\n|  | Cartesian PD (ours) | seed | Δ |\n|---|---:|---:|---:|\n"
            "| v_base [m/s] | 0.55 | 0.5 | +10 % |\n| CoT [-] | 1 | 2 | -50 % |\n\n");
  EXPECT_EQ(tables_csv({t}, results, {{s}}),
            "table,column,row,ours,seed,rel_diff,ours_std,ours_min,ours_max,replicates,seed_outside\n"
            "X,Cartesian PD,v_base [m/s],0.55,0.5,0.10000000000000009,0.0,0.55,0.55,1,true\n"
            "X,Cartesian PD,CoT [-],1.0,2.0,-0.5,0.0,1.0,1.0,1,true\n");
  // Over replicates: mean ± sd, and ✗ only where the seed lies outside mean ± 2 sd.
  const TableResults spread = {
      {{nlohmann::json{{"v_base", 0.45}, {"cot", 1.0}}, nlohmann::json{{"v_base", 0.55}, {"cot", 1.2}},
        nlohmann::json{{"v_base", 0.65}, {"cot", 1.1}}}}};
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

namespace gaitsweep::reports {
namespace {

// Two points of trot: point 0 with 4 replicates (objectives 10, 20, 30, 0-as-a-fall), point 1 with 2 (50,
// 60); point 2 at a shorter rung.
fs::path replicated_log() {
  using engine::RunStatus;
  const fs::path p = dir() / "replicated.jsonl";
  std::ofstream o(p);
  std::uint64_t index = 0;
  auto put = [&](std::uint64_t candidate, std::uint64_t replicate, double objective, RunStatus status,
                 std::optional<double> rung = std::nullopt) {
    engine::RunRecord r = record("r" + std::to_string(index), index, "trot", 0.04 + 0.01 * candidate, status,
                                 objective, 0.5, 1.0, 1.0);
    r.candidate = candidate;
    r.replicate = replicate;
    r.rung = rung;
    ++index;
    o << engine::to_json(r).dump() << "\n";
  };
  put(0, 0, 10, RunStatus::finished);
  put(0, 1, 20, RunStatus::finished);
  put(0, 2, 30, RunStatus::finished);
  put(0, 3, 0, RunStatus::fallen);
  put(1, 0, 50, RunStatus::finished);
  put(1, 1, 60, RunStatus::finished);
  put(2, 0, 999, RunStatus::finished, 2.5);
  return p;
}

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

TEST(Candidates, ReplicatesAreSummarisedAndTheBestHasTheMostReplicates) {
  const std::vector<CandidateRow> rows =
      engine::candidate_table(replicated_log(), {"trot"}, engine::ScoreKind::mean);
  ASSERT_EQ(rows.size(), 3u);
  const engine::ReplicateStats& a = rows[0].stats;
  EXPECT_EQ(a.runs, 4u);
  EXPECT_DOUBLE_EQ(a.mean, 15.0);
  EXPECT_NEAR(a.std_dev, std::sqrt((25 + 25 + 225 + 225) / 3.0), 1e-12);
  EXPECT_NEAR(a.std_error, a.std_dev / 2, 1e-12);
  EXPECT_DOUBLE_EQ(a.median, 15.0);
  EXPECT_DOUBLE_EQ(a.cvar, 0.0);  // the worst quarter: the fall
  EXPECT_DOUBLE_EQ(a.fall_rate, 0.25);
  EXPECT_DOUBLE_EQ(rows[1].stats.mean, 55.0);
  // Point 2 scored 999 at a 2.5 s rung: not comparable with full-length runs. Point 1 has the higher mean,
  // point 0 the more replicates: the best is the one measured best (most replicates) at full length.
  const auto best = engine::best_candidates(rows, 1);
  ASSERT_TRUE(best[0].has_value());
  EXPECT_EQ(best[0]->candidate, 0u);
  const std::vector<CandidateRow> min_rows =
      engine::candidate_table(replicated_log(), {"trot"}, engine::ScoreKind::min);
  EXPECT_DOUBLE_EQ(min_rows[0].stats.score, 0.0);
  EXPECT_DOUBLE_EQ(min_rows[1].stats.score, 50.0);
  const fs::path csv = dir() / "candidates.csv";
  EXPECT_EQ(write_candidates_csv(rows, csv, {"g_c"}), 3u);
  const std::string text = slurp(csv);
  EXPECT_NE(text.find("gait,candidate,rung,g_c,runs,mean,std_dev,std_error,"), std::string::npos) << text;
  EXPECT_NE(text.find("trot,0,,0.04,4,15.0,"), std::string::npos) << text;
  EXPECT_NE(text.find("trot,2,2.5,0.06,1,999.0,"), std::string::npos) << text;
}

}  // namespace
}  // namespace gaitsweep::reports

namespace gaitsweep::reports {
namespace {

// curves.csv: rows round-trip exactly, an empty mean stays empty (never NaN), a torn last line is dropped,
// and the figure plots the means against the steps.
TEST(TrainingCurves, RowsRoundTripAndTheFigureHoldsTheMeans) {
  const std::filesystem::path p = testing::scratch_dir("curves") / "curves.csv";
  const std::vector<std::string> names = {"policy_loss", "value_loss"};
  CurvesRow a{1, 256, 0, std::nullopt, std::nullopt, {0.1, 2.5}};
  CurvesRow b{2, 512, 7, -3.25, 43.8, {-0.003818076802417636, 1e-300}};
  std::string text = curves_header(names) + curves_line(a) + curves_line(b);
  EXPECT_EQ(curves_line(a), "1,256,0,,,0.1,2.5\n");
  {
    std::ofstream o(p);
    o << text << "3,768,9,-2.";  // a killed writer's last line
  }
  const Curves c = read_curves(p);
  EXPECT_EQ(c.diagnostic_names, names);
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_FALSE(c.rows[0].reward_mean.has_value());
  EXPECT_EQ(*c.rows[1].reward_mean, -3.25);
  EXPECT_EQ(c.rows[1].diagnostics, b.diagnostics);
  EXPECT_EQ(curves_line(c.rows[1]), curves_line(b));
  const Figure f = training_figure(c.rows, "t");
  ASSERT_EQ(f.panels.size(), 2u);
  EXPECT_EQ(f.panels[0].series[0].x, std::vector<double>{512});
  EXPECT_EQ(f.panels[1].series[0].y, std::vector<double>{43.8});
  {
    std::ofstream o(p);
    o << text << "3,768,nine,,,0,0\n";
  }
  EXPECT_THROW((void)read_curves(p), std::invalid_argument);
  std::filesystem::remove(p);
}

}  // namespace
}  // namespace gaitsweep::reports

namespace gaitsweep::reports {
namespace {

// The share of the final reward a curve had reached: the first row at or past the fraction of the steps,
// over the last row; nothing when the last reward is not positive or the fraction reaches the last row.
TEST(TrainingCurves, RewardShareIsTheRowAtTheFractionOverTheLast) {
  std::vector<CurvesRow> r = {CurvesRow{1, 100, 1, -5.0, 500.0, {}}, CurvesRow{2, 400, 2, 20.0, 800.0, {}},
                              CurvesRow{3, 700, 3, 45.0, 900.0, {}}, CurvesRow{4, 1000, 4, 50.0, 990.0, {}}};
  EXPECT_DOUBLE_EQ(*reward_share_at(r, 2.0 / 3.0), 0.9);  // 666.7 steps: the row at 700
  EXPECT_DOUBLE_EQ(*reward_share_at(r, 0.3), 0.4);        // 300 steps: the row at 400
  EXPECT_DOUBLE_EQ(*reward_share_at(r, 0.0), -0.1);
  EXPECT_FALSE(reward_share_at(r, 1.0).has_value());  // the last row against itself
  r[1].reward_mean.reset();
  EXPECT_FALSE(reward_share_at(r, 0.3).has_value());
  r[3].reward_mean = -1.0;
  EXPECT_FALSE(reward_share_at(r, 2.0 / 3.0).has_value());
  EXPECT_FALSE(reward_share_at({}, 0.5).has_value());
}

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
    p[static_cast<std::size_t>(i)].folder = "f" + std::to_string(i);
    p[static_cast<std::size_t>(i)].canonical = "/f" + std::to_string(i);
    p[static_cast<std::size_t>(i)].env_steps = 1000;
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
  EXPECT_NE(csv.find("f3,ppo,0.1,0,1000,stochastic,10,0,,,10\n"), std::string::npos) << csv;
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
}

}  // namespace
}  // namespace gaitsweep::reports
