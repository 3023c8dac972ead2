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
// error of 3 % or better, and no point of 16 runs alone within two standard errors of the best (a challenger
// the truth did not re-run). The bound space's best lies on the faces (d_step at its top, h at its bottom);
// the interior space's on none: every coordinate of its best is inside its dimension's values.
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
    std::size_t short_runs = 0;
    for (const nlohmann::json& p : t["points"])
      if (p.value("runs", 16.0) <= 16) {
        ++short_runs;
        EXPECT_LT(p["mean"].get<double>() + kChallengerStdErrors * p["std_error"].get<double>(), best)
            << space << " " << p["point"].dump();
      }
    EXPECT_GT(short_runs, points / 2) << space;  // the re-runs go where the best may be, not everywhere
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

// A pick is scored on as many runs as the truth's best has: here an easy truth whose best is said to have 40,
// so a 16-run point gets 24 more (base seed 4000), pooled and kept on disk; a second call simulates nothing
// and gives the same; the shipped easy truth, whose best has its 16, extends nothing; a point outside the
// space is named. A peer's pick (Optuna's) is scored so, as ours are.
TEST(SearchBench, APickIsScoredOnAsManyRunsAsTheTruthsBest) {
  nlohmann::json truth = shipped_search_truth("easy");
  const nlohmann::json p = truth["points"][0];
  ASSERT_FALSE(p.contains("runs"));  // every point of the easy truth has its 16 replicates
  ASSERT_NE(p["point"].dump(), nlohmann::json::parse(truth["best_point"].get<std::string>()).dump());
  for (nlohmann::json& q : truth["points"])
    if (q["point"].dump() == nlohmann::json::parse(truth["best_point"].get<std::string>()).dump())
      q["runs"] = 40;
  const std::filesystem::path scratch = testing::scratch_dir("pick_truth");
  std::filesystem::remove_all(scratch);
  const sim::A1Model model = sim::default_a1_model();
  const PickTruth t = truth_at_pick(model, "easy", truth, p["point"].dump(), 2, scratch);
  EXPECT_EQ(t.runs, 40u);
  std::vector<double> more;
  for (const auto& f : std::filesystem::directory_iterator(scratch / "easy" / "truth-at-picks"))
    (void)engine::for_each_record(f.path() / "results.jsonl", [&](const engine::RunRecord& r) {
      more.push_back(engine::replicate_objective(r));
    });
  ASSERT_EQ(more.size(), 24u);
  double sum = 16 * p["mean"].get<double>();
  for (double x : more) sum += x;
  EXPECT_NEAR(t.mean, sum / 40, 1e-9);
  EXPECT_NE(t.mean, p["mean"].get<double>());
  const PickTruth again = truth_at_pick(model, "easy", truth, p["point"].dump(), 1, scratch);
  EXPECT_EQ(again.mean, t.mean);
  EXPECT_EQ(again.runs, 40u);
  const PickTruth shipped = truth_at_pick(model, "easy", shipped_search_truth("easy"), p["point"].dump(), 1,
                                          testing::scratch_dir("pick_truth_shipped"));
  EXPECT_EQ(shipped.runs, 16u);
  EXPECT_DOUBLE_EQ(shipped.mean, p["mean"].get<double>());
  EXPECT_THROW((void)truth_at_pick(model, "easy", truth, R"({"d_step":0.5,"g_c":0.05,"h":0.26})", 1, scratch),
               std::invalid_argument);
}

// A truth re-runs where the best may be, round by round: first the top by mean; then every point whose mean
// lies within two standard errors of the best re-run one (a 16-run point at 150 +- 30 can be a 220 point)
// gets its challenge runs, and one still within them a batch as the top had; then the top's noisy ones; then
// nothing.
TEST(SearchBench, ATruthReRunsTheTopThenTheChallengersThenTheNoisy) {
  const TruthTop top{.top = 2, .replicates = 176, .std_error = 0.03, .challenge = 48};
  std::vector<TruthStanding> ranked = {
      {"a", 230, 20}, {"b", 225, 10}, {"c", 200, 5}, {"d", 150, 30}, {"e", 140, 10}};
  TruthExtensions next = truth_extensions(ranked, top);
  EXPECT_EQ(next.first, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(next.challenge.empty() && next.more.empty());
  // a and b re-run: a fell to 210 +- 8, b holds 222 +- 5. c (200 + 2 x 5 < 222) does not challenge, nor d
  // (150 + 2 x 30 = 210 < 222): the noisy one of the top gets more, a (8 > 3 % of 210; b's 5 is below 3 %).
  ranked = {{"b", 222, 5, true}, {"a", 210, 8, true}, {"c", 200, 5}, {"d", 150, 30}, {"e", 140, 10}};
  next = truth_extensions(ranked, top);
  EXPECT_TRUE(next.first.empty() && next.challenge.empty());
  EXPECT_EQ(next.more, (std::vector<std::string>{"a"}));
  // d at 150 +- 40 (230 >= 222) challenges: its challenge runs first, the top's noise waits (the best it is
  // measured against may change).
  ranked[3].std_error = 40;
  next = truth_extensions(ranked, top);
  EXPECT_EQ(next.challenge, (std::vector<std::string>{"d"}));
  EXPECT_TRUE(next.first.empty() && next.more.empty());
  // After them: at 205 +- 10 it still challenges (225 >= 222) and gets a batch; at 195 +- 10 it is done.
  ranked[3] = {"d", 205, 10, false, true};
  next = truth_extensions(ranked, top);
  EXPECT_EQ(next.first, (std::vector<std::string>{"d"}));
  EXPECT_TRUE(next.challenge.empty() && next.more.empty());
  ranked[3] = {"d", 195, 10, false, true};
  EXPECT_EQ(truth_extensions(ranked, top).more, (std::vector<std::string>{"a"}));
  ranked = {{"b", 222, 5, true}, {"a", 212, 6, true}, {"c", 200, 5}, {"d", 180, 10, true}};
  next = truth_extensions(ranked, top);
  EXPECT_TRUE(next.first.empty() && next.challenge.empty() && next.more.empty());
  // Without a top (the easy space's truth) nothing is re-run: no best to challenge.
  const std::vector<TruthStanding> grid = {{"a", 230, 20}, {"b", 225, 10}};
  next = truth_extensions(grid, TruthTop{.top = 0, .replicates = 176, .std_error = 0.03});
  EXPECT_TRUE(next.first.empty() && next.challenge.empty() && next.more.empty());
}

}  // namespace
}  // namespace gaitsweep::search
