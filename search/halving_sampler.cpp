#include "search/halving_sampler.hpp"

#include <algorithm>

namespace gaitsweep::search {

HalvingSampler::HalvingSampler(const SearchSpec& spec, std::unique_ptr<IndexedSampler> points)
    : spec_(spec),
      points_(std::move(points)),
      scores_(spec.halving->durations.size()),
      survivors_(spec.gaits.size()) {
  for (std::uint64_t p = 0; p < points_->points(); ++p) survivors_[points_->point(p).gait_index].push_back(p);
  enqueue_rung();
}

void HalvingSampler::enqueue_rung() {
  for (const std::vector<std::uint64_t>& gait : survivors_)
    for (std::uint64_t p : gait)
      for (std::uint64_t r = 0; r < rung_replicates(spec_, rung_); ++r) {
        Candidate c = points_->point(p);
        c.replicate = r;
        c.rung = spec_.halving->durations[rung_];
        queue(std::move(c));
      }
}

void HalvingSampler::round_told() {
  if (rung_ + 1 == spec_.halving->durations.size()) {
    finish();
    return;
  }
  for (std::vector<std::uint64_t>& gait : survivors_) {
    const std::size_t keep = std::max<std::size_t>(1, gait.size() / spec_.halving->eta);
    gait = best_points(gait, scores_[rung_], spec_.score, keep);
  }
  ++rung_;
  enqueue_rung();
}

}  // namespace gaitsweep::search
