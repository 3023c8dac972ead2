#pragma once

#include "search/sampler.hpp"

namespace gaitsweep::search {

/// `trials` points per gait, drawn uniformly (log-uniformly for log dimensions; uniformly among the values of
/// a discrete one). Candidate i is drawn from its own stream derive_seed(seed, i), so any subset (a shard, a
/// resume) sees exactly the points of the full search.
class RandomSampler final : public IndexedSampler {
 public:
  explicit RandomSampler(const SearchSpec& spec);
  [[nodiscard]] std::uint64_t count() const override { return points() * spec_.replicates; }
  [[nodiscard]] Candidate at(std::uint64_t index) const override;
  [[nodiscard]] std::uint64_t points() const override { return spec_.trials * spec_.gaits.size(); }
  [[nodiscard]] Candidate point(std::uint64_t p) const override;

 private:
  const SearchSpec& spec_;
};

}  // namespace gaitsweep::search
