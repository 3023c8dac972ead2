#pragma once
// The shape every adaptive sampler here shares: it queues a round of candidates, hands them out with
// increasing indices, and decides the next round only once every candidate of this one is told (so its
// decisions cannot depend on how asks and tells were batched: the sampler contract).

#include <deque>

#include "search/sampler.hpp"

namespace gaitsweep::search {

class QueuedSampler : public Sampler {
 public:
  std::optional<Candidate> ask() final {
    if (queue_.empty()) return std::nullopt;
    Candidate c = std::move(queue_.front());
    queue_.pop_front();
    c.index = next_index_++;
    ++outstanding_;
    return c;
  }
  void tell(const Candidate& c, const engine::RunRecord& r) final {
    told(c, r);
    --outstanding_;
    if (outstanding_ == 0 && queue_.empty() && !done_) round_told();
  }
  [[nodiscard]] bool exhausted() const final { return queue_.empty() && outstanding_ == 0 && done_; }
  [[nodiscard]] bool adaptive() const final { return true; }

 protected:
  /// One candidate's record.
  virtual void told(const Candidate& c, const engine::RunRecord& r) = 0;
  /// The whole round is told: queue the next one, or call finish().
  virtual void round_told() = 0;
  void queue(Candidate c) { queue_.push_back(std::move(c)); }
  void finish() { done_ = true; }

 private:
  std::deque<Candidate> queue_;
  std::uint64_t next_index_ = 0;
  std::size_t outstanding_ = 0;
  bool done_ = false;
};

}  // namespace gaitsweep::search
