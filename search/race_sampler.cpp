#include "search/race_sampler.hpp"

#include <algorithm>

namespace gaitsweep::search {

RaceSampler::RaceSampler(const SearchSpec& spec, std::unique_ptr<IndexedSampler> points)
    : spec_(spec), points_(std::move(points)), survivors_(spec.gaits.size()) {
  for (std::uint64_t p = 0; p < points_->points(); ++p) survivors_[points_->point(p).gait_index].push_back(p);
  replicates_ = spec.race->min_replicates;
  enqueue(0, replicates_);
}

void RaceSampler::enqueue(std::uint64_t from, std::uint64_t to) {
  for (const std::vector<std::uint64_t>& gait : survivors_)
    for (std::uint64_t p : gait)
      for (std::uint64_t r = from; r < to; ++r) {
        Candidate c = points_->point(p);
        c.replicate = r;
        queue(std::move(c));
      }
}

void RaceSampler::round_told() {
  const RaceSpec& race = *spec_.race;
  bool more = replicates_ < race.max_replicates;
  bool contested = false;
  for (std::vector<std::uint64_t>& gait : survivors_) {
    const std::size_t keep = std::max<std::size_t>(1, (gait.size() + race.eta - 1) / race.eta);
    gait = best_points(gait, scores_, spec_.score, keep);
    contested = contested || gait.size() > 1;
  }
  if (!more || !contested) {
    finish();
    return;
  }
  const std::uint64_t next = std::min(replicates_ * race.eta, race.max_replicates);
  enqueue(replicates_, next);
  replicates_ = next;
}

}  // namespace gaitsweep::search
