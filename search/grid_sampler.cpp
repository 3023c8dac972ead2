#include "search/grid_sampler.hpp"

namespace gaitsweep::search {

GridSampler::GridSampler(const SearchSpec& spec) : spec_(spec) {
  for (const Dimension& d : spec.dimensions) per_gait_ *= d.values.size();
  total_ = per_gait_ * spec.gaits.size() * spec.replicates;
}

Candidate GridSampler::point(std::uint64_t p) const {
  Candidate c;
  c.index = p;
  c.point_id = p;
  c.gait_index = static_cast<std::size_t>(p / per_gait_);
  std::uint64_t rest = p % per_gait_;
  c.values.resize(spec_.dimensions.size());
  for (std::size_t i = spec_.dimensions.size(); i-- > 0;) {
    const std::vector<double>& v = spec_.dimensions[i].values;
    c.values[i] = v[rest % v.size()];
    rest /= v.size();
  }
  return c;
}

Candidate GridSampler::at(std::uint64_t index) const {
  Candidate c = point(index / spec_.replicates);  // replicates of a point follow each other
  c.index = index;
  c.replicate = index % spec_.replicates;
  return c;
}

}  // namespace gaitsweep::search
