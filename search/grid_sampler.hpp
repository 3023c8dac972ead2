#pragma once

#include "search/sampler.hpp"

namespace gaitsweep::search {

/// The Cartesian product of every dimension's values, for each gait: a lazy mixed-radix count (the last
/// dimension varies fastest), so the order is stable and memory does not depend on the grid size.
class GridSampler final : public Sampler {
 public:
  explicit GridSampler(const SearchSpec& spec);
  std::optional<Candidate> ask() override;
  void tell(const Candidate&, const nlohmann::json&) override {}
  [[nodiscard]] std::uint64_t size() const override { return total_; }

  /// The candidate at a position of the order.
  [[nodiscard]] Candidate at(std::uint64_t index) const;

 private:
  const SearchSpec& spec_;
  std::uint64_t per_gait_ = 1;
  std::uint64_t total_ = 0;
  std::uint64_t next_ = 0;
};

}  // namespace gaitsweep::search
