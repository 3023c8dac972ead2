// The shipped ground truths of `gaitsweep bench --suite search`.

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/records/replicate_stats.hpp"
#include "engine/records/results_log.hpp"
#include "search/bench/search_bench.hpp"
#include "test_support.hpp"

namespace gaitsweep::search {
namespace {

// The shipped ground truths of `bench --suite search` are their spaces': every point once, its best the
// maximum; the hard, bound and interior spaces' top 10 each over 192 CPG starts or more, known to a standard
// error of 3 % or better. The bound space's best lies on the faces (d_step at its top, h at its bottom); the
// interior space's on none: every coordinate of its best is inside its dimension's values.
TEST(SearchBench, TheShippedTruthsCoverTheirSpacesAndNameTheirBest) {
  for (const auto& [space, points] : {std::pair{"easy", 27u}, std::pair{"hard", 324u},
                                      std::pair{"bound", 243u}, std::pair{"interior", 175u}}) {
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
  const nlohmann::json interior =
      nlohmann::json::parse(shipped_search_truth("interior")["best_point"].get<std::string>());
  const nlohmann::json interior_space = search_bench_space("interior");  // kept: the loop reads into it
  for (const nlohmann::json& d : interior_space["dimensions"]) {
    const nlohmann::json& v = d["values"];
    const double x = interior[d["name"].get<std::string>()].get<double>();
    EXPECT_GT(x, v.front().get<double>()) << d["name"];
    EXPECT_LT(x, v.back().get<double>()) << d["name"];
  }
  EXPECT_THROW((void)search_bench_space("medium"), std::invalid_argument);
}

// A peer's pick is scored as ours are: its 16 shipped truth runs pooled with 64 more (base seed 4000), kept
// on disk, so a second call simulates nothing and gives the same; a point outside the space is named.
TEST(SearchBench, APicksTruthPoolsSixtyFourMoreRuns) {
  const nlohmann::json truth = shipped_search_truth("easy");
  const nlohmann::json& p = truth["points"][0];
  ASSERT_FALSE(p.contains("runs"));  // every point of the easy truth has its 16 replicates
  const std::filesystem::path scratch = testing::scratch_dir("pick_truth");
  std::filesystem::remove_all(scratch);
  const sim::A1Model model = sim::default_a1_model();
  const PickTruth t = truth_at_pick(model, "easy", truth, p["point"].dump(), 2, scratch);
  EXPECT_EQ(t.runs, 80u);
  std::vector<double> more;
  for (const auto& f : std::filesystem::directory_iterator(scratch / "easy" / "truth-at-picks"))
    (void)engine::for_each_record(f.path() / "results.jsonl", [&](const engine::RunRecord& r) {
      more.push_back(engine::replicate_objective(r));
    });
  ASSERT_EQ(more.size(), 64u);
  double sum = 16 * p["mean"].get<double>();
  for (double x : more) sum += x;
  EXPECT_NEAR(t.mean, sum / 80, 1e-9);
  const PickTruth again = truth_at_pick(model, "easy", truth, p["point"].dump(), 1, scratch);
  EXPECT_EQ(again.mean, t.mean);
  EXPECT_EQ(again.runs, 80u);
  EXPECT_THROW((void)truth_at_pick(model, "easy", truth, R"({"d_step":0.5,"g_c":0.05,"h":0.26})", 1, scratch),
               std::invalid_argument);
}

}  // namespace
}  // namespace gaitsweep::search
