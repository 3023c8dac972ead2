// The shipped ground truths of `gaitsweep bench --suite search`.

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "search/bench/search_bench.hpp"

namespace gaitsweep::search {
namespace {

// The shipped ground truths of `bench --suite search` are their spaces': every point once, its best the
// maximum; the hard and bound spaces' top 10 each over 192 CPG starts or more, known to a standard error of 3
// % or better (the bound space's best lies on the faces: d_step at its top, h at its bottom).
TEST(SearchBench, TheShippedTruthsCoverTheirSpacesAndNameTheirBest) {
  for (const auto& [space, points] :
       {std::pair{"easy", 27u}, std::pair{"hard", 324u}, std::pair{"bound", 243u}}) {
    const nlohmann::json t = shipped_search_truth(space);
    ASSERT_EQ(t["points"].size(), points) << space;
    EXPECT_EQ(t["replicates"], 16);
    EXPECT_EQ(t["space"], search_bench_space(space));
    double best = -1e300;
    std::string best_point;
    std::vector<std::pair<double, double>> by_mean;  // (mean, standard error)
    for (const nlohmann::json& p : t["points"]) {
      by_mean.emplace_back(p["mean"].get<double>(), p["std_error"].get<double>());
      if (p["mean"].get<double>() > best) {
        best = p["mean"].get<double>();
        best_point = p["point"].dump();
      }
    }
    EXPECT_DOUBLE_EQ(t["best"].get<double>(), best);
    EXPECT_EQ(t["best_point"], best_point);
    if (std::string(space) == "easy") continue;
    std::sort(by_mean.rbegin(), by_mean.rend());
    for (std::size_t k = 0; k < 10; ++k) EXPECT_LE(by_mean[k].second, 0.03 * by_mean[k].first) << k;
  }
  const nlohmann::json bound =
      nlohmann::json::parse(shipped_search_truth("bound")["best_point"].get<std::string>());
  EXPECT_EQ(bound["d_step"], 0.04);
  EXPECT_EQ(bound["h"], 0.23);
  EXPECT_EQ(search_bench_strategy_names("bound").front(), "seed-space preset's keys");
  EXPECT_THROW((void)search_bench_space("medium"), std::invalid_argument);
}

}  // namespace
}  // namespace gaitsweep::search
