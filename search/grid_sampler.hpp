#pragma once

#include "search/sampler.hpp"

namespace gaitsweep::search {

/// The Cartesian product of every dimension's values, for each gait: a lazy mixed-radix count (the last
/// dimension varies fastest), so the order is stable and memory does not depend on the grid size. With k
/// replicates, run i is replicate i % k of point i / k.
class GridSampler final : public IndexedSampler {
 public:
  explicit GridSampler(const SearchSpec& spec);
  [[nodiscard]] std::uint64_t count() const override { return total_; }
  [[nodiscard]] Candidate at(std::uint64_t index) const override;
  [[nodiscard]] std::uint64_t points() const override { return per_gait_ * spec_.gaits.size(); }
  [[nodiscard]] Candidate point(std::uint64_t p) const override;

 private:
  const SearchSpec& spec_;
  std::uint64_t per_gait_ = 1;
  std::uint64_t total_ = 0;
};

}  // namespace gaitsweep::search
