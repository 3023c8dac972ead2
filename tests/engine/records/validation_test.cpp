// The validation's statistics: Student-t intervals, paired differences, the claim's weighing of falls, the
// verdict (the preset kept unless beaten on paired replicates, eliminated contenders never the answer,
// undecided races saying by how much), and futility.

#include "engine/records/validation.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "gaits/random.hpp"

namespace gaitsweep::engine {
namespace {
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
  const MeanInterval m = mean_interval({1, 2, 3, 4}, 0.95);
  EXPECT_EQ(m.n, 4u);
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.std_error, std::sqrt(5.0 / 3.0) / 2.0, 1e-12);
  // t(3 degrees of freedom, 97.5 %) = 3.182446...
  EXPECT_NEAR(m.low, 2.5 - 3.1824463 * m.std_error, 1e-6);
  EXPECT_NEAR(m.high, 2.5 + 3.1824463 * m.std_error, 1e-6);
  const MeanInterval one = mean_interval({7}, 0.95);
  EXPECT_EQ(one.std_error, 0.0);
  EXPECT_EQ(one.low, 7.0);
}

TEST(ValidationStats, APairedDifferenceUsesTheReplicatesBothHave) {
  const MeanInterval d = paired_difference({5, 6, 7, 100}, {4, 4, 4}, 0.95);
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
  const MeanInterval plain = mean_interval(answer.holdout, 0.95);
  const MeanInterval m = holdout_claim(answer, claim_falls(answer, all), 0.95);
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
  const std::optional<ClaimFalls> f = claim_falls(answer, all);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->ended, 0u);
  EXPECT_EQ(f->runs, 24u);
  EXPECT_DOUBLE_EQ(f->weight, p);
  EXPECT_DOUBLE_EQ(f->fall_mean, 0.0);
  EXPECT_FALSE(claim_falls(answer, {answer}));  // nobody fell: the plain mean, nothing weighed
  // Its own falls count: 6 of 24 ended at 0 give (6 + 1) / 26.
  Contender falling = answer;
  for (int i = 0; i < 6; ++i) {
    falling.holdout[static_cast<std::size_t>(i)] = 0;
    falling.holdout_ended[static_cast<std::size_t>(i)] = true;
  }
  EXPECT_NEAR(holdout_claim(falling, claim_falls(falling, {falling, other}), 0.95).mean,
              (1 - 7.0 / 26) * 216.0, 1e-9);
  // Where no contender's run was ended by a fall, the hold-out's own mean and interval.
  const MeanInterval same = holdout_claim(answer, claim_falls(answer, {answer}), 0.95);
  EXPECT_DOUBLE_EQ(same.mean, plain.mean);
  EXPECT_DOUBLE_EQ(same.std_error, plain.std_error);
}

// Replicate k of every contender shares its CPG start, so a contender 3 above the incumbent on every start
// is better although both spread by +-10: pairing sees it, their separate intervals overlap.
TEST(ValidationVerdict, PairedReplicatesSeparateWhatTheSpreadHides) {
  const std::vector<double> preset = {100, 110, 90, 105, 95, 100, 112, 88};
  Contender inc = contender(incumbent_point(0), true, preset, 0);
  Contender better = contender(3, false, std::vector<double>{}, 0);
  Contender same = contender(5, false, std::vector<double>{}, 0);
  const double wiggle[] = {0.4, -0.3, 0.2, -0.5, 0.1, 0.3, -0.2, 0.0};
  const double shuffle[] = {2, -2, 1, -1, 3, -3, 0.5, -0.4};
  for (std::size_t k = 0; k < preset.size(); ++k) {
    better.objectives.push_back(preset[k] + 3 + wiggle[k]);
    same.objectives.push_back(preset[k] + shuffle[k]);
  }
  const MeanInterval a = mean_interval(better.objectives, 0.95);
  const MeanInterval b = mean_interval(preset, 0.95);
  EXPECT_LT(a.low, b.high);  // unpaired, they overlap
  const ValidationVerdict v = validation_verdict({inc, better, same}, 0.95);
  EXPECT_FALSE(v.preset_stands);
  EXPECT_EQ(v.recommended, 1u);
  ASSERT_TRUE(v.versus_incumbent);
  EXPECT_GT(v.versus_incumbent->low, 0.0);
  EXPECT_NEAR(v.versus_incumbent->mean, 3.0, 0.01);
  EXPECT_NEAR(v.best.mean, a.mean, 1e-12);

  // Without the better one, the other's higher mean (+0.01) is noise: the preset stands and the other is
  // listed as indistinguishable from it.
  const ValidationVerdict w = validation_verdict({inc, same}, 0.95);
  EXPECT_EQ(w.leader, 1u);
  EXPECT_TRUE(w.preset_stands);
  EXPECT_EQ(w.recommended, 0u);
  EXPECT_EQ(w.indistinguishable, std::vector<std::size_t>{1});
  // The round eliminates nobody there; with the better one the leader beats the preset and the other.
  EXPECT_TRUE(beaten_by_leader({inc, same}, 0.95).empty());
  EXPECT_EQ(beaten_by_leader({inc, better, same}, 0.95), (std::vector<std::size_t>{0, 2}));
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
    const ValidationVerdict v = validation_verdict(c, 0.95);
    ASSERT_TRUE(v.incumbent);
    if (v.preset_stands) {
      EXPECT_EQ(v.recommended, 3u);
      continue;
    }
    ++replaced;
    EXPECT_GT(paired_difference(c[v.recommended].objectives, c[3].objectives, 0.95).low, 0.0);
    EXPECT_GT(v.best.mean, mean_interval(c[3].objectives, 0.95).mean);
  }
  EXPECT_GT(replaced, 50);  // both outcomes occur
  EXPECT_LT(replaced, 450);
}

TEST(ValidationVerdict, AnEliminatedContenderIsNeverTheAnswer) {
  // Point 1 was eliminated after 2 replicates (its mean since would be the highest); point 2 raced on.
  Contender out = contender(1, false, std::vector<double>{300, 10}, 0);
  Contender on = contender(2, false, std::vector<double>{150, 140, 160, 150}, 0);
  const ValidationVerdict v = validation_verdict({out, on}, 0.95);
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
  Contender inc = contender(incumbent_point(0), true, preset, 0);
  Contender other = contender(4, false, std::vector<double>{}, 0);
  for (std::size_t k = 0; k < preset.size(); ++k) other.objectives.push_back(preset[k] + 1 + noise[k]);
  const ValidationVerdict v = validation_verdict({inc, other}, 0.95);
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
  EXPECT_FALSE(validation_verdict({inc, far}, 0.95).runner_up);
}

TEST(ValidationVerdict, EqualWithinTheToleranceStopsTheContenderNotThePreset) {
  const std::vector<double> preset = {100, 110, 90, 105, 95, 100, 112, 88};
  const double wiggle[] = {0.02, -0.01, 0.01, -0.02, 0.01, 0.0, 0.01, -0.01};
  Contender inc = contender(incumbent_point(0), true, preset, 0);
  Contender tied = contender(2, false, std::vector<double>{}, 0);
  for (std::size_t k = 0; k < preset.size(); ++k) tied.objectives.push_back(preset[k] + 0.1 + wiggle[k]);
  // Without a tolerance the 0.1 on every start is a difference: the preset is beaten. Within 1 % of the
  // leader's mean the two are equal: the contender (the leader here) stops and the preset stands; choosing
  // the best estimate, the preset stops instead.
  EXPECT_EQ(dropped_by_leader({inc, tied}, ValidationRules{}), std::vector<std::size_t>{0});
  EXPECT_EQ(dropped_by_leader({inc, tied}, {.confidence = 0.95, .tolerance = 0.01}),
            std::vector<std::size_t>{1});
  EXPECT_EQ(dropped_by_leader({inc, tied}, {.confidence = 0.95, .tolerance = 0.01, .best_estimate = true}),
            std::vector<std::size_t>{0});
  const ValidationVerdict kept = validation_verdict({inc, tied}, {.confidence = 0.95, .tolerance = 0.01});
  EXPECT_TRUE(kept.preset_stands);
  const ValidationVerdict best =
      validation_verdict({inc, tied}, {.confidence = 0.95, .tolerance = 0, .best_estimate = true});
  EXPECT_EQ(best.recommended, 1u);
  EXPECT_FALSE(best.preset_stands);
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
  const ValidationRules rules{.confidence = 0.95};
  EXPECT_TRUE(undecidable_within(pair_of(0.1, 16), rules, 128));
  const std::optional<std::size_t> need =
      replicates_to_decide(pair_of(0.1, 16)[0], pair_of(0.1, 16)[1], rules);
  ASSERT_TRUE(need);
  EXPECT_GT(*need, 256u);
  EXPECT_FALSE(undecidable_within(pair_of(2.0, 16), rules, 128));
  EXPECT_FALSE(undecidable_within(pair_of(0.1, 8), rules, 128));
  EXPECT_FALSE(undecidable_within(pair_of(0.1, 16), {.confidence = 0.95, .tolerance = 0.05}, 128));
  // A bigger budget might decide: 0.1 apart at +-3 needs about 4 400, under twice 4 096.
  EXPECT_FALSE(undecidable_within(pair_of(0.1, 16), rules, 4096));
}

}  // namespace
}  // namespace gaitsweep::engine
