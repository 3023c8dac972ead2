#pragma once
// What an adaptive sampler knows of each point it has run: the replicate objectives told so far.

#include <cstdint>
#include <map>
#include <vector>

#include "engine/records/replicate_stats.hpp"
#include "engine/records/run_record.hpp"
#include "search/candidate.hpp"

namespace gaitsweep::search {

class PointScores {
 public:
  void add(const Candidate& c, const engine::RunRecord& r) {
    Runs& runs = points_[c.point_id];
    runs.objectives.push_back(engine::replicate_objective(r));
    runs.fell.push_back(engine::replicate_fell(r));
  }
  void clear(std::uint64_t point) { points_.erase(point); }
  [[nodiscard]] engine::ReplicateStats stats(std::uint64_t point, engine::ScoreKind kind) const {
    const auto it = points_.find(point);
    return it == points_.end() ? engine::ReplicateStats{}
                               : engine::replicate_stats(it->second.objectives, it->second.fell, kind);
  }

 private:
  struct Runs {
    std::vector<double> objectives;
    std::vector<bool> fell;
  };
  std::map<std::uint64_t, Runs> points_;
};

/// The best `keep` of `points` by score (ties: the lower point first), in that order.
[[nodiscard]] std::vector<std::uint64_t> best_points(const std::vector<std::uint64_t>& points,
                                                     const PointScores& s, engine::ScoreKind kind,
                                                     std::size_t keep);

}  // namespace gaitsweep::search
