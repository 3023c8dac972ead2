// The multi-objective search: what a point's runs say, which points its validation re-runs, the front read
// back from a log with each point's status and hypervolume, and the specification's checks (NSGA-II itself:
// nsga2_sampler_test.cpp).

#include "search/front.hpp"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "engine/config_error.hpp"
#include "engine/records/validation.hpp"
#include "search/nsga2_sampler.hpp"
#include "search/random_sampler.hpp"
#include "search/sampler.hpp"
#include "search/spec_fixtures.hpp"

namespace gaitsweep::search {
namespace {

using engine::FrontStatus;

using fixtures::front_spec;

ObjectiveSample sample(bool fell, double v, std::optional<double> cot) {
  return {fell, {v, cot}, {std::nullopt}};
}

engine::RunRecord record(std::uint64_t point, std::uint64_t replicate, double v, double cot,
                         bool fell = false) {
  engine::RunRecord r;
  r.gait = "trot";
  r.candidate = point;
  r.index = point * 100 + replicate % 100;
  r.replicate = replicate;
  r.point = {{"g_c", 0.03 + 0.001 * static_cast<double>(point)}, {"h", 0.25}};
  r.result.v_forward = v;
  r.result.cot = cot;
  r.result.status = fell ? engine::RunStatus::fallen : engine::RunStatus::finished;
  return r;
}

TEST(FrontEstimate, ObjectivesAreOverTheRunsThatDidNotFallAndTheFallRateIsAConstraint) {
  const SearchSpec spec = front_spec();
  // Four runs, one fell (its speed of 0.1 is a run cut short and counts in no mean): mean v 0.6, cot 1.
  const engine::FrontEstimate e = estimate_of(spec, {sample(false, 0.5, 0.9), sample(false, 0.7, 1.1),
                                                     sample(true, 0.1, 5.0), sample(false, 0.6, 1.0)});
  EXPECT_EQ(e.runs, 4);
  EXPECT_EQ(e.falls, 1);
  EXPECT_DOUBLE_EQ(*e.mean[0], 0.6);
  EXPECT_DOUBLE_EQ(*e.mean[1], 1.0);
  EXPECT_NEAR(*e.std_error[0], 0.1 / std::sqrt(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(*e.constraint_value[0], 0.25);
  EXPECT_TRUE(e.feasible());  // 0.25 <= 0.25
  // Two falls in four: 0.5 against 0.25, violated by 0.25 (relative to a bound of size < 1).
  const engine::FrontEstimate f =
      estimate_of(spec, {sample(true, 0, 1), sample(true, 0, 1), sample(false, 1, 1), sample(false, 1, 1)});
  EXPECT_DOUBLE_EQ(f.violation, 0.25);
  // No run measured the CoT: infeasible, whatever the constraints say.
  const engine::FrontEstimate g = estimate_of(spec, {sample(false, 1, std::nullopt)});
  EXPECT_FALSE(g.mean[1].has_value());
  EXPECT_GE(g.violation, 1.0);
}

TEST(FrontCandidates, TheFeasibleNonDominatedPointsWithTheMostCrowdedDroppedFirst) {
  const SearchSpec spec = front_spec();  // max_points 3
  const auto est = [&](double v, double cot, bool fell_often = false) {
    std::vector<ObjectiveSample> runs(4, sample(false, v, cot));
    if (fell_often) runs[0].fell = runs[1].fell = true;
    return estimate_of(spec, runs);
  };
  // The front by (v max, cot min): (0.2, 0.5), (0.5, 0.8), (0.55, 0.85), (1.0, 1.5); (0.4, 1.0) is
  // dominated; (2.0, 0.1) would dominate all but falls too often.
  const std::vector<engine::FrontEstimate> screen = {est(0.2, 0.5),   est(0.5, 0.8), est(0.4, 1.0),
                                                     est(0.55, 0.85), est(1.0, 1.5), est(2.0, 0.1, true)};
  // Four on the front, three kept: the extremes stay, and of the middle two (0.5, 0.8) is the more crowded:
  // its neighbours span 0.35 / 0.8 of the speeds and 0.35 / 1.0 of the costs (0.79), (0.55, 0.85)'s
  // 0.5 / 0.8 and 0.7 / 1.0 (1.33).
  const std::vector<std::size_t> kept = front_candidates(spec, screen);
  EXPECT_EQ(kept, (std::vector<std::size_t>{0, 3, 4}));
  const SearchSpec wide = front_spec({{"front", {{"holdout", 4}, {"max_points", 10}}}});
  EXPECT_EQ(front_candidates(wide, screen), (std::vector<std::size_t>{0, 1, 3, 4}));
}

TEST(FrontOf, StatusesOnTheFreshMeansAndTheHypervolumeOfWhatStaysFeasible) {
  const SearchSpec spec = front_spec({{"front", {{"holdout", 4}, {"max_points", 10}}}});
  std::vector<engine::RunRecord> log;
  const auto runs = [&](std::uint64_t point, std::uint64_t first, std::vector<std::pair<double, double>> vc,
                        int falls = 0) {
    for (std::size_t k = 0; k < vc.size(); ++k)
      log.push_back(record(point, first + k, vc[k].first, vc[k].second, static_cast<int>(k) < falls));
  };
  const std::uint64_t fresh = engine::kFreshReplicates;
  // On the screen, four points trade speed for cost, none dominated.
  runs(0, 0, {{0.3, 0.5}, {0.3, 0.5}});
  runs(1, 0, {{0.6, 0.9}, {0.6, 0.9}});
  runs(2, 0, {{0.65, 1.0}, {0.65, 1.0}});
  runs(3, 0, {{1.0, 1.5}, {1.0, 1.5}});
  // Fresh: point 0 holds; point 2's runs spread widely around (0.7, 0.9) and dominate point 1's tight
  // (0.5, 1.1); half of point 3's fresh runs fall.
  runs(0, fresh, {{0.3, 0.5}, {0.31, 0.51}, {0.29, 0.49}, {0.3, 0.5}});
  runs(1, fresh, {{0.5, 1.1}, {0.51, 1.11}, {0.49, 1.09}, {0.5, 1.1}});
  runs(2, fresh, {{0.7, 0.9}, {0.9, 1.3}, {0.5, 0.5}, {0.7, 0.9}});
  runs(3, fresh, {{0.68, 0.85}, {0.68, 0.85}, {0.68, 0.85}, {0.68, 0.85}}, 2);  // half its fresh runs fall
  const engine::Front f = front_of(spec, log);
  ASSERT_EQ(f.gaits.size(), 1u);
  const engine::GaitFront& g = f.gaits[0];
  EXPECT_EQ(g.screened, 4u);
  EXPECT_EQ(g.feasible, 4u);
  ASSERT_EQ(g.points.size(), 4u);
  EXPECT_EQ(g.points[0].status, FrontStatus::front);
  EXPECT_EQ(g.points[3].status, FrontStatus::infeasible);  // 2 of 4 fell: 0.5 > 0.25
  EXPECT_EQ(g.points[2].status, FrontStatus::front);
  // Point 1 against point 2: speeds 0.5 and 0.7, standard errors 0.0041 and 0.082: the gap of 0.2 is past
  // 1.96 x 0.082 = 0.16, so point 1 is dominated, not tied.
  EXPECT_EQ(g.points[1].status, FrontStatus::dominated);
  EXPECT_EQ(g.points[1].dominated_by, std::optional<std::uint64_t>(2));
  // The hypervolume of the feasible fresh means (0.3, 0.5), (0.5, 1.1), (0.7, 0.9) up to (0, 3): the
  // staircase of (0.3, 0.5) and (0.7, 0.9): 0.3 x 2.5 + 0.4 x 2.1 = 1.59.
  ASSERT_TRUE(g.hypervolume.has_value());
  EXPECT_NEAR(*g.hypervolume, 0.3 * 2.5 + 0.4 * 2.1, 1e-12);
  EXPECT_EQ(f.constraints, (std::vector<std::string>{"fall_rate <= 0.25"}));
}

TEST(FrontOf, APointDominatedWithinTheIntervalsIsTiedNotDominated) {
  const SearchSpec spec = front_spec();
  std::vector<engine::RunRecord> log;
  const std::uint64_t fresh = engine::kFreshReplicates;
  for (std::uint64_t k = 0; k < 2; ++k) {
    log.push_back(record(0, k, 0.5, 1.0));
    log.push_back(record(1, k, 0.6, 1.2));
  }
  // Fresh: point 1 is a little faster and cheaper on average, but its runs spread widely.
  const double v1[] = {0.2, 0.9, 0.3, 0.8}, c1[] = {0.5, 1.4, 0.7, 1.2};
  for (std::uint64_t k = 0; k < 4; ++k) {
    log.push_back(record(0, fresh + k, 0.5, 1.0));
    log.push_back(record(1, fresh + k, v1[k], c1[k]));
  }
  const engine::GaitFront g = front_of(spec, log).gaits.at(0);
  ASSERT_EQ(g.points.size(), 2u);
  EXPECT_EQ(g.points[0].status, FrontStatus::tied);  // (0.5, 1.0) against (0.55, 0.95) +- 0.3
  EXPECT_EQ(g.points[0].dominated_by, std::optional<std::uint64_t>(1));
  EXPECT_EQ(g.points[1].status, FrontStatus::front);
}

TEST(FrontOf, WithoutAValidationTheFrontIsTheScreensOwnMeansAndNoFreshRunIsAsked) {
  const SearchSpec spec = front_spec({{"front", false}});
  EXPECT_FALSE(spec.front.validate);
  EXPECT_EQ(to_json(spec)["front"], nlohmann::json(false));
  std::vector<engine::RunRecord> log = {record(0, 0, 0.5, 1.0), record(0, 1, 0.7, 1.2),
                                        record(1, 0, 0.2, 0.4)};
  const engine::Front f = front_of(spec, log);
  EXPECT_FALSE(f.validated);
  ASSERT_EQ(f.gaits.at(0).points.size(), 2u);
  EXPECT_DOUBLE_EQ(*f.gaits[0].points[0].fresh.mean[0], 0.6);  // the screen's mean
  EXPECT_EQ(f.gaits[0].points[0].status, FrontStatus::front);
  // The sampler is the screen alone: 10 random points, one run each, then nothing.
  std::unique_ptr<Sampler> sampler = make_sampler(spec);
  int asked = 0;
  while (std::optional<Candidate> c = sampler->ask()) {
    EXPECT_LT(c->replicate, engine::kFreshReplicates);
    engine::RunRecord r = record(c->point_id, c->replicate, 0.5, 1.0);
    sampler->tell(*c, r);
    ++asked;
  }
  EXPECT_EQ(asked, 10);
  EXPECT_TRUE(sampler->exhausted());
}

TEST(FrontSpec, BadInputIsNamedWithWhatIsAccepted) {
  const auto error_of = [](nlohmann::json extra) -> std::string {
    try {
      (void)front_spec(std::move(extra));
    } catch (const engine::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of({{"objectives",
                       {{{"metric", "speed"}, {"goal", "max"}}, {{"metric", "cot"}, {"goal", "min"}}}}})
                .find("objectives[0].metric = \"speed\" is not a run metric; accepted: t_end"),
            std::string::npos);
  EXPECT_NE(
      error_of({{"objectives", {{{"metric", "cot"}, {"goal", "max"}}}}}).find("expected 2 to 4 objectives"),
      std::string::npos);
  EXPECT_NE(error_of({{"objectives",
                       {{{"metric", "cot"}, {"goal", "up"}}, {{"metric", "v_forward"}, {"goal", "max"}}}}})
                .find("objectives[0].goal"),
            std::string::npos);
  EXPECT_NE(error_of({{"constraints", {{{"metric", "fall_rate"}}}}}).find("constraints[0] needs"),
            std::string::npos);
  EXPECT_NE(error_of({{"constraints", {{{"metric", "v_forward"}, {"min", 1}, {"max", 0.5}}}}})
                .find("min = 1.0 is above max = 0.5"),
            std::string::npos);
  EXPECT_NE(
      error_of({{"sampler", "nsga2"}, {"trials", 0}, {"nsga2", {{"popsize", 7}}}}).find("nsga2.popsize = 7"),
      std::string::npos);
  EXPECT_NE(error_of({{"refine", {{"keep", {2}}, {"replicates", {2}}}}}).find("refine ranks by one score"),
            std::string::npos);
  EXPECT_NE(error_of({{"validate", {{"top", 2}}}}).find("validates its front"), std::string::npos);
  EXPECT_NE(error_of({{"front", {{"holdout", 1}}}}).find("front.holdout = 1 is invalid"), std::string::npos);
  // Without objectives, neither nsga2 nor constraints mean anything.
  try {
    (void)parse_search_spec({{"gaits", {"trot"}},
                             {"dimensions", {{{"name", "h"}, {"min", 0.24}, {"max", 0.28}}}},
                             {"sampler", "nsga2"}},
                            "test");
    ADD_FAILURE() << "nsga2 without objectives was accepted";
  } catch (const engine::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the nsga2 sampler needs \"objectives\""), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gaitsweep::search
