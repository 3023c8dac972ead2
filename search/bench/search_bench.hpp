#pragma once
// `gaitsweep bench --suite search`: how well each search strategy finds the best point of a space whose
// ground truth is known, on four spaces.
//  - easy: pace with both trackers (joint + Cartesian PD, the seed grid's controller), 5 s runs, a 3 x 3 x 3
//    sub-grid of the seed's ranges of g_c, h and d_step; its truth (every point over 16 independent CPG
//    starts, standard error below 1 % of the score) ships in search/bench/pace_both_truth.json. Even the
//    one-run grid finds its best: it cannot tell a good strategy from a lucky one.
//  - hard: trot with both trackers, 10 s runs, 324 points of the seed's ranges of g_c, h, d_step, w and
//    alpha; a point's runs spread by tens of objective units, many points lie near the best. Its truth
//    (16 CPG starts per point, then 176 more for the top 10 by pooled mean and for every point within two
//    standard errors of the best) ships in
//    search/bench/trot_both_hard_truth.json.
//  - bound: bound with both trackers, 10 s runs, 243 points of the same five ranges; its best lies on faces
//    (search/bench/bound_both_truth.json).
//  - interior: bound with both trackers, 10 s runs, 175 points of g_c, h and d_step past the seed's ranges to
//    the leg's reach; its best lies inside every range (search/bench/bound_both_interior_truth.json).
// `--regenerate-truth FILE [--space NAME]` recomputes a truth. Every strategy runs under several seeds; per
// strategy, as the search ends and (for a validated one) after its validation stage: simulated seconds (as %
// of the 16-replicate grid's), the true score of the candidate it reports and its regret against the true
// best, the score it claims against the true one, and whether two seeds' picks are both near the top.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/a1_model.hpp"

namespace gaitsweep::search {

/// The benchmark spaces' names: "easy", "hard", "bound", "interior".
[[nodiscard]] std::vector<std::string> search_bench_space_names();
/// A benchmark space as a search specification (without a strategy). Throws ConfigError for an unknown name.
[[nodiscard]] nlohmann::json search_bench_space(const std::string& name = "easy");

/// What a truth's best points get beyond the grid's replicates.
struct TruthTop {
  std::size_t top = 0;           ///< the best points by pooled mean that get more runs
  std::uint64_t replicates = 0;  ///< runs per batch
  double std_error = 0.0;        ///< the top's batches go on while above this share of the mean
  std::uint64_t challenge = 48;  ///< a challenger's first runs, before it may get a batch
};

/// A point of a truth in the making: its pooled mean, standard error, and what it had beyond the grid.
struct TruthStanding {
  std::string key;
  double mean = 0, std_error = 0;
  bool extended = false;    ///< it had a batch of TruthTop::replicates
  bool challenged = false;  ///< it had its TruthTop::challenge runs
};
/// The points a truth re-runs next: `first` get their first batch (base seed 2000), `challenge` their
/// challenge runs (base seed 2500), `more` one more batch each.
struct TruthExtensions {
  std::vector<std::string> first, challenge, more;
};
/// A point outside the top is a challenger while its mean plus this many standard errors reaches the best
/// extended point's mean.
inline constexpr double kChallengerStdErrors = 2.0;
/// The next round of a truth, `ranked` best first by pooled mean: the `top` best without a batch; when they
/// all have one, every challenger of the grid's runs alone gets its challenge runs; one that still
/// challenges after them gets a batch as the top did; when no challenger is left, those of the top whose
/// standard error is above `top.std_error` of their mean get one more; nothing when the truth is done.
[[nodiscard]] TruthExtensions truth_extensions(const std::vector<TruthStanding>& ranked, const TruthTop& top);

/// The truth: every point of the space over `replicates` CPG starts (base seed 1000, apart from every
/// strategy's), then the `top` best by mean over `top_replicates` more (base seed 2000), pooled, until the
/// top stays the top; then every challenger (a point whose mean lies within two standard errors of the best
/// so extended) 48 runs (base seed 2500), and one that still challenges after them the top's batch; then
/// those of the top whose standard error exceeds `top_std_error` of their mean (0: none) over
/// `top_replicates` more at a time (base seeds 3000, 3001, ...): truth_extensions. Resumable: each batch is a
/// search folder under `scratch`.
/// {"replicates", "top", "top_replicates", "top_std_error", "points": [{"point", "runs", "mean",
/// "std_error", "fall_rate"}], "best", "best_point", "wall_seconds", "command"}.
[[nodiscard]] nlohmann::json compute_search_truth(const sim::A1Model& model, const std::string& space,
                                                  std::uint64_t replicates, std::size_t top,
                                                  std::uint64_t top_replicates, double top_std_error,
                                                  int threads, const std::filesystem::path& scratch);

/// What a truth file says in one line: its points, its best and where, and how long it took to compute.
struct TruthSummary {
  std::size_t points = 0;
  double best = 0, wall_seconds = 0;
  std::string best_point;  ///< the point's JSON text
};
[[nodiscard]] TruthSummary summarise_truth(const nlohmann::json& truth);

/// The shipped truth of a space (search/bench/*_truth.json).
[[nodiscard]] nlohmann::json shipped_search_truth(const std::string& space = "easy");

struct StrategyRun {
  std::string strategy;
  std::uint64_t seed = 0;
  double simulated_seconds = 0;  ///< sum of every run's simulated time (settling excluded)
  std::size_t runs = 0;
  std::string pick;           ///< the point it reports (as JSON text)
  double true_score = 0;      ///< the truth's mean at the point the strategy reports
  std::size_t true_runs = 0;  ///< the runs behind it (the shipped truth's, pooled to the truth's best's)
  double regret = 0;          ///< (true best - true_score) / true best
  double claimed = 0;         ///< the score it reports for its pick (search-time score, or validated mean)
  double claimed_se = 0;      ///< the standard error of that claim (0 for one run)
  std::vector<std::string> top5;                       ///< the strategy's own top 5 points (as JSON text)
  std::vector<std::pair<double, double>> convergence;  ///< (simulated seconds, true score of its pick)
};

struct StrategySummary {
  std::string strategy;
  double cost_pct = 0;        ///< median simulated seconds, % of the replicated grid's (16 replicates)
  double median_regret = 0;   ///< over seeds
  double true_score = 0;      ///< median over seeds
  int top5_overlap = 0;       ///< points shared by the top 5 of the first two seeds
  double claim_ratio = 0;     ///< median over seeds of claimed / true score of the pick
  int claims_within_2se = 0;  ///< seeds whose claim lies within 2 standard errors (claim's and truth's)
  int seeds = 0;
  bool two_seeds_near_top = false;  ///< the first two seeds' picks both within 10 % of the true best
};

struct SearchBenchResult {
  double true_best = 0;
  std::string true_best_point;
  std::string space;
  std::string description;             ///< the space's, as search_bench_space gives it
  std::size_t points = 0;              ///< of the space (its truth's)
  double replicated_grid_seconds = 0;  ///< points x 16 replicates x the duration
  std::vector<StrategyRun> runs;
  std::vector<StrategySummary> summaries;
};

/// A strategy of the user's own: spec keys added to the space's spec (sampler, trials, starts, replicates,
/// race, halving, cmaes, refine, validate, score, ...), as a search spec would hold them.
struct BenchStrategy {
  std::string name;
  nlohmann::json keys;
};

/// Which strategies a bench runs: the built-in ones whose name contains `strategies` (empty: all; with
/// `own` strategies, only those `strategies` names), then `own`.
struct BenchSelection {
  std::string strategies;
  std::vector<BenchStrategy> own;
};

/// Checks a strategy of the user's own against a space before anything runs: its keys must be a JSON object
/// that leaves the space's own keys (gaits, dimensions, base, description) alone and makes a valid search
/// spec with it. Throws ConfigError naming the key or the spec's error.
void check_bench_strategy(const std::string& space, const BenchStrategy& s);

/// The names of the strategies benchmarked on a space.
[[nodiscard]] std::vector<std::string> search_bench_strategy_names(const std::string& space);

/// A pick's truth as the bench scores every strategy's pick: the shipped truth's runs of `point` (a JSON
/// object of the space's coordinates), pooled with more (base seed 4000, kept under
/// scratch/SPACE/truth-at-picks/) up to as many runs as the truth's best has. For the peers' picks
/// (Optuna's), so that they are scored as ours are.
struct PickTruth {
  double mean = 0, std_error = 0;
  std::uint64_t runs = 0;
};
[[nodiscard]] PickTruth truth_at_pick(const sim::A1Model& model, const std::string& space,
                                      const nlohmann::json& truth, const std::string& point, int threads,
                                      const std::filesystem::path& scratch);

/// Runs every strategy of the space under `seeds` seeds (folders under `scratch`) on `threads` threads. A
/// validated strategy gives two rows: "X" as its search ends (today's answer) and "X, validated". A pick
/// whose truth has fewer runs than the truth's best first gets the rest (kept under scratch), so that no
/// strategy is scored by a 16-run mean where the best has 192; the true best is then the best of the points
/// known to that many runs or more than 16.
[[nodiscard]] SearchBenchResult run_search_bench(const sim::A1Model& model, const std::string& space,
                                                 const nlohmann::json& truth, int seeds, int threads,
                                                 const std::filesystem::path& scratch,
                                                 const BenchSelection& selection = {});

[[nodiscard]] nlohmann::json to_json(const SearchBenchResult& r);

}  // namespace gaitsweep::search
