#pragma once
// A search's validation stage as its log records it (search/validation_sampler.hpp runs it): each gait's top
// candidates and its incumbent (the hand-tuned preset) re-run on fresh replicates, replicate k of every
// contender with the same CPG start and world draws (paired), and the answer chosen and scored on those runs
// alone. Here: the statistics the stage decides by, for the sampler (whom a round eliminates) and the reports
// (the verdict), so both decide the same way.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/run_record.hpp"

namespace gaitsweep::engine {

/// First replicate index of the fresh starts: a search's own runs use 0, 1, ...; the validation stage and
/// `report --baseline` start here, so no CPG start of theirs was seen while searching.
inline constexpr std::uint64_t kFreshReplicates = 1'000'000;
/// First replicate index of the hold-out: fresh starts that the validation's choice never sees, on which the
/// answer's claimed value is measured (validate.holdout).
inline constexpr std::uint64_t kHoldoutReplicates = kFreshReplicates + 500'000;
/// The point id of gait g's incumbent in the log (search points never reach it).
[[nodiscard]] constexpr std::uint64_t incumbent_point(std::size_t g) {
  return (1ull << 62) + g;
}
[[nodiscard]] inline bool is_validation_run(const RunRecord& r) {
  return r.replicate >= kFreshReplicates;
}

/// A mean with its standard error and two-sided Student-t interval [low, high] at a confidence.
struct MeanInterval {
  std::size_t n = 0;
  double mean = 0, std_error = 0, low = 0, high = 0;
};
/// The mean of `x` and its interval (n < 2: the interval is the mean itself, std_error 0).
[[nodiscard]] MeanInterval mean_interval(const std::vector<double>& x, double confidence);
/// The paired mean difference a[k] - b[k] over the replicates both have (the first min(|a|, |b|)).
[[nodiscard]] MeanInterval paired_difference(const std::vector<double>& a, const std::vector<double>& b,
                                             double confidence);

/// One contender of a gait's validation: its objectives on fresh replicates k = 0, 1, ... (eq. 16-18; a
/// failed run counts 0).
struct Contender {
  std::uint64_t point = 0;
  bool incumbent = false;
  std::vector<double> objectives;
  std::size_t falls = 0;
  /// The hold-out replicates k = 0, 1, ... (kHoldoutReplicates + k), run once the choice is made.
  std::vector<double> holdout;
  std::size_t holdout_falls = 0;
  /// Per run of `objectives` and of `holdout`: whether a fall ended it (replicate_ended_by_fall).
  std::vector<bool> ended, holdout_ended;
};

/// How a claim weighs the falls: `ended` of the hold-out's `runs` were ended by a fall
/// (replicate_ended_by_fall), a fall weighs (ended + 1) / (runs + 2), Laplace's rule of succession, and the
/// falls' mean and its standard error are those of every contender's fresh runs that a fall ended.
struct ClaimFalls {
  std::size_t ended = 0, runs = 0;
  double weight = 0, fall_mean = 0, fall_std_error = 0;
};
/// For contender `a` among `all`: empty without a hold-out, or where no contender's run was ended by a fall.
[[nodiscard]] std::optional<ClaimFalls> claim_falls(const Contender& a, const std::vector<Contender>& all);

/// The claimed value of contender `a`, from its hold-out alone (its race runs chose it): the mean of the runs
/// no fall ended and the mean of those a fall ended (`falls`, from claim_falls: pooled over every contender's
/// fresh runs), weighted by the hold-out's fall rate by Laplace's rule of succession,
/// (k + 1) / (n + 2), so that 24 runs without a fall do not claim a point that never falls; its standard
/// error by the delta method, the rate's from its Beta(k + 1, n - k + 1) posterior; a Student-t interval on n
/// - 1 degrees of freedom. Without `falls` (no contender's run was ended by one), the hold-out's plain
/// mean_interval.
[[nodiscard]] MeanInterval holdout_claim(const Contender& a, const std::optional<ClaimFalls>& falls,
                                         double confidence);

/// How the stage decides: the confidence of its paired tests; the tolerance within which two contenders count
/// as equal (a fraction of the leader's mean; 0: never); whether the answer is the best estimate rather than
/// the incumbent unless beaten.
struct ValidationRules {
  double confidence = 0.95;
  double tolerance = 0;
  bool best_estimate = false;
};

/// The contender the race follows: the highest mean among those with the most replicates (still racing);
/// ties go to the incumbent, then to the lower point. Requires a non-empty list.
[[nodiscard]] std::size_t validation_leader(const std::vector<Contender>& c);
/// The contenders still racing that the leader beats on their paired replicates at `confidence` (the lower
/// end of the difference's interval above 0): a round eliminates them.
[[nodiscard]] std::vector<std::size_t> beaten_by_leader(const std::vector<Contender>& c, double confidence);

/// Whether a and b are equal within rules.tolerance: their paired difference's interval lies within
/// +-tolerance x the larger |mean| (never with tolerance 0 or fewer than 2 replicates).
[[nodiscard]] bool equal_within(const Contender& a, const Contender& b, const ValidationRules& rules);
/// Whether a beats b on their paired replicates at rules.confidence, and not merely within the tolerance.
[[nodiscard]] bool beats(const Contender& a, const Contender& b, const ValidationRules& rules);
/// The contenders still racing that a round stops: those the leader beats (as above), and those equal to the
/// leader within the tolerance: the lower of the two, except that the incumbent stays and a contender tied
/// with it stops (unless rules.best_estimate).
[[nodiscard]] std::vector<std::size_t> dropped_by_leader(const std::vector<Contender>& c,
                                                         const ValidationRules& rules);

/// About how many paired replicates in all would decide a against b at rules.confidence, at their present
/// difference d and spread s: the interval excludes 0 once t s / sqrt(n) < |d|; with a tolerance, it also
/// lies within the band (tolerance x the larger |mean|) once t s / sqrt(n) < band - |d|. The smaller of the
/// two; empty when neither can happen (d = 0 and no band, or fewer than 2 replicates).
[[nodiscard]] std::optional<std::size_t> replicates_to_decide(const Contender& a, const Contender& b,
                                                              const ValidationRules& rules);
/// Whether the contenders still racing are beyond `budget` replicates (futility): with at least
/// kFutilityFrom replicates each, the leader and every other one would need more than twice the budget to be
/// decided (replicates_to_decide). The factor 2 leaves room for an estimate made on few replicates.
[[nodiscard]] bool undecidable_within(const std::vector<Contender>& racing, const ValidationRules& rules,
                                      std::size_t budget);
/// The fewest replicates on which undecidable_within judges.
inline constexpr std::size_t kFutilityFrom = 16;

/// What the stage concludes for a gait.
struct ValidationVerdict {
  std::size_t replicates = 0;   ///< fresh replicates of the contenders still racing at the end
  std::size_t recommended = 0;  ///< into the contenders
  std::size_t leader = 0;       ///< the highest fresh mean among those still racing
  std::optional<std::size_t> incumbent;
  /// Nothing beat the incumbent on paired replicates: the recommendation is the preset.
  bool preset_stands = false;
  MeanInterval best;                             ///< the recommended contender's fresh replicates
  std::optional<MeanInterval> versus_incumbent;  ///< recommended - incumbent, paired (when not the same)
  /// Contenders still racing whose paired difference to the recommended one includes 0.
  std::vector<std::size_t> indistinguishable;
  /// When some are: the closest of them (the highest mean), the paired difference to it, and about how many
  /// replicates in all would separate the two at the stage's confidence (empty when the difference is 0).
  std::optional<std::size_t> runner_up;
  std::optional<MeanInterval> versus_runner_up;
  std::optional<std::size_t> replicates_to_decide;
  /// The claimed value: the recommended contender's hold-out replicates (empty without a hold-out) as
  /// holdout_claim weighs them, and its paired difference to the incumbent on the hold-out.
  std::optional<MeanInterval> holdout;
  std::optional<MeanInterval> holdout_versus_incumbent;
  /// How the claim weighed the falls (claim_falls; empty where it is the plain hold-out mean).
  std::optional<ClaimFalls> holdout_falls;
};
/// The recommendation: among the contenders still racing that beat the incumbent (paired, at `confidence`),
/// the highest mean; when none does (and the incumbent was not eliminated), the incumbent. Without an
/// incumbent, the leader. With rules.best_estimate, the leader. Requires a non-empty list.
[[nodiscard]] ValidationVerdict validation_verdict(const std::vector<Contender>& c,
                                                   const ValidationRules& rules);
[[nodiscard]] inline ValidationVerdict validation_verdict(const std::vector<Contender>& c,
                                                          double confidence) {
  return validation_verdict(c, ValidationRules{.confidence = confidence});
}

/// Per gait, the contenders of the validation runs among `records` (points in increasing order; the incumbent
/// recognised by its point id).
[[nodiscard]] std::vector<std::vector<Contender>> validation_contenders(const std::vector<RunRecord>& records,
                                                                        std::size_t gaits);

}  // namespace gaitsweep::engine
