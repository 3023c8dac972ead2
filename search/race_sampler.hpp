#pragma once
// Racing by successive halving over replicates (search spec "race"): every point of a fixed set (grid or
// random) runs min_replicates times; after each round the best 1/eta of each gait, by score, go on with eta
// times as many replicates, until max_replicates or one point per gait is left. Replicates go where they
// decide something; decisions are taken only once a whole round is told, so the result is deterministic.

#include <deque>
#include <memory>

#include "search/point_scores.hpp"
#include "search/sampler.hpp"

namespace gaitsweep::search {

class RaceSampler final : public Sampler {
 public:
  RaceSampler(const SearchSpec& spec, std::unique_ptr<IndexedSampler> points);
  std::optional<Candidate> ask() override;
  void tell(const Candidate& c, const engine::RunRecord& r) override;
  [[nodiscard]] bool exhausted() const override { return queue_.empty() && outstanding_ == 0 && done_; }
  [[nodiscard]] bool adaptive() const override { return true; }

 private:
  void enqueue(std::uint64_t from_replicate, std::uint64_t to_replicate);
  void next_round();

  const SearchSpec& spec_;
  std::unique_ptr<IndexedSampler> points_;
  PointScores scores_;
  std::vector<std::vector<std::uint64_t>> survivors_;  // per gait
  std::deque<Candidate> queue_;
  std::uint64_t replicates_ = 0;  // every survivor has this many once the round is told
  std::uint64_t next_index_ = 0;
  std::size_t outstanding_ = 0;
  bool done_ = false;
};

}  // namespace gaitsweep::search
