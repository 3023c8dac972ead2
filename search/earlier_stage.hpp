#pragma once
// The stage a later one follows (a refinement's screen, a validation's search, a front's screen): its points
// passed through as it gives them, the indices it used counted, and whether it is over (exhausted, with
// every point it gave told), which is when the later stage may start.

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>

#include "search/sampler.hpp"

namespace gaitsweep::search {

class EarlierStage {
 public:
  explicit EarlierStage(std::unique_ptr<Sampler> sampler) : sampler_(std::move(sampler)) {}

  /// Its next point, or none for now.
  std::optional<Candidate> ask() {
    std::optional<Candidate> c = sampler_->ask();
    if (c) {
      next_index_ = std::max(next_index_, c->index + 1);
      ++outstanding_;
    }
    return c;
  }
  /// One of its points' results; true when that made it over.
  bool tell(const Candidate& c, const engine::RunRecord& r) {
    sampler_->tell(c, r);
    --outstanding_;
    return over();
  }
  /// Exhausted, and every point it gave told.
  [[nodiscard]] bool over() const { return outstanding_ == 0 && sampler_->exhausted(); }
  /// The first index after every one it gave: where the later stage's own indices begin.
  [[nodiscard]] std::uint64_t next_index() const { return next_index_; }

 private:
  std::unique_ptr<Sampler> sampler_;
  std::uint64_t next_index_ = 0;
  std::uint64_t outstanding_ = 0;
};

}  // namespace gaitsweep::search
