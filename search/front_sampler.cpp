#include "search/front_sampler.hpp"

#include <algorithm>

#include "engine/records/validation.hpp"

namespace gaitsweep::search {

FrontSampler::FrontSampler(const SearchSpec& spec, std::unique_ptr<Sampler> screen)
    : spec_(spec), screen_(std::move(screen)), points_(spec.gaits.size()) {}

std::optional<Candidate> FrontSampler::ask() {
  if (!validating_) {
    if (std::optional<Candidate> c = screen_.ask()) return c;
    if (!screen_.over()) return std::nullopt;
    start();
  }
  if (queue_.empty()) return std::nullopt;
  Candidate c = std::move(queue_.front());
  queue_.pop_front();
  c.index = next_index_++;
  ++outstanding_;
  return c;
}

void FrontSampler::tell(const Candidate& c, const engine::RunRecord& r) {
  if (!validating_) {
    (void)screen_.tell(c, r);
    // A point the screen asked for again (the same coordinates and start: the same run) is told the first
    // one's record, which the log holds under the first point alone; the front counts it there.
    if (r.candidate != c.point_id) return;
    Point& p = points_.at(c.gait_index)[c.point_id];
    if (p.runs.empty()) {
      p.candidate = c;
      p.candidate.replicate = 0;
    }
    p.runs.push_back(objective_sample(spec_, r));
    return;
  }
  if (--outstanding_ == 0 && queue_.empty()) done_ = true;
}

void FrontSampler::start() {
  validating_ = true;
  next_index_ = screen_.next_index();
  for (std::size_t g = 0; g < points_.size(); ++g) {
    std::vector<engine::FrontEstimate> screen;
    std::vector<const Point*> order;
    for (const auto& [id, p] : points_[g]) {
      screen.push_back(estimate_of(spec_, p.runs));
      order.push_back(&p);
    }
    for (std::size_t i : front_candidates(spec_, screen))
      for (std::uint64_t k = 0; k < spec_.front.holdout; ++k) {
        Candidate c = order[i]->candidate;
        c.replicate = engine::kFreshReplicates + k;
        queue_.push_back(std::move(c));
      }
  }
  if (queue_.empty()) done_ = true;
}

}  // namespace gaitsweep::search
