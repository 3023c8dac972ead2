#include "search/search_spec.hpp"

#include <set>

#include <gtest/gtest.h>

#include "search/grid_sampler.hpp"
#include "search/random_sampler.hpp"
#include "search/shard.hpp"
#include "search/spec_fixtures.hpp"

namespace gaitsweep::search {
namespace {

std::string error_of(const nlohmann::json& j) {
  try {
    (void)parse_search_spec(j, "spec.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

using fixtures::small;

TEST(SearchSpec, RangeIncludesItsMax) {
  EXPECT_EQ(range_values(0.04, 0.06, 0.01), (std::vector<double>{0.04, 0.05, 0.06}));
  EXPECT_EQ(range_values(0.8, 1.2, 0.2), (std::vector<double>{0.8, 1.0, 1.2}));
  EXPECT_EQ(range_values(2400, 2500, 50).size(), 3u);
  EXPECT_EQ(range_values(0.23, 0.28, 0.01).size(), 6u);
}

TEST(SearchSpec, SeedGridIs78732PointsPerGait) {
  const SearchSpec s = parse_search_spec(search_preset("seed-grid"), "seed-grid");
  EXPECT_EQ(s.runs_per_gait(), 78732u);
  EXPECT_EQ(s.gaits.size(), 6u);
  EXPECT_EQ(s.total_runs(), 6u * 78732u);
}

// Issue 14, class 3: sizes are computed with checked arithmetic and refused at a documented cap before
// anything is allocated: a grid whose point count passes 2^64, a step that would build 2e11 values, a random
// search of 10^13 trials, a cap-sized grid times replicates.
TEST(SearchSpec, AWholeNumberWrittenAsAFloatIsThatCount) {
  const nlohmann::json spec = {{"gaits", {"trot"}},
                               {"dimensions", {{{"name", "g_c"}, {"min", 0.04}, {"max", 0.06}}}},
                               {"sampler", "random"},
                               {"trials", 1e3},
                               {"replicates", 2.0},
                               {"seed", 7.0},
                               {"validate", {{"top", 3.0}, {"max_replicates", 64.0}}}};
  const SearchSpec s = parse_search_spec(spec, "test");
  EXPECT_EQ(s.trials, 1000u);
  EXPECT_EQ(s.replicates, 2u);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.validate->top, 3u);
  EXPECT_EQ(s.validate->max_replicates, 64u);
  nlohmann::json fraction = spec;
  fraction["trials"] = 1.5;
  EXPECT_NE(error_of(fraction).find("trials = 1.5 is invalid"), std::string::npos) << error_of(fraction);
  nlohmann::json inexact = spec;
  inexact["trials"] = 1e300;  // far past 2^53: not a count it can hold exactly
  EXPECT_NE(error_of(inexact).find("trials = 1e+300 is invalid"), std::string::npos) << error_of(inexact);
}

TEST(SearchSpec, CountsBeyondTheCapsAreRefusedBeforeAnythingIsBuilt) {
  nlohmann::json huge = {{"gaits", {"trot"}}, {"dimensions", nlohmann::json::array()}};
  for (const char* name :
       {"g_c", "h", "d_step", "w", "alpha", "mu"})  // 1000^6 = 10^18 points, 10^6 beyond the cap
    huge["dimensions"].push_back({{"name", name}, {"values", nlohmann::json::array()}});
  const double lo[] = {0.04, 0.24, 0.03, 0.8, 0.5, 1.0};
  for (std::size_t d = 0; d < 6; ++d)
    for (int k = 0; k < 1000; ++k) huge["dimensions"][d]["values"].push_back(lo[d] + 1e-5 * k);
  EXPECT_NE(error_of(huge).find("more than 1000000000 runs"), std::string::npos) << error_of(huge);
  nlohmann::json wraps = huge;  // 10^24: past 2^64, where unchecked arithmetic wrapped
  for (const char* name : {"G_p_joint", "G_d_joint"}) {
    nlohmann::json d = {{"name", name}, {"values", nlohmann::json::array()}};
    for (int k = 0; k < 1000; ++k) d["values"].push_back(0.05 * k);
    wraps["dimensions"].push_back(d);
  }
  EXPECT_NE(error_of(wraps).find("more than 1000000000 runs"), std::string::npos) << error_of(wraps);
  const nlohmann::json fine = {
      {"gaits", {"trot"}},
      {"dimensions", {{{"name", "g_c"}, {"min", 0.04}, {"max", 0.06}, {"step", 1e-13}}}}};
  EXPECT_NE(error_of(fine).find("at most 1e+06 are accepted"), std::string::npos) << error_of(fine);
  const nlohmann::json trials = {{"gaits", {"trot"}},
                                 {"sampler", "random"},
                                 {"trials", 10000000000000ull},
                                 {"dimensions", {{{"name", "g_c"}, {"min", 0.04}, {"max", 0.06}}}}};
  EXPECT_NE(error_of(trials).find("more than 1000000000 runs"), std::string::npos) << error_of(trials);
  nlohmann::json replicated = {
      {"gaits", {"trot", "pace"}}, {"replicates", 1000000}, {"dimensions", nlohmann::json::array()}};
  for (const char* name : {"g_c", "h"}) {
    nlohmann::json d = {{"name", name}, {"values", nlohmann::json::array()}};
    for (int k = 0; k < 1000; ++k) d["values"].push_back((name[0] == 'g' ? 0.04 : 0.24) + 1e-5 * k);
    replicated["dimensions"].push_back(d);
  }
  EXPECT_NE(error_of(replicated).find("more than 1000000000 runs"), std::string::npos)
      << error_of(replicated);
}

// Racing, halving and CMA-ES give points replicates the screen does not count: a count past the cap is
// refused at parse time (it once allocated until bad_alloc, even under --dry-run), naming the field.
TEST(SearchSpec, AdaptiveReplicateCountsPastTheCapAreRefused) {
  const nlohmann::json two = {{{"name", "g_c"}, {"values", {0.04, 0.05}}}};
  const nlohmann::json race = {{"gaits", {"trot"}},
                               {"dimensions", two},
                               {"race", {{"min_replicates", 1000000000}, {"max_replicates", 1000000000}}}};
  EXPECT_NE(error_of(race).find("race.max_replicates = 1000000000"), std::string::npos) << error_of(race);
  nlohmann::json within = race;  // 2 points x 5e8 replicates: at the cap, accepted
  within["race"] = {{"min_replicates", 1}, {"max_replicates", 500000000}};
  EXPECT_EQ(error_of(within), "");
  const nlohmann::json halving = {
      {"gaits", {"trot"}},
      {"base", {{"duration", 1.0}}},
      {"dimensions", two},
      {"halving", {{"durations", {0.5, 1.0}}, {"eta", 2}, {"replicates", {1, 1000000000}}}}};
  EXPECT_NE(error_of(halving).find("halving.replicates = 1000000000"), std::string::npos)
      << error_of(halving);
  const nlohmann::json cmaes = {{"gaits", {"trot"}},
                                {"sampler", "cmaes"},
                                {"replicates", 1000000000},
                                {"dimensions", {{{"name", "g_c"}, {"min", 0.04}, {"max", 0.06}}}}};
  EXPECT_NE(error_of(cmaes).find("the cmaes sampler with replicates = 1000000000"), std::string::npos)
      << error_of(cmaes);
  nlohmann::json restarts = cmaes;  // 1000 x 10^5 x (2^11 - 1) runs: the doubled populations pass the cap
  restarts["replicates"] = 1;
  restarts["cmaes"] = {{"generations", 1000}, {"popsize", 100000}, {"restarts", 10}};
  EXPECT_NE(error_of(restarts).find("more than 1000000000 runs"), std::string::npos) << error_of(restarts);
}

// Halving's shorter rungs are scenarios too: each is validated before the first run (a rung that could not
// hold the base's checkpoints, or shorter than a step, once failed whole at run time), and a duration
// dimension, which halving would override, is refused.
TEST(SearchSpec, EveryHalvingRungIsCheckedBeforeAnyRun) {
  nlohmann::json j = {{"gaits", {"trot"}},
                      {"base", {{"duration", 2.0}, {"checkpoints", {1.5}}}},
                      {"dimensions", {{{"name", "g_c"}, {"values", {0.04, 0.05, 0.06}}}}},
                      {"halving", {{"durations", {0.5, 2.0}}, {"eta", 3}}}};
  EXPECT_NE(error_of(j).find("halving.durations[0] = 0.5 s, gait trot: checkpoints[0]"), std::string::npos)
      << error_of(j);
  j["base"].erase("checkpoints");
  EXPECT_EQ(error_of(j), "");
  j["halving"]["durations"] = {0.0001, 2.0};
  EXPECT_NE(error_of(j).find("halving.durations[0] = 0.0001 s, gait trot: duration = 0.0001 is out of range"),
            std::string::npos)
      << error_of(j);
  j["halving"]["durations"] = {1.0, 2.0};
  j["dimensions"] = {{{"name", "duration"}, {"values", {0.5, 1.0}}}};
  EXPECT_NE(error_of(j).find("dimension duration conflicts with halving"), std::string::npos) << error_of(j);
}

// base.replicate was silently overridden by each run's own replicate: refused, saying what moves the starts.
TEST(SearchSpec, ABaseReplicateIsRefused) {
  const nlohmann::json j = {{"gaits", {"trot"}},
                            {"base", {{"replicate", 3}}},
                            {"dimensions", {{{"name", "g_c"}, {"values", {0.04, 0.05}}}}}};
  EXPECT_NE(error_of(j).find("base.replicate = 3 is not allowed: the search gives each run its replicate"),
            std::string::npos)
      << error_of(j);
}

// A misspelled incumbent ("hnad") silently made each gait its own incumbent: refused, with the names
// accepted.
TEST(SearchSpec, AnIncumbentNoGaitHasIsRefused) {
  nlohmann::json j = {{"gaits", {"trot/grid-best"}},
                      {"dimensions", {{{"name", "g_c"}, {"values", {0.04, 0.05}}}}},
                      {"validate", {{"incumbent", "hnad"}}}};
  const std::string e = error_of(j);
  EXPECT_NE(
      e.find("validate.incumbent = \"hnad\" is a variant of none of the search's gaits; accepted: hand"),
      std::string::npos)
      << e;
  EXPECT_NE(e.find("grid-best"), std::string::npos) << e;
  j["validate"]["incumbent"] = "hand";
  EXPECT_EQ(error_of(j), "");
  j["validate"]["incumbent"] = "grid-best";  // a variant the gait has
  EXPECT_EQ(error_of(j), "");
}

TEST(SearchSpec, MalformedSpecificationsNameTheField) {
  auto with_dim = [](nlohmann::json d) {
    nlohmann::json j = small();
    j["dimensions"][0] = d;
    return j;
  };
  EXPECT_NE(error_of(with_dim({{"name", "g_cc"}, {"values", {1}}})).find("'g_cc' is unknown"),
            std::string::npos);
  EXPECT_NE(error_of(with_dim({{"name", "g_c"}, {"values", nlohmann::json::array()}})).find("non-empty"),
            std::string::npos);
  EXPECT_NE(error_of(with_dim({{"name", "g_c"}, {"min", 0.04}, {"max", 0.06}, {"step", 0}})).find("step = 0"),
            std::string::npos);
  EXPECT_NE(error_of(with_dim({{"name", "g_c"}, {"min", 0.06}, {"max", 0.04}, {"step", 0.01}}))
                .find("min = 0.06 > max"),
            std::string::npos);
  EXPECT_NE(error_of(with_dim({{"name", "g_c"}, {"values", {0.05, 0.5}}})).find("0.5 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of(with_dim({{"name", "g_c"}, {"values", {"high"}}})).find("not a number"),
            std::string::npos);
  EXPECT_NE(error_of(with_dim({{"name", "g_c"}, {"min", 0.04}, {"max", 0.06}})).find("no values for a grid"),
            std::string::npos);
  // Each h and g_p is fine alone; together the deepest stance target is out of the leg's reach.
  nlohmann::json reach = small();
  reach["dimensions"] = {{{"name", "h"}, {"values", {0.25, 0.345}}},
                         {{"name", "g_p"}, {"values", {0.01, 0.03}}}};
  EXPECT_NE(error_of(reach).find("out of reach"), std::string::npos) << error_of(reach);
  nlohmann::json j = small();
  j["dimension"] = j["dimensions"];
  EXPECT_NE(error_of(j).find("'dimension' is unknown"), std::string::npos);
  j = small();
  j["gaits"] = {"trot", "canter"};
  EXPECT_NE(error_of(j).find("'canter' is unknown"), std::string::npos);
  j = small();
  j["base"]["duration"] = "long";
  EXPECT_NE(error_of(j).find("duration"), std::string::npos);
  j = small();
  j["base"]["duration"] = -1;
  EXPECT_NE(error_of(j).find("duration = -1 is out of range"), std::string::npos);
  EXPECT_EQ(error_of(small()), "");
}

}  // namespace
}  // namespace gaitsweep::search
