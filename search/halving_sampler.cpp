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
      for (std::uint64_t r = 0; r < spec_.replicates; ++r) {
        Candidate c = points_->point(p);
        c.replicate = r;
        c.rung = spec_.halving->durations[rung_];
        queue_.push_back(std::move(c));
      }
}

std::optional<Candidate> HalvingSampler::ask() {
  if (queue_.empty()) return std::nullopt;
  Candidate c = std::move(queue_.front());
  queue_.pop_front();
  c.index = next_index_++;
  ++outstanding_;
  return c;
}

void HalvingSampler::tell(const Candidate& c, const engine::RunRecord& r) {
  scores_[rung_].add(c, r);
  --outstanding_;
  if (outstanding_ != 0 || !queue_.empty()) return;
  if (rung_ + 1 == spec_.halving->durations.size()) {
    done_ = true;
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
