#pragma once
// The refinement stage between a screen and the validation (search spec "refine", RefineSpec): it passes
// the screen's asks and tells through, and once the screen is told whole it spends on the leaders and moves
// from them. Per gait, round r:
//  1. (r >= 1) a compass poll around the `poll` best points by shrunk mean (search/shrinkage.hpp): each
//     dimension moved by -step_r and +step_r of its range (step_r = step / 2^(r-1); a dimension of values
//     moves one value), clamped onto the range's bounds, so a search reaches the faces and corners of its
//     box; then, per centre, the pattern point that takes every improving move at once;
//  2. the keep[r] best by shrunk mean are topped up to replicates[r] runs. The poll's points run
//     replicates[0] times, the first round's count: the shrunk means rank points of unequal runs fairly, and
//     a poll costs 2 x dimensions x replicates[0] runs per centre at most.
// A point is a point whichever stage asks for it: the same coordinates keep their id (and, with per-point
// starts, their CPG starts), so no run is made twice. Rounds act only once every run of the one before is
// told, so what it proposes does not depend on batching (the sampler contract).

#include <array>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "search/earlier_stage.hpp"
#include "search/fall_split.hpp"
#include "search/sampler.hpp"
#include "search/shrinkage.hpp"

namespace gaitsweep::search {

/// Point ids of the points the refinement adds (the screen's stay below it; the incumbents' above).
inline constexpr std::uint64_t kRefinePoints = 1ull << 61;

/// The candidate's coordinates scaled to [0, 1] per dimension (log for a log range; a name dimension's index
/// x 1e3, so that names never neighbour), as search/neighbourhood_shrinkage.hpp places points.
[[nodiscard]] std::vector<double> scaled_coordinates(const std::vector<Dimension>& dims,
                                                     const std::vector<double>& values);

/// A point's runs as a ranking reads them: all together, and told apart by whether a fall ended them.
struct RankingRuns {
  PointSummary all;
  SplitRuns split;
};
/// A point's runs summarised both ways: objectives[k] and whether a fall ended run k.
[[nodiscard]] RankingRuns ranking_runs(const std::vector<double>& objectives, const std::vector<bool>& ended);
/// A run as a ranking keeps it: its objective and whether a fall ended it (engine::replicate_ended_by_fall).
struct ToldRun {
  double objective = 0;
  bool ended = false;
};
/// A point's told runs by replicate, summarised both ways in replicate order.
[[nodiscard]] RankingRuns ranking_runs(const std::map<std::uint64_t, ToldRun>& runs);

/// The means a refinement ranks points by, in the input's order: shrunk towards their neighbourhood with
/// refine.pool (and with the falls told apart with refine.split_falls), towards the mean of all points
/// without. `values` are the points' coordinates.
[[nodiscard]] std::vector<double> ranking_means(const SearchSpec& spec,
                                                const std::vector<std::vector<double>>& values,
                                                const std::vector<RankingRuns>& runs);

/// The points round r keeps per gait: keep[r], or ceil(keep_share[r] x screened), at least 1.
[[nodiscard]] std::uint64_t refine_keep(const RefineSpec& r, std::size_t round, std::uint64_t screened);

/// The most runs the refinement adds per gait: every round's kept points topped up from nothing, and every
/// poll's points and pattern points new (shares of the screen's points per gait, as the spec gives them).
[[nodiscard]] std::uint64_t refine_runs_at_most(const SearchSpec& spec);

class RefineSampler final : public Sampler {
 public:
  RefineSampler(const SearchSpec& spec, std::unique_ptr<Sampler> screen);

  std::optional<Candidate> ask() override;
  void tell(const Candidate& c, const engine::RunRecord& r) override;
  [[nodiscard]] bool exhausted() const override { return done_; }
  [[nodiscard]] bool adaptive() const override { return true; }

 private:
  struct Point {
    Candidate candidate;                    ///< replicate 0
    std::map<std::uint64_t, ToldRun> runs;  ///< by replicate, as told
    std::uint64_t asked = 0;                ///< replicates 0 .. asked - 1 asked (told or outstanding)
  };
  enum class Phase { poll, pattern, keep };
  using Key = std::pair<std::size_t, std::vector<double>>;  ///< gait, coordinates

  /// The screen is told whole: count its points per gait, then start the first round.
  void begin_refining();
  Point& point_of(const Candidate& c);
  /// The point at the candidate's coordinates, added with a new id when the search has not seen it.
  Point& new_or_known(const Candidate& c);
  void top_up(Point& p, std::uint64_t replicates);
  /// The gait's points, best shrunk mean first, among those with at least `min_runs` runs.
  [[nodiscard]] std::vector<Point*> ranked(std::size_t gait, std::size_t min_runs);
  /// The dimension's coordinate moved by `sign` steps of `step` (its range's fraction), clamped onto the
  /// bounds; empty when it cannot move (a bound, a dimension of names).
  [[nodiscard]] std::optional<double> moved(std::size_t dim, double v, int sign, double step) const;
  void queue_poll();
  void queue_pattern();
  void queue_keep();
  void advance();

  const SearchSpec& spec_;
  EarlierStage screen_;
  std::map<Key, Point> points_;
  std::uint64_t next_index_ = 0, next_point_ = kRefinePoints;
  bool refining_ = false, done_ = false;
  std::size_t round_ = 0;
  std::vector<std::uint64_t> screened_;  ///< per gait: the screen's points, counted when it is told whole
  Phase phase_ = Phase::keep;
  /// Per centre of the current poll: its key and its neighbours' keys (dimension, sign -1 / +1).
  struct Poll {
    Key centre;
    std::vector<std::pair<std::size_t, std::array<std::optional<Key>, 2>>> moves;
  };
  std::vector<Poll> polls_;
  std::deque<Candidate> queue_;
  std::size_t outstanding_ = 0;
};

}  // namespace gaitsweep::search
