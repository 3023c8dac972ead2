// The refinement stage (search/refine_sampler.hpp), the screens it follows (per-point starts, the Latin
// hypercube) and the shrunk means it ranks by; on a synthetic objective whose best lies past a bound, so the
// stage must end on the face, and the summary must say the range cut the optimum off.

#include <array>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "engine/records/results_log.hpp"
#include "engine/records/validation.hpp"
#include "reports/search_outputs.hpp"
#include "reports/validation_summary.hpp"
#include "search/candidate.hpp"
#include "search/fall_split.hpp"
#include "search/lhs_sampler.hpp"
#include "search/neighbourhood_shrinkage.hpp"
#include "search/record_filter.hpp"
#include "search/refine_sampler.hpp"
#include "search/shrinkage.hpp"
#include "search/spec_fixtures.hpp"
#include "search/sweep.hpp"
#include "test_support.hpp"

namespace gaitsweep::search {
namespace {
namespace fs = std::filesystem;

using fixtures::spec_of;

// Runs nothing: each run's objective is a function of its scenario, every run `steps` long (50: the whole
// 0.05 s of these specs).
class ObjectiveExecutor final : public engine::Executor {
 public:
  explicit ObjectiveExecutor(std::function<double(const engine::Scenario&)> objective)
      : objective_(std::move(objective)) {}
  std::vector<std::optional<engine::RunResult>> run(const std::vector<engine::Scenario>& batch,
                                                    const std::atomic<bool>*) override {
    std::vector<std::optional<engine::RunResult>> out;
    for (const engine::Scenario& s : batch) {
      engine::RunResult r;
      r.objective = objective_(s);
      r.v_base = 0.5;
      if (zero_is_a_fall && r.objective == 0) r.fallen = r.fallen_eq18 = true;
      r.steps = steps;
      out.emplace_back(r);
    }
    return out;
  }
  [[nodiscard]] int workers() const override { return 1; }
  long steps = 50;
  bool zero_is_a_fall = false;  ///< an objective of 0 is a run eq. 18 ended

 private:
  std::function<double(const engine::Scenario&)> objective_;
};

// A deterministic draw in [0, 1) of a run: its start and its point.
double run_hash(const engine::Scenario& s) {
  const double x =
      12.9898 * static_cast<double>(s.replicate % 1000003) + 7919 * s.params.foot.g_c + 311 * s.params.foot.h;
  const double h = std::sin(x) * 43758.5453;
  return h - std::floor(h);
}

// A slope that rises with g_c past the range's top (0.05) and a bowl in h at 0.255, plus noise from the
// CPG start (the scenario's replicate): the best of the box is g_c = 0.05 exactly, h near 0.255.
class SlopeExecutor final : public engine::Executor {
 public:
  std::vector<std::optional<engine::RunResult>> run(const std::vector<engine::Scenario>& batch,
                                                    const std::atomic<bool>* stop) override {
    return inner_.run(batch, stop);
  }
  [[nodiscard]] int workers() const override { return 1; }

 private:
  ObjectiveExecutor inner_{[](const engine::Scenario& s) {
    const double noise = 3 * std::sin(12.9898 * static_cast<double>(s.replicate % 100003));
    return 100 + 4000 * s.params.foot.g_c - 2e5 * std::pow(s.params.foot.h - 0.255, 2) + noise;
  }};
};

nlohmann::json slope_spec() {
  nlohmann::json j = fixtures::lhs_spec();
  j["refine"] = {{"keep", {6, 3, 2}}, {"replicates", {3, 6, 12}}, {"poll", 2}, {"step", 0.25}};
  j["validate"] = {
      {"top", 2}, {"replicates", 4}, {"max_replicates", 8}, {"holdout", 6}, {"incumbent", false}};
  return j;
}

TEST(RefineSampler, ItMovesOntoTheFaceTheOptimumLiesBeyondAndSaysSo) {
  const SearchSpec spec = spec_of(slope_spec());
  const fs::path dir = testing::scratch_dir("refine") / "slope";
  fs::remove_all(dir);
  SlopeExecutor executor;
  SweepOptions o;
  o.out_dir = dir;
  (void)run_sweep(spec, executor, o);
  std::vector<engine::RunRecord> records;
  (void)engine::for_each_record(dir / "results.jsonl",
                                [&](const engine::RunRecord& r) { records.push_back(r); });
  // The refinement ran the bound itself (the LHS's top level is one point; the poll's clamped moves add
  // more), and its survivors have 12 runs.
  std::map<std::uint64_t, int> runs_of;
  bool on_face_refined = false;
  for (const engine::RunRecord& r : records) {
    if (engine::is_validation_run(r)) continue;
    ++runs_of[r.candidate];
    for (const auto& [k, v] : r.point)
      if (k == "g_c" && v.get<double>() == 0.05 && r.candidate >= kRefinePoints) on_face_refined = true;
  }
  EXPECT_TRUE(on_face_refined);
  int most = 0;
  for (const auto& [p, n] : runs_of) most = std::max(most, n);
  EXPECT_EQ(most, 12);
  // The answer lies on g_c's upper bound, and the summary names it.
  const reports::SearchSummary summary = reports::write_search_outputs(dir, outputs_spec(spec));
  ASSERT_TRUE(summary.by_gait.at(0).validation.has_value());
  const nlohmann::json v = reports::to_json(summary)["by_gait"][0]["validation"];
  ASSERT_TRUE(v.is_object());
  EXPECT_EQ(v["recommended"]["point"]["g_c"].get<double>(), 0.05) << v.dump(1);
  bool named = false;
  for (const nlohmann::json& b : v["bounds"])
    named = named || (b["dimension"] == "g_c" && b["side"] == "upper" && b["answer"].get<bool>());
  EXPECT_TRUE(named) << v["bounds"].dump(1);
  const std::string md = reports::validation_markdown(spec.gaits, {summary.by_gait[0].validation});
  EXPECT_NE(md.find("trot: g_c at its upper bound 0.05 (within 5 % of the range) for the answer"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("on hold-out replicates that the choice did not see"), std::string::npos) << md;
  // The claim is the hold-out's: 6 runs that the race did not choose with, from kHoldoutReplicates on.
  ASSERT_FALSE(v["holdout"].is_null());
  EXPECT_EQ(v["holdout"]["runs"], 6);
  EXPECT_EQ(v["claim"]["from"], "holdout");
  double sum = 0;
  int n = 0;
  for (const engine::RunRecord& r : records)
    if (r.replicate >= engine::kHoldoutReplicates &&
        r.candidate == v["recommended"]["candidate"].get<std::uint64_t>()) {
      sum += engine::replicate_objective(r);
      ++n;
    }
  ASSERT_EQ(n, 6);
  EXPECT_NEAR(v["holdout"]["mean"].get<double>(), sum / n, 1e-9);
  // Every line passes the search's own record filter (a resume trusts them).
  const engine::RecordFilter filter = record_filter(spec);
  for (const engine::RunRecord& r : records) EXPECT_EQ(filter(r), std::nullopt) << r.run_id;
}

TEST(RefineSampler, ItSpendsOnTheLeadersNotOnEveryPoint) {
  nlohmann::json j = slope_spec();
  j["validate"] = false;
  const SearchSpec spec = spec_of(j);
  const fs::path dir = testing::scratch_dir("refine") / "spend";
  fs::remove_all(dir);
  SlopeExecutor executor;
  SweepOptions o;
  o.out_dir = dir;
  (void)run_sweep(spec, executor, o);
  std::map<std::uint64_t, int> runs_of;
  (void)engine::for_each_record(dir / "results.jsonl",
                                [&](const engine::RunRecord& r) { ++runs_of[r.candidate]; });
  int with_12 = 0, with_6 = 0;
  for (const auto& [p, n] : runs_of) {
    with_12 += n >= 12 ? 1 : 0;
    with_6 += n >= 6 ? 1 : 0;
  }
  EXPECT_EQ(with_12, 2);     // keep[2]
  EXPECT_LE(with_6, 3 + 2);  // keep[1], and keep[2] may take a point of the last poll
  EXPECT_GE(with_6, 3);
  EXPECT_GT(runs_of.size(), 12u);  // the polls added points to the screen's 12
}

// Runs a spec on the executor into a fresh folder; the runs per point (candidate id) it logged.
std::map<std::uint64_t, int> runs_per_point(const SearchSpec& spec, engine::Executor& executor,
                                            const std::string& name) {
  const fs::path dir = testing::scratch_dir("refine") / name;
  fs::remove_all(dir);
  SweepOptions o;
  o.out_dir = dir;
  (void)run_sweep(spec, executor, o);
  std::map<std::uint64_t, int> runs_of;
  (void)engine::for_each_record(dir / "results.jsonl",
                                [&](const engine::RunRecord& r) { ++runs_of[r.candidate]; });
  return runs_of;
}

TEST(RefineSampler, SharesOfTheScreenKeepAsManyPointsOnAScreenOfAnySize) {
  RefineSpec shipped;  // 30, 8 and 2 of 800 points, though 0.0375 x 800 rounds to 30.000000000000004
  shipped.keep_share = {0.0375, 0.01, 0.0025};
  EXPECT_EQ(refine_keep(shipped, 0, 800), 30u);
  EXPECT_EQ(refine_keep(shipped, 1, 800), 8u);
  EXPECT_EQ(refine_keep(shipped, 2, 800), 2u);
  EXPECT_EQ(refine_keep(shipped, 0, 175), 7u);  // 6.6, rounded up
  EXPECT_EQ(refine_keep(shipped, 2, 175), 1u);  // at least one
  for (const auto& [trials, kept] :
       std::vector<std::pair<int, std::array<int, 3>>>{{12, {6, 3, 2}}, {40, {20, 10, 4}}}) {
    nlohmann::json j = slope_spec();
    j["validate"] = false;
    j["trials"] = trials;
    j["refine"] = {{"keep", {0.5, 0.25, 0.1}}, {"replicates", {3, 6, 12}}, {"poll", 0}};
    const SearchSpec spec = spec_of(j);
    SlopeExecutor executor;
    const std::map<std::uint64_t, int> runs_of =
        runs_per_point(spec, executor, "share" + std::to_string(trials));
    std::array<int, 3> with{};
    for (const auto& [p, n] : runs_of)
      for (std::size_t r = 0; r < 3; ++r) with[r] += n >= std::array{3, 6, 12}[r] ? 1 : 0;
    EXPECT_EQ(runs_of.size(), static_cast<std::size_t>(trials));
    EXPECT_EQ(with, kept) << trials << " screened points";  // ceil(share x points) per round
  }
}

// Every point alike, each run's noise its own (point and start): a race that no replicate count decides.
// Every point alike, each run's noise its own (point and start): a race that no replicate count decides.
ObjectiveExecutor tied_executor() {
  return ObjectiveExecutor([](const engine::Scenario& s) { return 100 + 20 * run_hash(s); });
}

// A smooth bump in (g_c, h), its top 100 at g_c 0.045, h 0.25, under a run's noise of +-150: one run of a
// point says little, its neighbours' runs say much.
double noisy_bump_truth(double g_c, double h) {
  const double x = (g_c - 0.045) / 0.02, y = (h - 0.25) / 0.04;
  return 100 * std::exp(-(x * x + y * y) / (2 * 0.25 * 0.25));
}

// The search run whole into a fresh scratch folder of that name.
fs::path swept(const SearchSpec& spec, engine::Executor& executor, const std::string& name) {
  const fs::path dir = testing::scratch_dir("refine") / name;
  fs::remove_all(dir);
  SweepOptions o;
  o.out_dir = dir;
  (void)run_sweep(spec, executor, o);
  return dir;
}

// The slope spec on an 11 x 11 grid of g_c and h, screened whole, no validation.
nlohmann::json grid_screen_spec() {
  nlohmann::json j = slope_spec();
  j["dimensions"] = {{{"name", "g_c"}, {"min", 0.03}, {"max", 0.05}, {"step", 0.002}},
                     {{"name", "h"}, {"min", 0.23}, {"max", 0.28}, {"step", 0.005}}};
  j["sampler"] = "grid";
  j.erase("trials");
  j["validate"] = false;
  return j;
}

TEST(RefineSampler, WithPoolTheLeadersAreTheBestByTheirNeighbourhoodsMeans) {
  nlohmann::json j = grid_screen_spec();
  std::set<std::uint64_t> kept[2];
  for (int pool = 0; pool < 2; ++pool) {
    j["refine"] = {{"keep", {0.05}}, {"replicates", {2}}, {"poll", 0}, {"pool", pool == 1}};
    const SearchSpec spec = spec_of(j);
    ObjectiveExecutor executor([](const engine::Scenario& s) {
      return noisy_bump_truth(s.params.foot.g_c, s.params.foot.h) + 300 * (run_hash(s) - 0.5);
    });
    const fs::path dir = swept(spec, executor, "bump" + std::to_string(pool));
    // The screen's runs (one per point), placed as the refinement places them, ranked independently.
    std::map<std::uint64_t, int> runs_of;
    std::vector<PlacedPoint> placed;
    std::vector<std::uint64_t> ids;
    (void)engine::for_each_record(dir / "results.jsonl", [&](const engine::RunRecord& r) {
      if (runs_of[r.candidate]++ > 0) return;
      const std::vector<double> v = {r.point_value("g_c").value_or(0), r.point_value("h").value_or(0)};
      placed.push_back({.x = scaled_coordinates(spec.dimensions, v),
                        .runs = {.runs = 1, .mean = r.result.objective, .std_dev = 0}});
      ids.push_back(r.candidate);
    });
    ASSERT_EQ(placed.size(), 121u);
    std::vector<double> m;
    for (const PlacedPoint& p : placed) m.push_back(p.runs.mean);
    if (pool == 1) m = neighbourhood_means(placed).means;
    std::vector<std::size_t> order(m.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return m[a] > m[b]; });
    std::set<std::uint64_t> expected;
    for (std::size_t k = 0; k < 7; ++k) expected.insert(ids[order[k]]);  // ceil(0.05 x 121)
    for (const auto& [p, n] : runs_of)
      if (n >= 2) kept[pool].insert(p);
    EXPECT_EQ(kept[pool], expected) << (pool ? "pooled" : "own means");
  }
  EXPECT_NE(kept[0], kept[1]);  // the neighbours changed whom the round keeps
}

// With split_falls the round keeps the best by the runs told apart by falls (search/fall_split.hpp), computed
// here independently from the log; on a box whose fall rate grows with g_c they are not pooling's leaders.
TEST(RefineSampler, WithSplitFallsTheLeadersAreTheBestByTheirSplitMeans) {
  nlohmann::json j = grid_screen_spec();
  std::set<std::uint64_t> kept[2];
  for (int split = 0; split < 2; ++split) {
    j["refine"] = {
        {"keep", {0.05}}, {"replicates", {2}}, {"poll", 0}, {"pool", true}, {"split_falls", split == 1}};
    const SearchSpec spec = spec_of(j);
    // Falls at 0.1 to 0.6 from the low g_c to the high; a walk scores 200 to 300 the other way (h adds
    // nothing), spread by +-40.
    ObjectiveExecutor executor([](const engine::Scenario& s) {
      const double x = (s.params.foot.g_c - 0.03) / 0.02, u = run_hash(s);
      if (u < 0.1 + 0.5 * x) return 0.0;
      return 200 + 100 * x + 80 * (std::fmod(u * 7919, 1.0) - 0.5);
    });
    executor.zero_is_a_fall = true;
    const fs::path dir = swept(spec, executor, "falls" + std::to_string(split));
    std::map<std::uint64_t, int> runs_of;
    std::vector<PlacedSplit> placed;
    std::vector<PlacedPoint> whole;
    std::vector<std::uint64_t> ids;
    std::size_t falls = 0;
    (void)engine::for_each_record(dir / "results.jsonl", [&](const engine::RunRecord& r) {
      if (runs_of[r.candidate]++ > 0) return;
      const std::vector<double> v = {r.point_value("g_c").value_or(0), r.point_value("h").value_or(0)};
      const bool ended = engine::replicate_ended_by_fall(r);
      falls += ended ? 1 : 0;
      const RankingRuns runs = ranking_runs({r.result.objective}, {ended});
      placed.push_back({.x = scaled_coordinates(spec.dimensions, v), .runs = runs.split});
      whole.push_back({.x = scaled_coordinates(spec.dimensions, v), .runs = runs.all});
      ids.push_back(r.candidate);
    });
    ASSERT_EQ(placed.size(), 121u);
    EXPECT_GT(falls, 30u);
    const std::vector<double> m =
        split == 1 ? fall_split_means(placed).means : neighbourhood_means(whole).means;
    std::vector<std::size_t> order(m.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return m[a] > m[b]; });
    std::set<std::uint64_t> expected;
    for (std::size_t k = 0; k < 7; ++k) expected.insert(ids[order[k]]);
    for (const auto& [p, n] : runs_of)
      if (n >= 2) kept[split].insert(p);
    EXPECT_EQ(kept[split], expected) << (split ? "falls apart" : "pooled whole");
  }
  EXPECT_NE(kept[0], kept[1]);
}

// The validation takes its contenders in the split ranking too: the top 3 by fall_split_means over every
// search run (screen and refinement), computed here from the log.
TEST(RefineSampler, WithSplitFallsTheContendersAreTheBestByTheSplitRanking) {
  nlohmann::json j = grid_screen_spec();
  j["refine"] = {{"keep", {0.1}}, {"replicates", {3}}, {"poll", 0}, {"pool", true}, {"split_falls", true}};
  j["validate"] = {{"top", 3}, {"replicates", 2}, {"max_replicates", 2}, {"incumbent", false}};
  const SearchSpec spec = spec_of(j);
  ObjectiveExecutor executor([](const engine::Scenario& s) {
    const double x = (s.params.foot.g_c - 0.03) / 0.02, u = run_hash(s);
    return u < 0.1 + 0.5 * x ? 0.0 : 200 + 100 * x + 80 * (std::fmod(u * 7919, 1.0) - 0.5);
  });
  executor.zero_is_a_fall = true;
  const fs::path dir = swept(spec, executor, "falls-validated");
  std::map<std::uint64_t, std::map<std::uint64_t, std::pair<double, bool>>> runs;
  std::map<std::uint64_t, std::vector<double>> values;
  std::set<std::uint64_t> contenders;
  (void)engine::for_each_record(dir / "results.jsonl", [&](const engine::RunRecord& r) {
    if (engine::is_validation_run(r)) {
      contenders.insert(r.candidate);
      return;
    }
    runs[r.candidate][r.replicate] = {r.result.objective, engine::replicate_ended_by_fall(r)};
    values[r.candidate] = {r.point_value("g_c").value_or(0), r.point_value("h").value_or(0)};
  });
  std::vector<PlacedSplit> placed;
  std::vector<std::uint64_t> ids;
  for (const auto& [id, by_replicate] : runs) {
    std::vector<double> objectives;
    std::vector<bool> ended;
    for (const auto& [k, run] : by_replicate) {
      objectives.push_back(run.first);
      ended.push_back(run.second);
    }
    placed.push_back({.x = scaled_coordinates(spec.dimensions, values[id]),
                      .runs = ranking_runs(objectives, ended).split});
    ids.push_back(id);
  }
  const std::vector<double> m = fall_split_means(placed).means;
  std::vector<std::size_t> order(m.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return m[a] > m[b]; });
  const std::set<std::uint64_t> expected = {ids[order[0]], ids[order[1]], ids[order[2]]};
  EXPECT_EQ(contenders, expected);
}

TEST(RefineSpec, BadKeysAreNamedWithWhatIsAccepted) {
  auto error_of = [](const nlohmann::json& extra) {
    nlohmann::json j = slope_spec();
    j.update(extra);
    try {
      (void)spec_of(j);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of({{"refine", {{"keep", {4, 2}}, {"replicates", {2}}}}}).find("one of each per round"),
            std::string::npos);
  EXPECT_NE(error_of({{"refine", {{"keep", {2, 4}}, {"replicates", {2, 4}}}}}).find("non-increasing"),
            std::string::npos);
  EXPECT_NE(error_of({{"refine", {{"step", 2}}}}).find("refine.step = 2 is invalid"), std::string::npos);
  EXPECT_NE(error_of({{"refine", {{"kep", 2}}}}).find("refine.kep is unknown; accepted: keep"),
            std::string::npos);
  EXPECT_NE(error_of({{"refine", {{"keep", {0.5, 2}}, {"replicates", {2, 4}}}}})
                .find("refine.keep[1] = 2 is invalid; expected a share 0 < share < 1"),
            std::string::npos);
  EXPECT_NE(error_of({{"refine", {{"keep", {2, 0.5}}, {"replicates", {2, 4}}}}})
                .find("refine.keep[1] = 0.5 is invalid; expected a whole number from 1"),
            std::string::npos);
  EXPECT_NE(error_of({{"refine", {{"keep", {0.1, 0.2}}, {"replicates", {2, 4}}}}}).find("non-increasing"),
            std::string::npos);
  EXPECT_NE(error_of({{"refine", {{"pool", 1}}}}).find("refine.pool = 1 is invalid; expected true or false"),
            std::string::npos);
  EXPECT_NE(error_of({{"refine", {{"split_falls", "yes"}}}})
                .find("refine.split_falls = \"yes\" is invalid; expected true or false"),
            std::string::npos);
  EXPECT_NE(error_of({{"refine", {{"split_falls", true}}}})
                .find("refine.split_falls = true needs refine.pool = true"),
            std::string::npos);
  EXPECT_NE(error_of({{"validate", {{"budget", -1}}}}).find("validate.budget = -1 is invalid; expected 0"),
            std::string::npos);
  EXPECT_NE(error_of({{"starts", "each"}}).find("shared, per_point"), std::string::npos);
  EXPECT_NE(error_of({{"validate", {{"holdout", -1}}}}).find("validate.holdout"), std::string::npos);
  EXPECT_NE(error_of({{"validate", {{"choose", "best"}}}}).find("elitist, best_estimate"), std::string::npos);
  EXPECT_NE(error_of({{"halving", {{"durations", {0.02, 0.05}}}}}).find("refine"), std::string::npos);
  // The resolved spec writes what it read, and an earlier spec's search.json keeps its form.
  const SearchSpec s = spec_of(slope_spec());
  EXPECT_EQ(to_json(s)["refine"]["keep"], nlohmann::json({6, 3, 2}));
  nlohmann::json shares = slope_spec();
  shares["refine"]["keep"] = {0.5, 0.25, 0.125};
  EXPECT_EQ(to_json(spec_of(shares))["refine"]["keep"], nlohmann::json({0.5, 0.25, 0.125}));
  EXPECT_EQ(spec_of(to_json(spec_of(shares))).refine, spec_of(shares).refine);
  EXPECT_FALSE(to_json(s)["refine"].contains("pool"));  // written only when set
  shares["refine"]["pool"] = true;
  EXPECT_EQ(to_json(spec_of(shares))["refine"]["pool"], true);
  EXPECT_TRUE(spec_of(to_json(spec_of(shares))).refine->pool);
  EXPECT_FALSE(to_json(spec_of(shares))["refine"].contains("split_falls"));  // written only when set
  shares["refine"]["split_falls"] = true;
  EXPECT_EQ(to_json(spec_of(shares))["refine"]["split_falls"], true);
  EXPECT_TRUE(spec_of(to_json(spec_of(shares))).refine->split_falls);
  EXPECT_EQ(to_json(s)["validate"]["holdout"], 6);
  nlohmann::json old = slope_spec();
  old.erase("refine");
  old.erase("starts");
  old["validate"] = {{"top", 2}};
  EXPECT_FALSE(to_json(spec_of(old)).contains("starts"));
  EXPECT_FALSE(to_json(spec_of(old))["validate"].contains("holdout"));
}

TEST(ValidationSampler, ABudgetStopsTheRaceBeforeTheGaitsRunsPassIt) {
  nlohmann::json j = slope_spec();
  j["refine"] = {{"keep", {4}}, {"replicates", {2}}, {"poll", 0}};
  j["validate"] = {
      {"top", 3}, {"replicates", 4}, {"max_replicates", 64}, {"holdout", 6}, {"incumbent", false}};
  auto total = [](const std::map<std::uint64_t, int>& runs_of) {
    int n = 0;
    for (const auto& [p, k] : runs_of) n += k;
    return n;
  };
  ObjectiveExecutor executor = tied_executor();
  // Unbounded, the tied race doubles towards 64 replicates: past 100 runs in all.
  const int unbounded = total(runs_per_point(spec_of(j), executor, "unbounded"));
  EXPECT_GT(unbounded, 100);
  // 5 runs per point: 60 in all. Screen and refinement 16, the first round 12, the hold-out 6: 34; the
  // round to 8 replicates (12 more) fits, the one to 16 (24 more) would pass: 16 + 24 + 24 + 6 = 70 > 60.
  j["validate"]["budget"] = 5;
  const SearchSpec bounded = spec_of(j);
  EXPECT_EQ(to_json(bounded)["validate"]["budget"], 5);
  const int spent = total(runs_per_point(bounded, executor, "bounded"));
  EXPECT_LE(spent, 5 * 12);
  EXPECT_GE(spent, 16 + 12 + 6);  // the first round and the hold-out always run
  // 3 runs per point, 36: the first round and the hold-out (34) only. Runs that stop at half their duration
  // count half (14 after the first round): the same budget buys the next round of them.
  j["validate"]["budget"] = 3;
  const int whole = total(runs_per_point(spec_of(j), executor, "whole"));
  EXPECT_EQ(whole, 16 + 12 + 6);
  executor.steps = 25;
  const int halves = total(runs_per_point(spec_of(j), executor, "halves"));
  EXPECT_GT(halves, whole);
  EXPECT_LE(halves, 2 * 3 * 12);
}

}  // namespace
}  // namespace gaitsweep::search
