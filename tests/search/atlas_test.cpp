// The gait atlas: cells from the screen, the choice on fresh replicates, the claim on the hold-out, bands
// compared across gaits, switches; a small atlas run whole, resumed from a cut log and on one thread.

#include "search/atlas.hpp"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "model_support.hpp"
#include "reports/atlas_report.hpp"
#include "sim/world_factory.hpp"
#include "test_support.hpp"

namespace gaitsweep::search {
namespace {

using engine::AtlasCell;
using engine::AtlasEstimate;
using engine::AtlasPoint;
using engine::AtlasSettings;

AtlasEstimate estimate(int runs, int falls, double v, double cot, double cot_se = 0.01) {
  AtlasEstimate e;
  e.runs = runs;
  e.falls = falls;
  e.measured = runs - falls;
  e.v_mean = v;
  e.v_std_error = 0.005;
  e.cot_mean = cot;
  e.cot_std_error = cot_se;
  return e;
}

AtlasPoint point(std::uint64_t id, AtlasEstimate screen) {
  AtlasPoint p;
  p.candidate = id;
  p.point = {{"omega_swing", 50.0 + static_cast<double>(id)}};
  p.screen = screen;
  return p;
}

TEST(AtlasStats, AnEstimateIsOverTheRunsThatStoodAndHaveACot) {
  const AtlasEstimate e = engine::estimate_of(
      {{false, 0.5, 1.0}, {false, 0.7, 2.0}, {true, 0.1, 9.0}, {false, 0.6, std::nullopt}});
  EXPECT_EQ(e.runs, 4);
  EXPECT_EQ(e.falls, 1);
  EXPECT_EQ(e.measured, 2);
  EXPECT_DOUBLE_EQ(e.v_mean, 0.6);
  EXPECT_DOUBLE_EQ(e.cot_mean, 1.5);
  EXPECT_NEAR(e.cot_std_error, 0.5, 1e-12);  // sd 0.707 over sqrt 2
  EXPECT_NEAR(e.v_std_error, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(e.fall_rate(), 0.25);
}

TEST(AtlasCells, EachBandTakesTheCheapestPointsThatKeptTheFallRate) {
  AtlasSettings s;
  s.band_width = 0.1;
  s.contenders = 2;
  const std::vector<AtlasPoint> points = {
      point(1, estimate(4, 0, 0.25, 2.0)), point(2, estimate(4, 0, 0.22, 1.5)),
      point(3, estimate(4, 1, 0.28, 0.5)),  // the cheapest of the band, but it fell once in 4 runs
      point(4, estimate(4, 0, 0.29, 1.7)), point(5, estimate(4, 0, 0.61, 3.0)),
      point(6, estimate(4, 0, -0.2, 0.1)),  // backwards: no band
  };
  const std::vector<AtlasCell> cells = screen_cells("trot", points, s);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0].band, 2);
  EXPECT_DOUBLE_EQ(cells[0].v_lo, 0.2);
  EXPECT_DOUBLE_EQ(cells[0].v_hi, 0.30000000000000004);
  ASSERT_EQ(cells[0].contenders.size(), 2u);
  EXPECT_EQ(cells[0].contenders[0].candidate, 2u);
  EXPECT_EQ(cells[0].contenders[1].candidate, 4u);
  EXPECT_EQ(cells[1].band, 6);
  EXPECT_EQ(cells[1].contenders[0].candidate, 5u);
}

TEST(AtlasCells, TheFrontStagesPointsAreContendersBesideTheScreensNeverInsteadOfThem) {
  AtlasSettings s;
  s.band_width = 0.1;
  s.contenders = 2;
  const std::uint64_t f = kFrontIds;
  // Band 0.2-0.3: three front-stage points cheaper on their screen runs than any screened one.
  const std::vector<AtlasPoint> points = {
      point(1, estimate(4, 0, 0.25, 2.0)),
      point(2, estimate(4, 0, 0.22, 1.5)),
      point(3, estimate(4, 0, 0.23, 1.8)),
      point(f + 7, estimate(2, 0, 0.26, 1.0)),
      point(f + 8, estimate(2, 0, 0.27, 1.1)),
      point(f + 9, estimate(2, 0, 0.28, 1.2)),
      point(kTransferIds + f + 3, estimate(4, 0, 0.24, 1.9)),  // an id with both bits: a moved point
  };
  EXPECT_TRUE(is_front_point(f + 7));
  EXPECT_FALSE(is_front_point(kTransferIds + f + 3));
  const std::vector<AtlasCell> cells = screen_cells("trot", points, s);
  ASSERT_EQ(cells.size(), 1u);
  std::vector<std::uint64_t> ids;
  for (const AtlasPoint& p : cells[0].contenders) ids.push_back(p.candidate);
  // The two cheapest of each source, cheapest first.
  EXPECT_EQ(ids, (std::vector<std::uint64_t>{f + 7, f + 8, 2, 3}));
}

TEST(AtlasCells, TheChoiceIsTheCheapestFreshPointThatKeptTheConstraintAndTheBand) {
  AtlasSettings s;
  AtlasCell c;
  c.band = 2;
  c.v_lo = 0.2;
  c.v_hi = 0.3;
  c.contenders = {point(1, estimate(4, 0, 0.25, 1.0)), point(2, estimate(4, 0, 0.25, 1.1)),
                  point(3, estimate(4, 0, 0.25, 1.2)), point(4, estimate(4, 0, 0.25, 1.3))};
  c.contenders[0].fresh = estimate(16, 2, 0.25, 0.9);  // falls 12.5 % > 5 %
  c.contenders[1].fresh = estimate(16, 0, 0.31, 0.8);  // left the band
  c.contenders[2].fresh = estimate(16, 0, 0.24, 1.4);
  c.contenders[3].fresh = estimate(16, 0, 0.21, 1.25);
  choose(c, s);
  ASSERT_TRUE(c.chosen);
  EXPECT_EQ(*c.chosen, 3u);
  judge_claim(c, estimate(24, 0, 0.22, 1.3), s);
  EXPECT_EQ(c.verdict, AtlasCell::Verdict::holds);
  judge_claim(c, estimate(24, 2, 0.22, 1.3), s);  // 8.3 % of the hold-out fell
  EXPECT_EQ(c.verdict, AtlasCell::Verdict::claim_fell);
  judge_claim(c, estimate(24, 0, 0.19, 1.3), s);
  EXPECT_EQ(c.verdict, AtlasCell::Verdict::claim_off_band);

  for (AtlasPoint& p : c.contenders) p.fresh = estimate(16, 3, 0.25, 1.0);
  choose(c, s);
  EXPECT_FALSE(c.chosen);
  EXPECT_EQ(c.verdict, AtlasCell::Verdict::none_held);
}

AtlasCell held(const std::string& gait, int band, double v, double cot, double se) {
  AtlasCell c;
  c.gait = gait;
  c.band = band;
  c.v_lo = band * 0.1;
  c.v_hi = (band + 1) * 0.1;
  c.contenders = {point(static_cast<std::uint64_t>(band), estimate(4, 0, v, cot))};
  c.chosen = 0;
  c.claim = estimate(24, 0, v, cot, se);
  c.verdict = AtlasCell::Verdict::holds;
  return c;
}

TEST(AtlasBands, TheCheapestIsSeparatedOnlyWhereTheDifferenceIntervalExcludesZero) {
  AtlasSettings s;
  std::vector<AtlasCell> cells = {held("walk", 3, 0.35, 1.00, 0.02), held("trot", 3, 0.34, 1.10, 0.02),
                                  held("pace", 3, 0.36, 1.50, 0.02), held("walk", 4, 0.45, 1.20, 0.05),
                                  held("trot", 4, 0.44, 1.15, 0.05)};
  cells.push_back(held("bound", 4, 0.45, 0.5, 0.01));
  cells.back().verdict = AtlasCell::Verdict::claim_fell;  // not counted
  const std::vector<engine::AtlasBand> bands = compare_bands(cells, s);
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_EQ(bands[0].gaits, (std::vector<std::string>{"walk", "trot", "pace"}));
  EXPECT_NEAR(*bands[0].difference, 0.10, 1e-12);
  EXPECT_NEAR(*bands[0].difference_std_error, 0.02 * std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(bands[0].separated);  // 0.10 - 1.96 x 0.028 > 0
  EXPECT_EQ(bands[1].gaits, (std::vector<std::string>{"trot", "walk"}));
  EXPECT_FALSE(bands[1].separated);  // 0.05 - 1.96 x 0.071 < 0

  const std::vector<engine::AtlasSwitch> sw = gait_switches(bands, cells, s);
  ASSERT_EQ(sw.size(), 1u);
  EXPECT_EQ(sw[0].from_gait, "walk");
  EXPECT_EQ(sw[0].to_gait, "trot");
  EXPECT_DOUBLE_EQ(sw[0].v_below, 0.35);
  EXPECT_DOUBLE_EQ(sw[0].v_above, 0.45);
  EXPECT_FALSE(sw[0].decided);
  // trot - walk: +0.10 at 0.345 m/s, -0.05 at 0.445 m/s: they cross two thirds of the way.
  ASSERT_TRUE(sw[0].v_cross);
  EXPECT_NEAR(*sw[0].v_cross, 0.345 + 0.1 * 2.0 / 3.0, 1e-12);

  // A band with no cell between two others breaks the ladder: no switch is claimed across it.
  for (AtlasCell& c : cells)
    if (c.band == 4) c.band = 5;
  EXPECT_TRUE(gait_switches(compare_bands(cells, s), cells, s).empty());
}

// A screen small enough for a test: two gaits, a Latin hypercube of 6 points over the frequencies, 1 s runs.
AtlasSpec small_spec() {
  AtlasSpec spec;
  spec.screen = parse_search_spec(nlohmann::json::parse(R"({
    "base": {"duration": 1.0, "stop_on_fall": true},
    "gaits": ["trot/hand", "walk/hand"],
    "dimensions": [{"name": "omega_swing", "min": 25, "max": 120, "log": true},
                   {"name": "omega_stance", "min": 12, "max": 50}],
    "sampler": "lhs", "trials": 6, "replicates": 2, "starts": "per_point", "validate": false})"),
                                  "test");
  spec.settings.band_width = 0.2;
  spec.settings.contenders = 2;
  spec.settings.fresh = 2;
  spec.settings.holdout = 3;
  spec.settings.front_popsize = 4;  // the front stage: 4 + 4 NSGA-II points per gait, one run each
  spec.settings.front_generations = 1;
  spec.settings.front_replicates = 1;
  return spec;
}

using testing::model;

std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Atlas, ASmallAtlasKeepsItsConstraintsAndResumesToTheSameFiles) {
  const std::filesystem::path whole = testing::scratch_dir("atlas") / "whole";
  std::filesystem::remove_all(whole);
  const AtlasSpec spec = small_spec();
  const AtlasOutcome full = run_atlas(spec, model(), 2, whole);
  ASSERT_FALSE(full.interrupted);
  const engine::Atlas& a = full.atlas;
  ASSERT_FALSE(a.cells.empty());
  ASSERT_EQ(a.presets.size(), 2u);
  int holding = 0;
  for (const AtlasCell& c : a.cells) {
    ASSERT_FALSE(c.contenders.empty());
    // At most 2 of the screen's (and its moved points) and 2 of the front stage's.
    const auto fronted = std::count_if(c.contenders.begin(), c.contenders.end(),
                                       [](const AtlasPoint& p) { return is_front_point(p.candidate); });
    EXPECT_LE(fronted, 2);
    EXPECT_LE(static_cast<long>(c.contenders.size()) - fronted, 2);
    for (const AtlasPoint& p : c.contenders) {
      EXPECT_EQ(p.screen.falls, 0) << c.gait << " band " << c.band;  // the screen's constraint
      EXPECT_GE(p.screen.v_mean, c.v_lo);
      EXPECT_LT(p.screen.v_mean, c.v_hi);
      ASSERT_TRUE(p.fresh);
      EXPECT_EQ(p.fresh->runs, 2);
    }
    if (c.verdict != AtlasCell::Verdict::holds) continue;
    ++holding;
    EXPECT_EQ(c.claim->runs, 3);
    EXPECT_EQ(c.claim->falls, 0);
    EXPECT_GT(c.claim->cot_mean, 0.0);
    EXPECT_GE(c.claim->v_mean, c.v_lo);
    EXPECT_LT(c.claim->v_mean, c.v_hi);
  }
  EXPECT_GT(holding, 0);
  for (const engine::AtlasBand& b : a.bands) {
    ASSERT_FALSE(b.gaits.empty());
    EXPECT_EQ(b.gaits.size() >= 2, b.difference.has_value());
    if (b.difference) {
      EXPECT_GE(*b.difference, 0.0);  // cheapest first
    }
  }

  // The speed ramp: the atlas's schedule first, then each gait's own; the atlas's runs each band's cheapest.
  ASSERT_GE(a.ramps.size(), 2u);
  EXPECT_EQ(a.ramps[0].schedule, "atlas");
  ASSERT_EQ(a.ramps[0].segments.size(), a.bands.size());
  for (std::size_t k = 0; k < a.bands.size(); ++k) {
    EXPECT_EQ(a.ramps[0].segments[k].label.rfind(a.bands[k].gaits.front() + " ", 0), 0u)
        << a.ramps[0].segments[k].label;
    EXPECT_EQ(a.ramps[0].segments[k].estimate.runs, 8);  // the default ramp replicates
  }
  EXPECT_EQ(a.ramps[0].whole.runs, 8);
  // atlas.json reads back to the same atlas.
  EXPECT_EQ(engine::to_json(engine::atlas_from_json(engine::to_json(a), "atlas.json")), engine::to_json(a));

  // Run again: nothing runs, the same atlas.
  const AtlasOutcome again = run_atlas(spec, model(), 2, whole);
  EXPECT_EQ(again.runs_simulated, 0);
  EXPECT_TRUE(again.rejected.empty()) << again.rejected.front();
  EXPECT_EQ(engine::to_json(again.atlas), engine::to_json(a));

  // Logs cut short, each with a torn last line, as a kill -9 leaves them: the rest runs, the files are the
  // uninterrupted run's, byte for byte.
  const std::filesystem::path cut = testing::scratch_dir("atlas") / "cut";
  std::filesystem::remove_all(cut);
  std::filesystem::create_directories(cut / "screen");
  std::filesystem::create_directories(cut / "front");
  std::filesystem::copy_file(whole / "atlas-spec.json", cut / "atlas-spec.json");
  std::filesystem::copy_file(whole / "screen" / "search.json", cut / "screen" / "search.json");
  std::filesystem::copy_file(whole / "front" / "search.json", cut / "front" / "search.json");
  const std::string screen_log = testing::slurp(whole / "screen" / "results.jsonl");
  const std::string front_log = testing::slurp(whole / "front" / "results.jsonl");
  const std::string cells_log = testing::slurp(whole / "cells.jsonl");
  ASSERT_EQ(count_lines(screen_log), 24u);
  // The front stage's 16 runs, fewer where a child repeats a point already run.
  ASSERT_GE(count_lines(front_log), 12u);
  ASSERT_LE(count_lines(front_log), 16u);
  ASSERT_GE(count_lines(cells_log), 4u);
  const auto cut_after = [](const std::string& log, int lines) {
    std::size_t at = 0;
    for (int k = 0; k < lines; ++k) at = log.find('\n', at) + 1;
    return log.substr(0, at) + log.substr(at, 17);
  };
  {
    std::ofstream(cut / "screen" / "results.jsonl", std::ios::binary) << cut_after(screen_log, 10);
    std::ofstream(cut / "front" / "results.jsonl", std::ios::binary) << cut_after(front_log, 5);
    std::ofstream(cut / "cells.jsonl", std::ios::binary) << cut_after(cells_log, 2);
  }
  const AtlasOutcome resumed = run_atlas(spec, model(), 2, cut);
  EXPECT_EQ(resumed.lines_resumed, 2);
  // The screen's 10 lines and the front stage's 5, and any point of the front stage that repeats one of them.
  EXPECT_GE(resumed.screen_resumed, 10u + 5u);
  EXPECT_LE(resumed.screen_resumed, 10u + 5u + (16u - count_lines(front_log)));
  EXPECT_EQ(testing::slurp(cut / "screen" / "results.jsonl"), screen_log);
  EXPECT_EQ(testing::slurp(cut / "front" / "results.jsonl"), front_log);
  EXPECT_EQ(testing::slurp(cut / "cells.jsonl"), cells_log);
  EXPECT_EQ(engine::to_json(resumed.atlas), engine::to_json(a));

  // On one thread: the same atlas.
  const std::filesystem::path one = testing::scratch_dir("atlas") / "one_thread";
  std::filesystem::remove_all(one);
  const AtlasOutcome single = run_atlas(spec, model(), 1, one);
  EXPECT_EQ(testing::slurp(one / "cells.jsonl"), cells_log);
  EXPECT_EQ(reports::atlas_csv(single.atlas), reports::atlas_csv(a));
}

TEST(AtlasCells, EnginesAgreeWhereTheCheckKeepsTheConstraintTheBandAndTheCotWithinTheInterval) {
  AtlasSettings s;
  s.check_backend = "mujoco";
  AtlasCell c = held("trot", 3, 0.35, 1.00, 0.02);
  judge_check(c, estimate(24, 0, 0.36, 1.04, 0.02), s);  // 0.04 apart, 1.96 x 0.028 = 0.055
  EXPECT_TRUE(*c.engines_agree);
  judge_check(c, estimate(24, 0, 0.36, 1.10, 0.02), s);
  EXPECT_FALSE(*c.engines_agree);
  judge_check(c, estimate(24, 0, 0.41, 1.00, 0.02), s);  // left the band
  EXPECT_FALSE(*c.engines_agree);
  judge_check(c, estimate(24, 3, 0.35, 1.00, 0.02), s);  // fell in 3 of 24
  EXPECT_FALSE(*c.engines_agree);

  // The band's cheapest agrees only where the check ranks it cheapest too.
  std::vector<AtlasCell> cells = {held("walk", 3, 0.35, 1.00, 0.02), held("trot", 3, 0.34, 1.10, 0.02)};
  judge_check(cells[0], estimate(24, 0, 0.35, 1.30, 0.02), s);
  judge_check(cells[1], estimate(24, 0, 0.34, 1.12, 0.02), s);
  std::vector<engine::AtlasBand> bands = compare_bands(cells, s);
  ASSERT_EQ(bands.size(), 1u);
  EXPECT_FALSE(*bands[0].engines_agree);
  EXPECT_EQ(*bands[0].check_cheapest, "trot");
  judge_check(cells[0], estimate(24, 0, 0.35, 1.01, 0.02), s);
  bands = compare_bands(cells, s);
  EXPECT_TRUE(*bands[0].engines_agree);
  // The other engine's speed may leave the band: the same points are ranked wherever it took them ...
  judge_check(cells[0], estimate(24, 0, 0.45, 1.01, 0.02), s);
  EXPECT_FALSE(*cells[0].engines_agree);  // the cell's own values differ
  EXPECT_TRUE(*compare_bands(cells, s)[0].engines_agree);
  // ... but a point that falls there too often is out of the ranking.
  judge_check(cells[0], estimate(24, 3, 0.35, 1.01, 0.02), s);
  bands = compare_bands(cells, s);
  EXPECT_FALSE(*bands[0].engines_agree);
  EXPECT_EQ(*bands[0].check_cheapest, "trot");
}

TEST(Atlas, TheCheckBackendReScoresEveryCellThatHolds) {
  if (!sim::backend_available(sim::Backend::mujoco)) GTEST_SKIP() << "this build has no MuJoCo";
  const std::filesystem::path dir = testing::scratch_dir("atlas") / "checked";
  std::filesystem::remove_all(dir);
  AtlasSpec spec = small_spec();
  spec.settings.check_backend = "mujoco";
  const AtlasOutcome out = run_atlas(spec, model(), 2, dir);
  int checked = 0;
  for (const AtlasCell& c : out.atlas.cells) {
    EXPECT_EQ(c.check.has_value(), c.verdict == AtlasCell::Verdict::holds) << c.gait << " band " << c.band;
    if (!c.check) continue;
    ++checked;
    EXPECT_EQ(c.check->runs, 3);
    EXPECT_TRUE(c.engines_agree.has_value());
    // Another engine: the same starts give other runs.
    EXPECT_NE(c.check->cot_mean, c.claim->cot_mean);
  }
  EXPECT_GT(checked, 0);
  for (const engine::AtlasBand& b : out.atlas.bands) EXPECT_TRUE(b.engines_agree.has_value());
  // One line of the check stage per checked cell.
  const std::string log = testing::slurp(dir / "cells.jsonl");
  int lines = 0;
  for (std::size_t at = 0; (at = log.find("\"stage\":\"check\"", at)) != std::string::npos; ++at) ++lines;
  EXPECT_EQ(lines, checked);
}

TEST(AtlasSchedule, ASpeedRampOverTheBandsEachItsCheapestGaitsPoint) {
  engine::Atlas a;
  a.settings.band_width = 0.1;
  a.cells = {held("walk/hand", 2, 0.25, 1.0, 0.02), held("trot/hand", 2, 0.25, 1.2, 0.02),
             held("trot/hand", 3, 0.35, 0.9, 0.02), held("trot/hand", 5, 0.55, 0.8, 0.02)};
  a.bands = compare_bands(a.cells, AtlasSettings{});
  const nlohmann::json j = atlas_schedule(a, "", 12.0);
  EXPECT_DOUBLE_EQ(j["speed"][0]["v"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(j["speed"][1]["v"].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(j["speed"][1]["t"].get<double>(), 12.0);
  EXPECT_DOUBLE_EQ(j["blend"].get<double>(), 0.5);  // 3 s per band
  const nlohmann::json& g = j["gaits"];
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0]["preset"], "walk/hand");
  EXPECT_DOUBLE_EQ(g[0]["up_to"].get<double>(), 0.30000000000000004);
  EXPECT_EQ(g[1]["preset"], "trot/hand");
  EXPECT_DOUBLE_EQ(g[1]["params"]["omega_swing"].get<double>(), 53.0);  // the chosen point's coordinates
  EXPECT_DOUBLE_EQ(g[1]["up_to"].get<double>(), 0.5);  // band 4 holds no cell: band 3's point runs on
  EXPECT_FALSE(g[2].contains("up_to"));
  // One gait's own: its cells on the same ramp.
  const nlohmann::json trot = atlas_schedule(a, "trot/hand", 12.0);
  EXPECT_EQ(trot["gaits"].size(), 3u);
  EXPECT_EQ(trot["gaits"][0]["preset"], "trot/hand");
  EXPECT_EQ(trot["speed"], j["speed"]);
  EXPECT_THROW((void)atlas_schedule(a, "gallop/hand", 12.0), std::invalid_argument);
}

TEST(Atlas, EditedLinesAreNamedAndRunAgain) {
  const AtlasSpec spec = small_spec();
  const std::string good =
      R"({"stage":"fresh","gait":"trot/hand","candidate":3,"samples":[[false,0.5,1.2],[false,0.4,null]]})";
  const std::string text =
      good + "\n" + R"({"stage":"warmup","gait":"trot/hand","candidate":3,"samples":[]})" + "\n" +
      R"({"stage":"fresh","gait":"canter","candidate":3,"samples":[]})" + "\n" +
      R"({"stage":"fresh","gait":"trot/hand","candidate":3,"samples":[[false,0.5,1.2]]})" + "\n" +
      R"({"stage":"holdout","gait":"walk/hand","candidate":1,"samples":[[false,0.5,-1],[false,0.5,1],[true,0,null]]})" +
      "\n" + R"({"stage":"fresh","gait":"walk/h)";
  const ResumedAtlasLines r = resumed_atlas_lines(text, spec, "cells.jsonl");
  ASSERT_EQ(r.done.size(), 1u);
  const AtlasLine& line = r.done.at(line_key("fresh", "trot/hand", 3));
  ASSERT_EQ(line.samples.size(), 2u);
  EXPECT_FALSE(line.samples[1].cot);
  ASSERT_EQ(r.rejected.size(), 4u);
  EXPECT_NE(r.rejected[0].find(
                "cells.jsonl:2: stage = \"warmup\"; accepted: transfer, fresh, holdout, preset, check, ramp"),
            std::string::npos)
      << r.rejected[0];
  EXPECT_NE(r.rejected[1].find("cells.jsonl:3: gait = \"canter\""), std::string::npos) << r.rejected[1];
  EXPECT_NE(r.rejected[2].find("cells.jsonl:4: samples = "), std::string::npos) << r.rejected[2];
  EXPECT_NE(r.rejected[2].find("this stage's 2 runs"), std::string::npos) << r.rejected[2];
  EXPECT_NE(r.rejected[3].find("cot (null or a finite CoT >= 0)"), std::string::npos) << r.rejected[3];
}

TEST(Atlas, SettingsOutOfRangeAreRefusedNamingTheOption) {
  AtlasSpec spec = small_spec();
  spec.settings.band_width = 0;
  EXPECT_THROW(
      {
        try {
          validate(spec);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("--band = 0 is out of range; accepted: 0 < band <= 10"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      std::invalid_argument);
  spec = small_spec();
  spec.settings.max_fall_rate = 1.5;
  EXPECT_THROW(validate(spec), std::invalid_argument);
  spec = small_spec();
  spec.settings.holdout = 1;
  EXPECT_THROW(validate(spec), std::invalid_argument);
  spec = small_spec();
  spec.screen.validate = ValidateSpec{};
  EXPECT_THROW(validate(spec), std::invalid_argument);
  spec = small_spec();
  spec.settings.check_backend = "bullet";  // the screen's own
  EXPECT_THROW(validate(spec), std::invalid_argument);
  spec.settings.check_backend = "ode";
  EXPECT_THROW(validate(spec), std::invalid_argument);
}

}  // namespace
}  // namespace gaitsweep::search
