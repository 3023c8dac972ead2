#include "search/lhs_sampler.hpp"

#include <cmath>
#include <numeric>

#include "gaits/random.hpp"

namespace gaitsweep::search {

double coordinate_at(const Dimension& d, double u) {
  if (d.discrete())
    return d.values[static_cast<std::size_t>(std::lround(u * static_cast<double>(d.values.size() - 1)))];
  if (d.log) return std::exp(std::log(d.min) + u * (std::log(d.max) - std::log(d.min)));
  return u >= 1 ? d.max : d.min + u * (d.max - d.min);  // the upper bound exactly, not within rounding
}

LhsSampler::LhsSampler(const SearchSpec& spec) : spec_(spec) {
  const auto n = static_cast<std::uint32_t>(spec.trials);
  for (std::size_t g = 0; g < spec.gaits.size(); ++g) {
    std::vector<std::vector<std::uint32_t>>& gait = levels_.emplace_back();
    for (std::size_t d = 0; d < spec.dimensions.size(); ++d) {
      std::vector<std::uint32_t>& order = gait.emplace_back(n);
      std::iota(order.begin(), order.end(), 0u);
      // Fisher-Yates from the gait's and dimension's own stream.
      gaits::SplitMix64 rng(gaits::derive_seed(gaits::derive_seed(spec.seed ^ 0x6c6873ull, g), d));
      for (std::uint32_t i = n; i > 1; --i)
        std::swap(order[i - 1], order[static_cast<std::uint32_t>(rng.next() % i)]);
    }
  }
}

Candidate LhsSampler::at(std::uint64_t index) const {
  Candidate c = point(index / spec_.replicates);
  c.index = index;
  c.replicate = index % spec_.replicates;
  return c;
}

Candidate LhsSampler::point(std::uint64_t p) const {
  Candidate c;
  c.index = p;
  c.point_id = p;
  c.gait_index = static_cast<std::size_t>(p / spec_.trials);
  const std::uint64_t i = p % spec_.trials;
  for (std::size_t d = 0; d < spec_.dimensions.size(); ++d) {
    const double level = levels_[c.gait_index][d][i];
    const double u = spec_.trials > 1 ? level / static_cast<double>(spec_.trials - 1) : 0.5;
    c.values.push_back(coordinate_at(spec_.dimensions[d], u));
  }
  return c;
}

}  // namespace gaitsweep::search
