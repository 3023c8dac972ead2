#pragma once
// Racing by successive halving over replicates (search spec "race"): every point of a fixed set (grid or
// random) runs min_replicates times; after each round the best 1/eta of each gait, by score, go on with eta
// times as many replicates, until max_replicates or one point per gait is left. Replicates go where they
// decide something; decisions are taken only once a whole round is told, so the result is deterministic.

#include <memory>

#include "search/point_scores.hpp"
#include "search/queued_sampler.hpp"

namespace gaitsweep::search {

class RaceSampler final : public QueuedSampler {
 public:
  RaceSampler(const SearchSpec& spec, std::unique_ptr<IndexedSampler> points);

 private:
  void told(const Candidate& c, const engine::RunRecord& r) override { scores_.add(c, r); }
  void round_told() override;
  void enqueue(std::uint64_t from_replicate, std::uint64_t to_replicate);

  const SearchSpec& spec_;
  std::unique_ptr<IndexedSampler> points_;
  PointScores scores_;
  std::vector<std::vector<std::uint64_t>> survivors_;  // per gait
  std::uint64_t replicates_ = 0;                       // every survivor has this many once the round is told
};

}  // namespace gaitsweep::search
