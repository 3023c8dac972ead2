#pragma once
// Multi-fidelity successive halving (search spec "halving"): every point of a fixed set runs at the first
// duration (with the spec's replicates); the best 1/eta of each gait, by score within that rung, run again at
// the next duration, and so on to the base's duration. Rungs are synchronous, so the result is
// deterministic; a fall already ends a run early (eq. 18).

#include <deque>
#include <memory>

#include "search/point_scores.hpp"
#include "search/sampler.hpp"

namespace gaitsweep::search {

class HalvingSampler final : public Sampler {
 public:
  HalvingSampler(const SearchSpec& spec, std::unique_ptr<IndexedSampler> points);
  std::optional<Candidate> ask() override;
  void tell(const Candidate& c, const engine::RunRecord& r) override;
  [[nodiscard]] bool exhausted() const override { return queue_.empty() && outstanding_ == 0 && done_; }
  [[nodiscard]] bool adaptive() const override { return true; }

 private:
  void enqueue_rung();

  const SearchSpec& spec_;
  std::unique_ptr<IndexedSampler> points_;
  std::vector<PointScores> scores_;                    // per rung
  std::vector<std::vector<std::uint64_t>> survivors_;  // per gait
  std::deque<Candidate> queue_;
  std::size_t rung_ = 0;
  std::uint64_t next_index_ = 0;
  std::size_t outstanding_ = 0;
  bool done_ = false;
};

}  // namespace gaitsweep::search
