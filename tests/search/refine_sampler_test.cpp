// The refinement stage (search/refine_sampler.hpp), the screens it follows (per-point starts, the Latin
// hypercube) and the shrunk means it ranks by; on a synthetic objective whose best lies past a bound, so the
// stage must end on the face, and the summary must say the range cut the optimum off.

#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "engine/records/results_log.hpp"
#include "engine/records/validation.hpp"
#include "reports/search_outputs.hpp"
#include "reports/validation_summary.hpp"
#include "search/candidate.hpp"
#include "search/lhs_sampler.hpp"
#include "search/record_filter.hpp"
#include "search/refine_sampler.hpp"
#include "search/shrinkage.hpp"
#include "search/sweep.hpp"
#include "test_support.hpp"

namespace gaitsweep::search {
namespace {
namespace fs = std::filesystem;

SearchSpec spec_of(const nlohmann::json& j) {
  return parse_search_spec(j, "test");
}

// A slope that rises with g_c past the range's top (0.05) and a bowl in h at 0.255, plus noise from the
// CPG start (the scenario's replicate): the best of the box is g_c = 0.05 exactly, h near 0.255.
class SlopeExecutor final : public engine::Executor {
 public:
  std::vector<std::optional<engine::RunResult>> run(const std::vector<engine::Scenario>& batch,
                                                    const std::atomic<bool>*) override {
    std::vector<std::optional<engine::RunResult>> out;
    for (const engine::Scenario& s : batch) {
      engine::RunResult r;
      const double noise = 3 * std::sin(12.9898 * static_cast<double>(s.replicate % 100003));
      r.objective = 100 + 4000 * s.params.foot.g_c - 2e5 * std::pow(s.params.foot.h - 0.255, 2) + noise;
      r.v_base = 0.5;
      r.steps = 50;
      out.emplace_back(r);
      replicates.insert(s.replicate);
    }
    return out;
  }
  [[nodiscard]] int workers() const override { return 1; }
  std::set<std::uint64_t> replicates;
};

nlohmann::json slope_spec() {
  return {{"base", {{"duration", 0.05}}},
          {"gaits", {"trot"}},
          {"dimensions",
           {{{"name", "g_c"}, {"min", 0.03}, {"max", 0.05}}, {{"name", "h"}, {"min", 0.24}, {"max", 0.28}}}},
          {"sampler", "lhs"},
          {"trials", 12},
          {"seed", 3},
          {"starts", "per_point"},
          {"refine", {{"keep", {6, 3, 2}}, {"replicates", {3, 6, 12}}, {"poll", 2}, {"step", 0.25}}},
          {"validate",
           {{"top", 2}, {"replicates", 4}, {"max_replicates", 8}, {"holdout", 6}, {"incumbent", false}}}};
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
  EXPECT_NE(error_of({{"starts", "each"}}).find("shared, per_point"), std::string::npos);
  EXPECT_NE(error_of({{"validate", {{"holdout", -1}}}}).find("validate.holdout"), std::string::npos);
  EXPECT_NE(error_of({{"validate", {{"choose", "best"}}}}).find("elitist, best_estimate"), std::string::npos);
  EXPECT_NE(error_of({{"halving", {{"durations", {0.02, 0.05}}}}}).find("refine"), std::string::npos);
  // The resolved spec writes what it read, and an earlier spec's search.json keeps its form.
  const SearchSpec s = spec_of(slope_spec());
  EXPECT_EQ(to_json(s)["refine"]["keep"], nlohmann::json({6, 3, 2}));
  EXPECT_EQ(to_json(s)["validate"]["holdout"], 6);
  nlohmann::json old = slope_spec();
  old.erase("refine");
  old.erase("starts");
  old["validate"] = {{"top", 2}};
  EXPECT_FALSE(to_json(spec_of(old)).contains("starts"));
  EXPECT_FALSE(to_json(spec_of(old))["validate"].contains("holdout"));
}

}  // namespace
}  // namespace gaitsweep::search
