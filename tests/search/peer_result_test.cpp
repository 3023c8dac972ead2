// The peer optimiser's rows, read from the file python/gaitsweep/optuna_bench.py writes: every field typed
// and checked, a missing or mistyped one named with where it is, and written back in the same layout.

#include "search/bench/peer_result.hpp"

#include <gtest/gtest.h>

namespace gaitsweep::search {
namespace {

const char* kPeer = R"({"trials": 4,
  "strategies": [{"strategy": "optuna TPE", "cost_pct_of_replicated_grid": 5.5, "median_regret": 0.18,
                  "median_true_score": 182.3, "top5_overlap_of_two_seeds": 2}],
  "runs": [{"strategy": "optuna TPE", "seed": 1, "simulated_seconds": 40.0, "runs": 4, "true_score": 150.0,
            "regret": 0.25, "top5": ["{\"g_c\":0.05}", "{\"g_c\":0.04}"],
            "convergence": [[10.0, 120.0], [20.0, 150.0]]}]})";

TEST(PeerResult, TheFileIsReadIntoTypedRowsAndWrittenBackAlike) {
  const nlohmann::json j = nlohmann::json::parse(kPeer);
  const PeerResult r = peer_result_from_json(j, "optuna.json");
  EXPECT_EQ(r.trials, 4u);
  ASSERT_EQ(r.strategies.size(), 1u);
  EXPECT_EQ(r.strategies[0].strategy, "optuna TPE");
  EXPECT_DOUBLE_EQ(r.strategies[0].cost_pct, 5.5);
  EXPECT_EQ(r.strategies[0].top5_overlap, 2u);
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0].seed, 1u);
  EXPECT_EQ(r.runs[0].top5.front(), "{\"g_c\":0.05}");
  ASSERT_EQ(r.runs[0].convergence.size(), 2u);
  EXPECT_DOUBLE_EQ(r.runs[0].convergence[1].second, 150.0);
  EXPECT_FALSE(r.runs[0].pick_truth_runs.has_value());
  EXPECT_EQ(to_json(r), j);  // nothing lost, nothing added before the picks are scored
}

TEST(PeerResult, AMissingOrMistypedFieldIsNamedWithItsPlace) {
  nlohmann::json j = nlohmann::json::parse(kPeer);
  j["runs"][0].erase("regret");
  try {
    (void)peer_result_from_json(j, "optuna.json");
    FAIL() << "a run without its regret was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "optuna.json: runs[0]: regret is missing");
  }
  j = nlohmann::json::parse(kPeer);
  j["strategies"][0]["median_regret"] = "low";
  try {
    (void)peer_result_from_json(j, "optuna.json");
    FAIL() << "a text regret was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "optuna.json: strategies[0]: median_regret = \"low\" is not a number");
  }
  j = nlohmann::json::parse(kPeer);
  j["runs"][0]["convergence"][0] = {1.0};
  EXPECT_THROW((void)peer_result_from_json(j, "optuna.json"), std::invalid_argument);
  EXPECT_THROW((void)peer_result_from_json(nlohmann::json::array(), "optuna.json"), std::invalid_argument);
}

}  // namespace
}  // namespace gaitsweep::search
