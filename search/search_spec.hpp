#pragma once
// A search specification: a base scenario, the gaits to run it for, the dimensions to vary and how to sample
// them.
//
//   {"base": {"controller": "both", "duration": 10}, "gaits": ["trot", "pace"],
//    "dimensions": [{"name": "g_c", "min": 0.04, "max": 0.06, "step": 0.01}, {"name": "w", "values":
//    [0.8, 1.0]}], "sampler": "grid" | "random" | "cmaes", "trials": 100, "seed": 0,
//    "replicates": 4, "score": "mean" | "median" | "cvar" | "min",
//    "vary": {"terrain": true, "friction": [0.8, 1.2], "payload": [0, 3]},
//    "race": {"min_replicates": 2, "max_replicates": 16, "eta": 2},
//    "halving": {"durations": [2.5, 5, 10], "eta": 3, "replicates": [2, 4, 8]},
//    "cmaes": {"generations": 20, "popsize": 8, "sigma0": 0.3, "restarts": 1},
//    "starts": "shared" | "per_point",
//    "refine": {"keep": [20, 6, 2], "replicates": [4, 12, 32], "poll": 2, "step": 0.25},
//    "validate": {"top": 4, "replicates": 8, "max_replicates": 32, "confidence": 0.95, "incumbent": "hand",
//                 "tolerance": 0.02, "holdout": 16, "choose": "elitist" | "best_estimate"}}
//
// Every key is declared once, with its help text, in search_spec.cpp (spec_fields()).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/replicate_stats.hpp"
#include "engine/scenario.hpp"
#include "search/dimension.hpp"

namespace gaitsweep::search {

enum class SamplerKind { grid, random, cmaes, lhs, nsga2 };
/// The samplers' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 5> enum_names(SamplerKind) {
  return {"grid", "random", "cmaes", "lhs", "nsga2"};
}

/// Where a search run's CPG start comes from. shared: replicate k of every point starts alike (start k of
/// the search's seed), so one unlucky start marks a whole neighbourhood of a one-run screen; per_point: each
/// point draws its own starts from its coordinates and the seed (search/candidate.hpp, point_start), the
/// same for the same point whichever stage asks for it.
enum class StartKind { shared, per_point };
constexpr std::array<std::string_view, 2> enum_names(StartKind) {
  return {"shared", "per_point"};
}

/// How the validation chooses among contenders it cannot separate. elitist: the incumbent stands unless a
/// contender beats it on paired replicates; best_estimate: the highest fresh mean, incumbent or not.
enum class ChooseKind { elitist, best_estimate };
constexpr std::array<std::string_view, 2> enum_names(ChooseKind) {
  return {"elitist", "best_estimate"};
}

/// What of the world a replicate varies besides the CPG start.
struct VarySpec {
  bool terrain = false;  ///< each replicate its own box field (and payload offset)
  std::optional<std::pair<double, double>> friction;  ///< ground friction drawn uniformly per replicate
  std::optional<std::pair<double, double>> payload;   ///< payload mass [kg] drawn uniformly per replicate
  [[nodiscard]] bool any() const { return terrain || friction || payload; }
};

/// Racing: successive halving over replicates. Every point starts with min_replicates; after each round the
/// best 1/eta of each gait (by score) go on with eta times as many replicates, up to max_replicates.
struct RaceSpec {
  std::uint64_t min_replicates = 2, max_replicates = 16, eta = 2;
};

/// Multi-fidelity successive halving over the simulated duration: every point runs at durations[0], the best
/// 1/eta of each gait at durations[1], ... Objectives are compared within a rung only (eq. 16 grows with
/// time).
struct HalvingSpec {
  std::vector<double> durations;  ///< increasing [s]; the last is the base's duration
  std::uint64_t eta = 3;
  /// Replicates per point in each rung (Hyperband's budget of a rung is duration x replicates, so later
  /// rungs can hold more); empty: the spec's replicates in every rung.
  std::vector<std::uint64_t> replicates;
};

/// CMA-ES over the dimensions (mapped to [0, 1], discrete ones rounded to their nearest value).
struct CmaesSpec {
  std::uint64_t generations = 20;  ///< per gait and restart
  std::uint64_t popsize = 0;       ///< 0: 4 + floor(3 ln n)
  double sigma0 = 0.3;             ///< initial step in the [0, 1] cube
  std::uint64_t restarts = 0;      ///< IPOP restarts (population doubled each time)
};

/// The refinement stage between the screen and the validation (search/refine_sampler.hpp): rounds of
/// successive racing of the leaders by their shrunk mean (empirical Bayes over the gait's points), round r
/// keeping the keep[r] best and topping each up to replicates[r] runs; before every round after the first, a
/// compass poll around the `poll` best points: each dimension moved by +-step x its range (halved each round;
/// one level for a dimension of values), clamped onto the bounds, each new point run replicates[0] times.
/// The kept points are counts, or (keep_share, when not empty) shares of the gait's screened points, so that
/// one spec fits a space of any size.
struct RefineSpec {
  std::vector<std::uint64_t> keep = {20, 6, 2};
  std::vector<double> keep_share;  ///< per round, in (0, 1): ceil(share x screened points), at least 1
  std::vector<std::uint64_t> replicates = {4, 12, 32};
  std::uint64_t poll = 2;
  double step = 0.25;
  /// Rank by means shrunk towards each point's neighbourhood (search/neighbourhood_shrinkage.hpp) rather
  /// than towards the mean of all points.
  bool pool = false;
  /// With pool: rank by the runs told apart by falls (search/fall_split.hpp), the fall rate pooled over the
  /// neighbourhood apart from the score of the runs that walked.
  bool split_falls = false;
  bool operator==(const RefineSpec&) const = default;
};

/// The validation stage every search ends with (search/validation_sampler.hpp): per gait the `top` candidates
/// by the search's score and the incumbent preset re-run on fresh replicates (the same CPG starts for each,
/// none the search used), `replicates` each, then doubled for those the leader does not beat on paired
/// replicates at `confidence`, up to `max_replicates`. The answer is chosen and scored on those runs alone.
struct ValidateSpec {
  std::uint64_t top = 4;
  std::uint64_t replicates = 8, max_replicates = 32;
  double confidence = 0.95;
  /// The incumbent: the gait's variant of this name ("hand": trot/hand for trot/grid-best) or, when the gait
  /// has none, the gait's preset under the base; empty for none.
  std::string incumbent = "hand";
  /// Contenders whose paired difference to the leader lies within +-tolerance x |the leader's mean| are
  /// equal for this purpose and stop racing (the lower one, or the contender tied with the incumbent).
  double tolerance = 0;
  /// Fresh replicates of the answer (and the incumbent) that the choice did not use: its claimed value. 0:
  /// the claim is the race's own mean (earlier searches).
  std::uint64_t holdout = 0;
  ChooseKind choose = ChooseKind::elitist;
  /// Stop a gait's race once even twice the budget could not decide it (engine::undecidable_within): the
  /// verdict is then undecided at fewer replicates, with the estimate of how many would decide.
  bool futility = false;
  /// The gait's runs in all (the search's, the race's and the hold-out's) at most budget x the points the
  /// search ran for it: the race stops doubling (undecided) before it would pass that; 0: no bound. Its
  /// first round always runs.
  double budget = 0;
  bool operator==(const ValidateSpec&) const = default;
};

/// Which way an objective of a multi-objective search is better.
enum class Goal { max, min };
constexpr std::array<std::string_view, 2> enum_names(Goal) {
  return {"max", "min"};
}

/// One objective of a multi-objective search (search/front.hpp): a run metric's mean over a point's runs
/// that did not fall (either rule) and measured it, maximised or minimised. `reference` is the hypervolume's
/// reference value: the worst value that still counts (v_forward max: 0; cot min: e.g. 3).
struct ObjectiveSpec {
  std::string metric;
  Goal goal = Goal::max;
  std::optional<double> reference;
  bool operator==(const ObjectiveSpec&) const = default;
};

/// A constraint on a point of a multi-objective search: its fall rate (metric "fall_rate": the share of its
/// runs that fell or failed) or a run metric's mean (as an objective's) within [min, max].
struct ConstraintSpec {
  std::string metric;
  std::optional<double> min, max;
  bool operator==(const ConstraintSpec&) const = default;
};

/// NSGA-II (Deb et al. 2002) as a sampler ("sampler": "nsga2"): per gait, a population of `popsize` points
/// in the [0, 1] cube of the dimensions, then `generations` generations of as many offspring (binary
/// tournaments on constrained domination and crowding, simulated binary crossover, polynomial mutation),
/// each point run with the spec's replicates.
struct Nsga2Spec {
  std::uint64_t generations = 10;  ///< after the first population
  std::uint64_t popsize = 24;      ///< even
  double crossover_eta = 15;       ///< SBX distribution index
  double mutation_eta = 20;        ///< polynomial mutation's distribution index
  bool operator==(const Nsga2Spec&) const = default;
};

/// The front's validation, which ends every multi-objective search: per gait, the screen's feasible
/// non-dominated points (at most max_points, the most crowded dropped first, the extremes kept) re-run on
/// `holdout` fresh replicates (the same starts for each, none the screen used); their means with intervals
/// at `confidence` are the front.
struct FrontSpec {
  /// false ("front": false): no validation; the front is the screen's own means (what the gait atlas's
  /// front stage takes, since it validates its cells itself).
  bool validate = true;
  std::uint64_t holdout = 16;
  std::uint64_t max_points = 12;
  double confidence = 0.95;
  bool operator==(const FrontSpec&) const = default;
};

/// The most runs a specification may describe (10^9: about 300 core-years of 10 s runs and a results log of
/// over a terabyte); counted with checked arithmetic before anything is allocated.
inline constexpr std::uint64_t kMaxSearchRuns = 1'000'000'000ull;
/// The Latin hypercube keeps a permutation of its trials per dimension and gait.
inline constexpr std::uint64_t kMaxLhsTrials = 1'000'000ull;
/// With per-point starts, the search's replicates of a point stay below the fresh replicates' starts.
inline constexpr std::uint64_t kMaxPerPointReplicates = 100'000ull;

struct SearchSpec {
  std::string description;
  nlohmann::json base = nlohmann::json::object();  ///< scenario keys, applied on top of each gait's preset
  std::vector<std::string> gaits;                  ///< preset names ("trot", "pace/grid-best", ...)
  std::vector<Dimension> dimensions;
  SamplerKind sampler = SamplerKind::grid;
  std::uint64_t trials = 0;      ///< random sampler: points per gait
  std::uint64_t seed = 0;        ///< random and CMA-ES samplers, world variation: seed of the draws
  std::uint64_t replicates = 1;  ///< runs per point (independent CPG starts)
  engine::ScoreKind score = engine::ScoreKind::mean;
  VarySpec vary;
  std::optional<RaceSpec> race;
  std::optional<HalvingSpec> halving;
  std::optional<CmaesSpec> cmaes;
  StartKind starts = StartKind::shared;
  std::optional<RefineSpec> refine;
  /// When an answer lies on a bound of its range, search again in ranges grown past it (search/expansion.hpp)
  /// and compare the two answers on paired fresh replicates.
  bool expand = false;
  std::optional<ValidateSpec> validate = ValidateSpec{};  ///< "validate": false turns it off
  /// Two or more objectives make the search multi-objective: its answer is a Pareto front per gait
  /// (search/front.hpp), validated by `front`, not the single-score validation (which is then off).
  std::vector<ObjectiveSpec> objectives;
  std::vector<ConstraintSpec> constraints;
  std::optional<Nsga2Spec> nsga2;
  FrontSpec front;

  [[nodiscard]] bool multi_objective() const { return objectives.size() >= 2; }

  /// Whether the sampler adapts to results (racing, halving, CMA-ES, a refinement stage).
  [[nodiscard]] bool adaptive() const {
    return race || halving || refine || sampler == SamplerKind::cmaes || sampler == SamplerKind::nsga2 ||
           multi_objective();
  }
  /// Whether the screen's points are a fixed set (grid, random, Latin hypercube).
  [[nodiscard]] bool fixed_points() const {
    return sampler != SamplerKind::cmaes && sampler != SamplerKind::nsga2;
  }
  /// Points of the space per gait (grid size or trials; CMA-ES: none fixed).
  [[nodiscard]] std::optional<std::uint64_t> points_per_gait() const;

  /// Runs in the whole space: per gait the grid size (or trials) times the replicates, times the gait count;
  /// empty for a sampler that does not know in advance.
  [[nodiscard]] std::optional<std::uint64_t> total_runs() const;
  /// Runs per gait (a parsed spec is at most kMaxSearchRuns in all).
  [[nodiscard]] std::optional<std::uint64_t> runs_per_gait() const;
  /// Runs per gait of the screen alone (its fixed points x replicates), adaptive stages after it aside.
  [[nodiscard]] std::optional<std::uint64_t> screen_runs_per_gait() const;
};

/// Parses and validates a specification; everything that can be checked before a run starts is checked here
/// (unknown keys, unknown parameters, empty ranges, bad steps, wrong types, values the validator rejects at
/// the corners of the space). Throws ConfigError naming `where` and the field.
[[nodiscard]] SearchSpec parse_search_spec(const nlohmann::json& j, const std::string& where);

/// The normalised specification (what search.json records and resume compares).
[[nodiscard]] nlohmann::json to_json(const SearchSpec& s);
/// The replicates per point of halving rung `rung` (halving.replicates, else the spec's replicates).
[[nodiscard]] std::uint64_t rung_replicates(const SearchSpec& s, std::size_t rung);

/// The scenario of a gait with the base applied (before any dimension is set).
[[nodiscard]] engine::Scenario base_scenario(const SearchSpec& s, std::size_t gait_index);

/// The incumbent of a gait's validation (spec.validate->incumbent), or empty when there is none.
[[nodiscard]] std::optional<engine::Scenario> incumbent_scenario(const SearchSpec& s, std::size_t gait_index);
/// The preset a gait's incumbent is ("trot/hand"), or the gait itself when it has no such variant.
[[nodiscard]] std::string incumbent_name(const SearchSpec& s, std::size_t gait_index);

/// Every top-level key of a specification, for help and errors.
[[nodiscard]] std::string accepted_spec_keys();

/// Shipped specifications: "smoke", "seed-grid", ...
[[nodiscard]] std::vector<std::string> search_preset_names();
[[nodiscard]] nlohmann::json search_preset(
    const std::string& name);  ///< throws ConfigError for an unknown name

}  // namespace gaitsweep::search
