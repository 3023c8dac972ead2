#pragma once

#include "search/sampler.hpp"

namespace gaitsweep::search {

/// The Cartesian product of every dimension's values, for each gait: a lazy mixed-radix count (the last
/// dimension varies fastest), so the order is stable and memory does not depend on the grid size.
class GridSampler final : public IndexedSampler {
 public:
  explicit GridSampler(const SearchSpec& spec);
  [[nodiscard]] std::uint64_t count() const override { return total_; }
  [[nodiscard]] Candidate at(std::uint64_t index) const override;

 private:
  const SearchSpec& spec_;
  std::uint64_t per_gait_ = 1;
  std::uint64_t total_ = 0;
};

}  // namespace gaitsweep::search
