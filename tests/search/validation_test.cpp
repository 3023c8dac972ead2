// The validation stage: its statistics (Student-t intervals, paired differences, the verdict), and the stage
// in real searches: exact under threads and interruption, the preset kept unless a candidate beats it on
// paired fresh replicates, the reported score computed from the fresh runs alone, and a merged sharded search
// validated as the unsharded one.

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <map>

#include <gtest/gtest.h>

#include "engine/records/results_log.hpp"
#include "engine/records/validation.hpp"
#include "gaits/random.hpp"
#include "reports/results_csv.hpp"
#include "reports/search_outputs.hpp"
#include "search/candidate.hpp"
#include "search/merge.hpp"
#include "search/record_filter.hpp"
#include "search/sweep.hpp"
#include "test_support.hpp"

namespace gaitsweep::search {
namespace {
namespace fs = std::filesystem;
using engine::Contender;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = testing::scratch_dir("validation") / name;
  fs::remove_all(d);
  return d;
}

const sim::A1Model& model() {
  static const sim::A1Model m = sim::default_a1_model();
  return m;
}

// A contender with its fresh replicates' objectives and no hold-out (no run flagged as ended by a fall).
Contender contender(std::uint64_t point, bool incumbent, std::vector<double> objectives, std::size_t falls) {
  Contender c;
  c.point = point;
  c.incumbent = incumbent;
  c.objectives = std::move(objectives);
  c.falls = falls;
  return c;
}

TEST(ValidationStats, TheMeanIntervalIsStudentT) {
  const engine::MeanInterval m = engine::mean_interval({1, 2, 3, 4}, 0.95);
  EXPECT_EQ(m.n, 4u);
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.std_error, std::sqrt(5.0 / 3.0) / 2.0, 1e-12);
  // t(3 degrees of freedom, 97.5 %) = 3.182446...
  EXPECT_NEAR(m.low, 2.5 - 3.1824463 * m.std_error, 1e-6);
  EXPECT_NEAR(m.high, 2.5 + 3.1824463 * m.std_error, 1e-6);
  const engine::MeanInterval one = engine::mean_interval({7}, 0.95);
  EXPECT_EQ(one.std_error, 0.0);
  EXPECT_EQ(one.low, 7.0);
}

TEST(ValidationStats, APairedDifferenceUsesTheReplicatesBothHave) {
  const engine::MeanInterval d = engine::paired_difference({5, 6, 7, 100}, {4, 4, 4}, 0.95);
  EXPECT_EQ(d.n, 3u);
  EXPECT_DOUBLE_EQ(d.mean, 2.0);
}

// A hold-out of 24 runs that all walked (216 +- 1) while other contenders' runs fell to 0 now and then: 24
// runs cannot rule a few per cent of falls out, so the claim weighs the falls' mean at Laplace's (0 + 1) /
// (24 + 2), and its interval is the rate's as well as the spread's.
TEST(ValidationStats, AClaimWeighsTheFallsItsHoldOutMayNotHaveDrawn) {
  Contender answer{.point = 1,
                   .incumbent = false,
                   .objectives = {216, 217, 215, 216},
                   .falls = 0,
                   .holdout = {},
                   .holdout_falls = 0,
                   .ended = std::vector<bool>(4, false),
                   .holdout_ended = std::vector<bool>(24, false)};
  for (int i = 0; i < 24; ++i) answer.holdout.push_back(i % 2 ? 215 : 217);
  const Contender other{.point = 2,
                        .incumbent = false,
                        .objectives = {210, 0, 212, 0},
                        .falls = 2,
                        .holdout = {},
                        .holdout_falls = 0,
                        .ended = {false, true, false, true},
                        .holdout_ended = {}};
  const std::vector<Contender> all = {answer, other};
  const engine::MeanInterval plain = engine::mean_interval(answer.holdout, 0.95);
  const engine::MeanInterval m = engine::holdout_claim(answer, engine::claim_falls(answer, all), 0.95);
  EXPECT_EQ(m.n, 24u);
  const double p = 1.0 / 26;
  EXPECT_NEAR(m.mean, (1 - p) * 216.0, 1e-9);
  // The delta method: the walks' spread (sd 1.0215 over 24) and the rate's Beta(1, 25) variance p(1-p)/27.
  const double se_walk = plain.std_error;
  EXPECT_NEAR(m.std_error,
              std::sqrt((1 - p) * (1 - p) * se_walk * se_walk + 216.0 * 216.0 * p * (1 - p) / 27), 1e-9);
  EXPECT_GT(m.std_error, 20 * plain.std_error);
  // t(23 degrees of freedom, 97.5 %) = 2.068658...
  EXPECT_NEAR(m.high - m.mean, 2.0686576 * m.std_error, 1e-5);
  // What the claim says of its weighing (summary.json's claim.falls, the report's claims table).
  const std::optional<engine::ClaimFalls> f = engine::claim_falls(answer, all);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->ended, 0u);
  EXPECT_EQ(f->runs, 24u);
  EXPECT_DOUBLE_EQ(f->weight, p);
  EXPECT_DOUBLE_EQ(f->fall_mean, 0.0);
  EXPECT_FALSE(engine::claim_falls(answer, {answer}));  // nobody fell: the plain mean, nothing weighed
  // Its own falls count: 6 of 24 ended at 0 give (6 + 1) / 26.
  Contender falling = answer;
  for (int i = 0; i < 6; ++i) {
    falling.holdout[static_cast<std::size_t>(i)] = 0;
    falling.holdout_ended[static_cast<std::size_t>(i)] = true;
  }
  EXPECT_NEAR(engine::holdout_claim(falling, engine::claim_falls(falling, {falling, other}), 0.95).mean,
              (1 - 7.0 / 26) * 216.0, 1e-9);
  // Where no contender's run was ended by a fall, the hold-out's own mean and interval.
  const engine::MeanInterval same =
      engine::holdout_claim(answer, engine::claim_falls(answer, {answer}), 0.95);
  EXPECT_DOUBLE_EQ(same.mean, plain.mean);
  EXPECT_DOUBLE_EQ(same.std_error, plain.std_error);
}

// Replicate k of every contender shares its CPG start, so a contender 3 above the incumbent on every start
// is better although both spread by +-10: pairing sees it, their separate intervals overlap.
TEST(ValidationVerdict, PairedReplicatesSeparateWhatTheSpreadHides) {
  const std::vector<double> preset = {100, 110, 90, 105, 95, 100, 112, 88};
  Contender inc = contender(engine::incumbent_point(0), true, preset, 0);
  Contender better = contender(3, false, std::vector<double>{}, 0);
  Contender same = contender(5, false, std::vector<double>{}, 0);
  const double wiggle[] = {0.4, -0.3, 0.2, -0.5, 0.1, 0.3, -0.2, 0.0};
  const double shuffle[] = {2, -2, 1, -1, 3, -3, 0.5, -0.4};
  for (std::size_t k = 0; k < preset.size(); ++k) {
    better.objectives.push_back(preset[k] + 3 + wiggle[k]);
    same.objectives.push_back(preset[k] + shuffle[k]);
  }
  const engine::MeanInterval a = engine::mean_interval(better.objectives, 0.95);
  const engine::MeanInterval b = engine::mean_interval(preset, 0.95);
  EXPECT_LT(a.low, b.high);  // unpaired, they overlap
  const engine::ValidationVerdict v = engine::validation_verdict({inc, better, same}, 0.95);
  EXPECT_FALSE(v.preset_stands);
  EXPECT_EQ(v.recommended, 1u);
  ASSERT_TRUE(v.versus_incumbent);
  EXPECT_GT(v.versus_incumbent->low, 0.0);
  EXPECT_NEAR(v.versus_incumbent->mean, 3.0, 0.01);
  EXPECT_NEAR(v.best.mean, a.mean, 1e-12);

  // Without the better one, the other's higher mean (+0.01) is noise: the preset stands and the other is
  // listed as indistinguishable from it.
  const engine::ValidationVerdict w = engine::validation_verdict({inc, same}, 0.95);
  EXPECT_EQ(w.leader, 1u);
  EXPECT_TRUE(w.preset_stands);
  EXPECT_EQ(w.recommended, 0u);
  EXPECT_EQ(w.indistinguishable, std::vector<std::size_t>{1});
  // The round eliminates nobody there; with the better one the leader beats the preset and the other.
  EXPECT_TRUE(engine::beaten_by_leader({inc, same}, 0.95).empty());
  EXPECT_EQ(engine::beaten_by_leader({inc, better, same}, 0.95), (std::vector<std::size_t>{0, 2}));
}

// Whatever the runs: the answer is the incumbent, or a contender whose paired mean over the incumbent's
// replicates is higher (so a search never recommends something worse than the preset on the same starts).
TEST(ValidationVerdict, TheAnswerIsNeverBelowThePresetOnTheSameReplicates) {
  gaits::SplitMix64 rng(7);
  int replaced = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Contender> c;
    const std::size_t n = 2 + static_cast<std::size_t>(rng.uniform(0, 14));
    for (std::size_t i = 0; i < 4; ++i) {
      Contender x = contender(i, i == 3, std::vector<double>{}, 0);
      const double level = rng.uniform(100, 200), spread = rng.uniform(0, 60);
      for (std::size_t k = 0; k < n; ++k) x.objectives.push_back(level + rng.uniform(-spread, spread));
      c.push_back(x);
    }
    const engine::ValidationVerdict v = engine::validation_verdict(c, 0.95);
    ASSERT_TRUE(v.incumbent);
    if (v.preset_stands) {
      EXPECT_EQ(v.recommended, 3u);
      continue;
    }
    ++replaced;
    EXPECT_GT(engine::paired_difference(c[v.recommended].objectives, c[3].objectives, 0.95).low, 0.0);
    EXPECT_GT(v.best.mean, engine::mean_interval(c[3].objectives, 0.95).mean);
  }
  EXPECT_GT(replaced, 50);  // both outcomes occur
  EXPECT_LT(replaced, 450);
}

TEST(ValidationVerdict, AnEliminatedContenderIsNeverTheAnswer) {
  // Point 1 was eliminated after 2 replicates (its mean since would be the highest); point 2 raced on.
  Contender out = contender(1, false, std::vector<double>{300, 10}, 0);
  Contender on = contender(2, false, std::vector<double>{150, 140, 160, 150}, 0);
  const engine::ValidationVerdict v = engine::validation_verdict({out, on}, 0.95);
  EXPECT_EQ(v.leader, 1u);
  EXPECT_EQ(v.recommended, 1u);
  EXPECT_EQ(v.replicates, 4u);
  EXPECT_FALSE(v.incumbent);
  EXPECT_TRUE(v.indistinguishable.empty());
}

// Two contenders 1 apart on paired runs that spread by +-3: after 8 replicates nothing separates them, and
// the verdict says so, with the difference and about how many replicates would.
TEST(ValidationVerdict, UndecidedSaysByHowMuchAndHowManyReplicatesWouldDecide) {
  const std::vector<double> preset = {100, 110, 90, 105, 95, 100, 112, 88};
  const double noise[] = {3, -3, 2, -2, 3, -3, 1, -1};
  Contender inc = contender(engine::incumbent_point(0), true, preset, 0);
  Contender other = contender(4, false, std::vector<double>{}, 0);
  for (std::size_t k = 0; k < preset.size(); ++k) other.objectives.push_back(preset[k] + 1 + noise[k]);
  const engine::ValidationVerdict v = engine::validation_verdict({inc, other}, 0.95);
  EXPECT_TRUE(v.preset_stands);
  ASSERT_TRUE(v.runner_up);
  EXPECT_EQ(*v.runner_up, 1u);
  ASSERT_TRUE(v.versus_runner_up);
  EXPECT_NEAR(v.versus_runner_up->mean, -1.0, 1e-9);
  ASSERT_TRUE(v.replicates_to_decide);
  // (t s / d)^2 with s the paired differences' spread (about 2.5) and t(7) = 2.36: about 35.
  const double sd = v.versus_runner_up->std_error * std::sqrt(8.0);
  EXPECT_NEAR(static_cast<double>(*v.replicates_to_decide), std::ceil(std::pow(2.3646 * sd / 1.0, 2)), 1.0);
  EXPECT_GT(*v.replicates_to_decide, 8u);
  // Decided: nothing indistinguishable, no runner-up.
  Contender far = other;
  for (double& x : far.objectives) x += 20;
  EXPECT_FALSE(engine::validation_verdict({inc, far}, 0.95).runner_up);
}

TEST(ValidationVerdict, EqualWithinTheToleranceStopsTheContenderNotThePreset) {
  const std::vector<double> preset = {100, 110, 90, 105, 95, 100, 112, 88};
  const double wiggle[] = {0.02, -0.01, 0.01, -0.02, 0.01, 0.0, 0.01, -0.01};
  Contender inc = contender(engine::incumbent_point(0), true, preset, 0);
  Contender tied = contender(2, false, std::vector<double>{}, 0);
  for (std::size_t k = 0; k < preset.size(); ++k) tied.objectives.push_back(preset[k] + 0.1 + wiggle[k]);
  // Without a tolerance the 0.1 on every start is a difference: the preset is beaten. Within 1 % of the
  // leader's mean the two are equal: the contender (the leader here) stops and the preset stands; choosing
  // the best estimate, the preset stops instead.
  EXPECT_EQ(engine::dropped_by_leader({inc, tied}, engine::ValidationRules{}), std::vector<std::size_t>{0});
  EXPECT_EQ(engine::dropped_by_leader({inc, tied}, {.confidence = 0.95, .tolerance = 0.01}),
            std::vector<std::size_t>{1});
  EXPECT_EQ(
      engine::dropped_by_leader({inc, tied}, {.confidence = 0.95, .tolerance = 0.01, .best_estimate = true}),
      std::vector<std::size_t>{0});
  const engine::ValidationVerdict kept =
      engine::validation_verdict({inc, tied}, {.confidence = 0.95, .tolerance = 0.01});
  EXPECT_TRUE(kept.preset_stands);
  const engine::ValidationVerdict best =
      engine::validation_verdict({inc, tied}, {.confidence = 0.95, .tolerance = 0, .best_estimate = true});
  EXPECT_EQ(best.recommended, 1u);
  EXPECT_FALSE(best.preset_stands);
}

SearchSpec spec_of(const std::string& text) {
  return parse_search_spec(nlohmann::json::parse(text), "test");
}

// The fresh objectives of one point of gait 0, by replicate, read from the log by hand.
std::vector<double> fresh_objectives(const fs::path& dir, std::uint64_t point) {
  std::vector<std::pair<std::uint64_t, double>> runs;
  (void)engine::for_each_record(dir / "results.jsonl", [&](const engine::RunRecord& r) {
    if (r.gait_index == 0 && r.candidate == point && r.replicate >= engine::kFreshReplicates)
      runs.emplace_back(r.replicate, engine::replicate_objective(r));
  });
  std::sort(runs.begin(), runs.end());
  std::vector<double> out;
  for (const auto& [k, v] : runs) out.push_back(v);
  return out;
}

nlohmann::json outputs(const fs::path& dir, const SearchSpec& spec) {
  return reports::to_json(reports::write_search_outputs(dir, outputs_spec(spec)));
}

// Futility: two contenders 0.1 apart on paired runs that differ by +-3 would need thousands of replicates;
// 2 apart, about ten. Below kFutilityFrom replicates nothing is judged; a tolerance that shows them equal
// soon decides too.
TEST(ValidationFutility, ARaceTwiceTheBudgetCannotDecideIsUndecidable) {
  auto pair_of = [](double gap, std::size_t n) {
    std::vector<Contender> c(2);
    c[1].point = 1;
    for (std::size_t k = 0; k < n; ++k) {
      const double base = 100 + 10 * std::sin(static_cast<double>(k));
      c[0].objectives.push_back(base);
      c[1].objectives.push_back(base - gap + (k % 2 ? 3.0 : -3.0));
    }
    return c;
  };
  const engine::ValidationRules rules{.confidence = 0.95};
  EXPECT_TRUE(engine::undecidable_within(pair_of(0.1, 16), rules, 128));
  const std::optional<std::size_t> need =
      engine::replicates_to_decide(pair_of(0.1, 16)[0], pair_of(0.1, 16)[1], rules);
  ASSERT_TRUE(need);
  EXPECT_GT(*need, 256u);
  EXPECT_FALSE(engine::undecidable_within(pair_of(2.0, 16), rules, 128));
  EXPECT_FALSE(engine::undecidable_within(pair_of(0.1, 8), rules, 128));
  EXPECT_FALSE(engine::undecidable_within(pair_of(0.1, 16), {.confidence = 0.95, .tolerance = 0.05}, 128));
  // A bigger budget might decide: 0.1 apart at +-3 needs about 4 400, under twice 4 096.
  EXPECT_FALSE(engine::undecidable_within(pair_of(0.1, 16), rules, 4096));
}

// In a real search: two points a hair apart race on the same starts (a chaotic tracker). Without futility the
// race doubles to its budget of 64; with it, it stops before (here at 32: on 16 the estimate, about 30, was
// still within the budget), undecided, and says about how many replicates would decide.
TEST(ValidationStage, FutilityStopsARaceTheBudgetCannotDecide) {
  const std::string keys =
      R"({"base": {"duration": 2.0, "controller": "both", "stop_on_fall": true}, "gaits": ["trot"],
    "dimensions": [{"name": "g_c", "values": [0.05, 0.05001]}],
    "validate": {"top": 2, "replicates": 16, "max_replicates": 64, "incumbent": false)";
  auto fresh_runs = [](const fs::path& dir) {
    std::map<std::uint64_t, int> runs;
    (void)engine::for_each_record(dir / "results.jsonl", [&](const engine::RunRecord& r) {
      if (engine::is_validation_run(r)) ++runs[r.candidate];
    });
    return runs;
  };
  SweepOptions o;
  o.out_dir = fresh_dir("futility");
  const SearchSpec spec = spec_of(keys + R"(, "futility": true}})");
  (void)run_sweep(model(), spec, o);
  const std::map<std::uint64_t, int> stopped = fresh_runs(o.out_dir);
  ASSERT_EQ(stopped.size(), 2u);
  const int n_stopped = stopped.begin()->second;
  EXPECT_LT(n_stopped, 64);
  for (const auto& [point, n] : stopped) EXPECT_EQ(n, n_stopped) << point;
  const nlohmann::json v = outputs(o.out_dir, spec)["by_gait"][0]["validation"];
  EXPECT_FALSE(v["decided"].get<bool>()) << v.dump(2);
  ASSERT_TRUE(v["runner_up"].is_object()) << v.dump(2);
  EXPECT_GT(v["runner_up"]["replicates_to_decide"].get<std::uint64_t>(), 128u) << v.dump(2);
  EXPECT_EQ(v["fresh_replicates"], n_stopped);

  SweepOptions full;
  full.out_dir = fresh_dir("no_futility");
  (void)run_sweep(model(), spec_of(keys + "}}"), full);
  for (const auto& [point, n] : fresh_runs(full.out_dir)) EXPECT_EQ(n, 64) << point;
}

TEST(ValidationStage, ThreadsAndInterruptionsDoNotChangeIt) {
  const SearchSpec spec = spec_of(R"({"base": {"duration": 1.0, "stop_on_fall": true}, "gaits": ["trot"],
    "dimensions": [{"name": "g_c", "values": [0.04, 0.05, 0.06]}],
    "validate": {"top": 2, "replicates": 3, "max_replicates": 6}})");
  SweepOptions whole;
  whole.out_dir = fresh_dir("whole");
  whole.threads = 1;
  const SweepOutcome w = run_sweep(model(), spec, whole);
  // The search's 3 runs, then its 2 best points and the incumbent on 3 fresh replicates each, 6 at most.
  std::map<std::uint64_t, int> fresh_runs;
  int searched = 0;
  (void)engine::for_each_record(whole.out_dir / "results.jsonl", [&](const engine::RunRecord& r) {
    if (engine::is_validation_run(r))
      ++fresh_runs[r.candidate];
    else
      ++searched;
  });
  EXPECT_EQ(searched, 3);
  ASSERT_EQ(fresh_runs.size(), 3u);
  EXPECT_EQ(fresh_runs.count(engine::incumbent_point(0)), 1u);
  for (const auto& [point, runs] : fresh_runs) {
    EXPECT_GE(runs, 3) << point;
    EXPECT_LE(runs, 6) << point;
  }
  EXPECT_EQ(w.progress.done, 3u + fresh_runs.begin()->second + std::next(fresh_runs.begin())->second +
                                 fresh_runs.rbegin()->second);
  const std::string reference = testing::slurp(whole.out_dir / "results.jsonl");

  SweepOptions cut;
  cut.out_dir = fresh_dir("cut");
  cut.threads = 2;
  cut.batch_size = 2;
  for (int stops = 0;; ++stops) {
    std::atomic<bool> stop{false};
    cut.stop = &stop;
    // Stopped once this process has run 3 (a batch and a half): at every stage of the search.
    cut.on_progress = [&](const SweepProgress& p) { stop = p.ran >= 3; };
    if (!run_sweep(model(), spec, cut).interrupted) {
      EXPECT_GE(stops, 5);  // stopped in the search and in the validation
      break;
    }
    ASSERT_LT(stops, 100);
  }
  EXPECT_EQ(testing::slurp(cut.out_dir / "results.jsonl"), reference);
}

TEST(ValidationStage, ThePresetStandsWhenNoPointBeatsIt) {
  // Short steps: every point walks slower than the hand-tuned trot (d_step 0.04).
  const SearchSpec spec = spec_of(R"({"base": {"duration": 2.0, "stop_on_fall": true}, "gaits": ["trot"],
    "dimensions": [{"name": "d_step", "values": [0.01, 0.015]}],
    "validate": {"top": 2, "replicates": 4, "max_replicates": 8}})");
  SweepOptions o;
  o.out_dir = fresh_dir("preset_stands");
  (void)run_sweep(model(), spec, o);
  const nlohmann::json v = outputs(o.out_dir, spec)["by_gait"][0]["validation"];
  ASSERT_TRUE(v.is_object()) << v;
  EXPECT_TRUE(v["preset_stands"].get<bool>()) << v.dump(2);
  EXPECT_EQ(v["verdict"], "the preset stands");
  const nlohmann::json& r = v["recommended"];
  EXPECT_TRUE(r["incumbent"].get<bool>());
  EXPECT_EQ(r["label"], "trot/hand (incumbent)");
  // The validated score is the fresh runs' mean, nothing of the search in it.
  const std::vector<double> fresh = fresh_objectives(o.out_dir, engine::incumbent_point(0));
  ASSERT_EQ(fresh.size(), r["runs"].get<std::size_t>());
  EXPECT_GE(fresh.size(), 4u);
  EXPECT_NEAR(r["mean"].get<double>(), engine::mean_interval(fresh, 0.95).mean, 1e-9);
  EXPECT_TRUE(r["search"].is_null());  // the incumbent is not a point of the search
  // The points it beat are out of the race, not listed as indistinguishable.
  EXPECT_TRUE(v["indistinguishable"].empty()) << v.dump(2);
}

TEST(ValidationStage, APointThatBeatsThePresetOnPairedRunsReplacesIt) {
  // The hand-tuned trot with longer steps runs faster in 2 s.
  const SearchSpec spec = spec_of(R"({"base": {"duration": 2.0, "stop_on_fall": true}, "gaits": ["trot"],
    "dimensions": [{"name": "d_step", "values": [0.05, 0.06]}],
    "validate": {"top": 2, "replicates": 4, "max_replicates": 16}})");
  SweepOptions o;
  o.out_dir = fresh_dir("preset_beaten");
  (void)run_sweep(model(), spec, o);
  const nlohmann::json v = outputs(o.out_dir, spec)["by_gait"][0]["validation"];
  ASSERT_TRUE(v.is_object());
  EXPECT_FALSE(v["preset_stands"].get<bool>()) << v.dump(2);
  const nlohmann::json& r = v["recommended"];
  EXPECT_FALSE(r["incumbent"].get<bool>());
  EXPECT_GT(v["difference"]["ci"][0].get<double>(), 0.0) << v.dump(2);
  EXPECT_GT(r["mean"].get<double>(), v["incumbent"]["mean"].get<double>());
  const std::vector<double> fresh = fresh_objectives(o.out_dir, r["candidate"].get<std::uint64_t>());
  EXPECT_NEAR(r["mean"].get<double>(), engine::mean_interval(fresh, 0.95).mean, 1e-9);
  EXPECT_FALSE(r["search"].is_null());
  EXPECT_EQ(r["search"]["runs"], 1);
}

// The incumbent is the incumbent whatever its twin among the search points is called: searching trot/hand
// itself, with d_step 0.04 the preset's own, the preset still runs (under an id of its own), the verdict has
// an incumbent, and its twin, with the very same runs, cannot beat it.
TEST(ValidationStage, APointIdenticalToThePresetDoesNotTakeItsPlace) {
  const SearchSpec spec = spec_of(R"({"base": {"duration": 1.0, "stop_on_fall": true}, "gaits": ["trot/hand"],
    "dimensions": [{"name": "d_step", "values": [0.03, 0.04]}],
    "validate": {"top": 2, "replicates": 3, "max_replicates": 3}})");
  SweepOptions o;
  o.out_dir = fresh_dir("twin");
  (void)run_sweep(model(), spec, o);
  const std::vector<double> preset = fresh_objectives(o.out_dir, engine::incumbent_point(0));
  ASSERT_EQ(preset.size(), 3u);
  const nlohmann::json v = outputs(o.out_dir, spec)["by_gait"][0]["validation"];
  EXPECT_EQ(v["verdict"], "the preset stands") << v.dump(2);
  EXPECT_TRUE(v["recommended"]["incumbent"].get<bool>());
  bool twin = false;
  for (const nlohmann::json& c : v["contenders"])
    if (!c["incumbent"].get<bool>() && c["point"]["d_step"] == 0.04) {
      twin = true;
      EXPECT_EQ(fresh_objectives(o.out_dir, c["candidate"].get<std::uint64_t>()), preset);
    }
  EXPECT_TRUE(twin) << v.dump(2);
}

// A folder written before incumbents had run ids of their own (their lines carry the scenario's run_id)
// resumes as it was: nothing re-run, nothing refused.
TEST(ValidationStage, AnEarlierFoldersIncumbentRunsAreStillItsOwn) {
  const SearchSpec spec = spec_of(R"({"base": {"duration": 1.0, "stop_on_fall": true}, "gaits": ["trot"],
    "dimensions": [{"name": "g_c", "values": [0.04, 0.06]}],
    "validate": {"top": 1, "replicates": 2, "max_replicates": 2}})");
  SweepOptions o;
  o.out_dir = fresh_dir("earlier_ids");
  (void)run_sweep(model(), spec, o);
  const engine::Scenario inc = *incumbent_scenario(spec, 0);
  std::string log;
  int rewritten = 0;
  (void)engine::for_each_record(o.out_dir / "results.jsonl", [&](const engine::RunRecord& r) {
    nlohmann::json line = engine::to_json(r);
    if (r.candidate == engine::incumbent_point(0)) {
      Candidate c;
      c.incumbent = true;
      c.point_id = r.candidate;
      c.replicate = r.replicate;
      c.values = coordinates_of(spec, inc);
      const std::string earlier = run_id(scenario_for(spec, inc, c));
      EXPECT_NE(earlier, r.run_id);
      line["run_id"] = earlier;
      ++rewritten;
    }
    log += line.dump() + "\n";
  });
  ASSERT_EQ(rewritten, 2);
  {
    std::ofstream f(o.out_dir / "results.jsonl", std::ios::trunc);
    f << log;
  }
  const SweepOutcome again = run_sweep(model(), spec, o);
  EXPECT_EQ(again.progress.ran, 0u);
  EXPECT_TRUE(again.rejected.empty()) << again.rejected.front();
  EXPECT_EQ(testing::slurp(o.out_dir / "results.jsonl"), log);
}

TEST(ValidationStage, AMergedShardedSearchValidatesAsTheUnshardedOne) {
  const SearchSpec spec =
      spec_of(R"({"base": {"duration": 1.0, "stop_on_fall": true}, "gaits": ["trot", "walk"],
    "dimensions": [{"name": "g_c", "values": [0.04, 0.06]}, {"name": "h", "values": [0.25, 0.27]}],
    "validate": {"top": 1, "replicates": 2, "max_replicates": 2}})");
  SweepOptions whole;
  whole.out_dir = fresh_dir("unsharded");
  (void)run_sweep(model(), spec, whole);
  std::vector<fs::path> shards;
  for (std::uint64_t i = 0; i < 2; ++i) {
    SweepOptions o;
    o.out_dir = fresh_dir("shard" + std::to_string(i));
    o.shard = Shard{i, 2};
    EXPECT_EQ(run_sweep(model(), spec, o).progress.done, 4u);  // a shard runs the search alone
    shards.push_back(o.out_dir);
  }
  SweepOptions merged;
  merged.out_dir = fresh_dir("merged");
  EXPECT_EQ(merge_searches(shards, merged.out_dir), 8u);
  const SweepOutcome m = run_sweep(model(), spec, merged);
  EXPECT_EQ(m.progress.resumed, 8u);
  EXPECT_EQ(m.progress.ran, 8u);  // 2 gaits x (its best point and its incumbent) x 2 fresh replicates
  EXPECT_EQ(testing::slurp(merged.out_dir / "results.jsonl"),
            testing::slurp(whole.out_dir / "results.jsonl"));
  // The same shards merged again into the merged, validated folder: its validation is kept (it once went,
  // 16 lines becoming 8), and a resume then has nothing to run.
  EXPECT_EQ(merge_searches(shards, merged.out_dir), 8u);
  EXPECT_EQ(testing::slurp(merged.out_dir / "results.jsonl"),
            testing::slurp(whole.out_dir / "results.jsonl"));
  EXPECT_EQ(run_sweep(model(), spec, merged).progress.ran, 0u);
}

}  // namespace
}  // namespace gaitsweep::search
