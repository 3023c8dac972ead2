// NSGA-II as an ask/tell sampler: a known front reached better than by random sampling at its budget; the
// same seed the same points.

#include "search/nsga2_sampler.hpp"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "engine/config_error.hpp"
#include "engine/records/validation.hpp"
#include "search/front.hpp"
#include "search/pareto.hpp"
#include "search/random_sampler.hpp"
#include "search/sampler.hpp"
#include "search/search_spec.hpp"
#include "search/spec_fixtures.hpp"

namespace gaitsweep::search {
namespace {

using fixtures::front_spec;

// ZDT1 (Zitzler, Deb and Thiele 2000) on the unit cube of five dimensions, as speed (1 - f1, max) and cost
// (f2, min): NSGA-II's points reach a front whose hypervolume random sampling at the same budget does not.
const nlohmann::json kFiveDimensions = {{{"name", "g_c"}, {"min", 0.03}, {"max", 0.07}},
                                        {{"name", "h"}, {"min", 0.24}, {"max", 0.28}},
                                        {{"name", "d_step"}, {"min", 0.02}, {"max", 0.04}},
                                        {{"name", "w"}, {"min", 0.8}, {"max", 1.2}},
                                        {{"name", "alpha"}, {"min", 40}, {"max", 60}}};

double zdt1_hypervolume(const SearchSpec& spec, Sampler& sampler) {
  std::vector<std::vector<double>> seen;
  while (std::optional<Candidate> c = sampler.ask()) {
    std::vector<double> x;
    for (std::size_t d = 0; d < spec.dimensions.size(); ++d)
      x.push_back((c->values[d] - spec.dimensions[d].min) /
                  (spec.dimensions[d].max - spec.dimensions[d].min));
    double rest = 0;
    for (std::size_t d = 1; d < x.size(); ++d) rest += x[d];
    const double g = 1 + 9 * rest / static_cast<double>(x.size() - 1), f1 = x[0];
    engine::RunRecord r;
    r.candidate = c->point_id;
    r.result.v_forward = 1 - f1;
    r.result.cot = g * (1 - std::sqrt(f1 / g));
    seen.push_back(evaluation_of(spec, estimate_of(spec, {objective_sample(spec, r)})).f);
    sampler.tell(*c, r);
  }
  EXPECT_TRUE(sampler.exhausted());
  return hypervolume(seen, {-0.0, 3.0});
}

TEST(Nsga2Sampler, ReachesAKnownFrontBetterThanRandomSamplingAtTheSameBudget) {
  for (int seed = 0; seed < 3; ++seed) {
    const nlohmann::json common = {
        {"seed", seed}, {"dimensions", kFiveDimensions}, {"constraints", nlohmann::json::array()}};
    nlohmann::json nsga = common, random = common;
    nsga.update({{"sampler", "nsga2"}, {"nsga2", {{"generations", 10}, {"popsize", 12}}}});
    random["trials"] = 132;
    const SearchSpec ns = front_spec(nsga), rs = front_spec(random);
    Nsga2Sampler n(ns);
    RandomSampler r(rs);
    const double hv_n = zdt1_hypervolume(ns, n), hv_r = zdt1_hypervolume(rs, r);
    // The true front (g = 1: cost 1 - sqrt(1 - speed)) dominates 3 - 1/3 up to (speed 0, cost 3).
    EXPECT_LT(hv_n, 3 - 1.0 / 3 + 1e-9) << "seed " << seed;
    EXPECT_GT(hv_n, hv_r) << "seed " << seed;
  }
}

TEST(Nsga2Sampler, TheSameSeedGivesTheSamePointsAndAnotherSeedOthers) {
  const auto points = [](int seed) {
    const SearchSpec s = front_spec({{"sampler", "nsga2"},
                                     {"trials", 0},
                                     {"seed", seed},
                                     {"replicates", 2},
                                     {"nsga2", {{"generations", 2}, {"popsize", 4}}}});
    Nsga2Sampler n(s);
    std::vector<std::vector<double>> out;
    while (std::optional<Candidate> c = n.ask()) {
      out.push_back(c->values);
      engine::RunRecord r;
      r.candidate = c->point_id;
      r.result.v_forward = c->values[0];
      r.result.cot = c->values[1];
      n.tell(*c, r);
    }
    EXPECT_EQ(out.size(), 3u * 4u * 2u);  // three populations of 4, 2 replicates each
    return out;
  };
  EXPECT_EQ(points(1), points(1));
  EXPECT_NE(points(1), points(2));
}

}  // namespace
}  // namespace gaitsweep::search
