#pragma once
// Multi-fidelity successive halving (search spec "halving"): every point of a fixed set runs at the first
// duration (with the rung's replicates, halving.replicates); the best 1/eta of each gait, by score within
// that rung, run again at the next duration, and so on to the base's duration. Rungs are synchronous, so the
// result is deterministic; a fall already ends a run early (eq. 18). A survivor's run continues its run of
// the rung before rather than simulating it again (the checkpoints scenario_for sets, continued by the
// executor: engine/continuation_store.hpp).

#include <memory>

#include "search/point_scores.hpp"
#include "search/queued_sampler.hpp"

namespace gaitsweep::search {

class HalvingSampler final : public QueuedSampler {
 public:
  HalvingSampler(const SearchSpec& spec, std::unique_ptr<IndexedSampler> points);

 private:
  void told(const Candidate& c, const engine::RunRecord& r) override { scores_[rung_].add(c, r); }
  void round_told() override;
  void enqueue_rung();

  const SearchSpec& spec_;
  std::unique_ptr<IndexedSampler> points_;
  std::vector<PointScores> scores_;                    // per rung
  std::vector<std::vector<std::uint64_t>> survivors_;  // per gait
  std::size_t rung_ = 0;
};

}  // namespace gaitsweep::search
