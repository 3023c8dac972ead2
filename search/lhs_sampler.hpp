#pragma once

#include <vector>

#include "search/sampler.hpp"

namespace gaitsweep::search {

/// A Latin hypercube of `trials` points per gait whose levels include the bounds: in each dimension the
/// trials take the levels 0, 1/(n-1), ..., 1 of the range once each (log-spaced for a log dimension; the
/// nearest value of a dimension of values), in an order drawn per gait and dimension from the seed. Unlike
/// uniform draws, every dimension's both faces carry a point, and the design stays a fixed sequence (a shard,
/// a resume see exactly the full design's points).
class LhsSampler final : public IndexedSampler {
 public:
  explicit LhsSampler(const SearchSpec& spec);
  [[nodiscard]] std::uint64_t count() const override { return points() * spec_.replicates; }
  [[nodiscard]] Candidate at(std::uint64_t index) const override;
  [[nodiscard]] std::uint64_t points() const override { return spec_.trials * spec_.gaits.size(); }
  [[nodiscard]] Candidate point(std::uint64_t p) const override;

 private:
  const SearchSpec& spec_;
  /// levels_[g][d][i]: the level (0 .. trials - 1) of trial i of gait g in dimension d.
  std::vector<std::vector<std::vector<std::uint32_t>>> levels_;
};

/// The coordinate of level u in [0, 1] of a dimension (linear, log-spaced, or the nearest of its values).
[[nodiscard]] double coordinate_at(const Dimension& d, double u);

}  // namespace gaitsweep::search
