#include "search/random_sampler.hpp"

#include <cmath>

#include "gaits/random.hpp"

namespace gaitsweep::search {

RandomSampler::RandomSampler(const SearchSpec& spec) : spec_(spec) {}

Candidate RandomSampler::at(std::uint64_t index) const {
  Candidate c = point(index / spec_.replicates);
  c.index = index;
  c.replicate = index % spec_.replicates;
  return c;
}

Candidate RandomSampler::point(std::uint64_t p) const {
  Candidate c;
  c.index = p;
  c.point_id = p;
  c.gait_index = static_cast<std::size_t>(p / spec_.trials);
  gaits::SplitMix64 rng(gaits::derive_seed(spec_.seed, p));
  for (const Dimension& d : spec_.dimensions) {
    if (d.discrete()) {
      c.values.push_back(
          d.values[static_cast<std::size_t>(rng.uniform01() * d.values.size()) % d.values.size()]);
    } else if (d.log) {
      c.values.push_back(std::exp(rng.uniform(std::log(d.min), std::log(d.max))));
    } else {
      c.values.push_back(rng.uniform(d.min, d.max));
    }
  }
  return c;
}

}  // namespace gaitsweep::search
