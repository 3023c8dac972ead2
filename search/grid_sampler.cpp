#include "search/grid_sampler.hpp"

#include "search/random_sampler.hpp"

namespace gaitsweep::search {

GridSampler::GridSampler(const SearchSpec& spec) : spec_(spec) {
  for (const Dimension& d : spec.dimensions) per_gait_ *= d.values.size();
  total_ = per_gait_ * spec.gaits.size();
}

Candidate GridSampler::at(std::uint64_t index) const {
  Candidate c;
  c.index = index;
  c.gait_index = static_cast<std::size_t>(index / per_gait_);
  std::uint64_t rest = index % per_gait_;
  c.values.resize(spec_.dimensions.size());
  for (std::size_t i = spec_.dimensions.size(); i-- > 0;) {
    const std::vector<double>& v = spec_.dimensions[i].values;
    c.values[i] = v[rest % v.size()];
    rest /= v.size();
  }
  return c;
}

std::unique_ptr<Sampler> make_sampler(const SearchSpec& spec) {
  if (spec.sampler == SamplerKind::random) return std::make_unique<RandomSampler>(spec);
  return std::make_unique<GridSampler>(spec);
}

}  // namespace gaitsweep::search
