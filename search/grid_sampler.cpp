#include "search/grid_sampler.hpp"

#include "search/cmaes_sampler.hpp"
#include "search/halving_sampler.hpp"
#include "search/race_sampler.hpp"
#include "search/random_sampler.hpp"

namespace gaitsweep::search {

GridSampler::GridSampler(const SearchSpec& spec) : spec_(spec) {
  for (const Dimension& d : spec.dimensions) per_gait_ *= d.values.size();
  total_ = per_gait_ * spec.gaits.size() * spec.replicates;
}

Candidate GridSampler::point(std::uint64_t p) const {
  Candidate c;
  c.index = p;
  c.point = p;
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

std::unique_ptr<Sampler> make_sampler(const SearchSpec& spec) {
  if (spec.sampler == SamplerKind::cmaes) return std::make_unique<CmaesSampler>(spec);
  std::unique_ptr<IndexedSampler> points;
  if (spec.sampler == SamplerKind::random)
    points = std::make_unique<RandomSampler>(spec);
  else
    points = std::make_unique<GridSampler>(spec);
  if (spec.race) return std::make_unique<RaceSampler>(spec, std::move(points));
  if (spec.halving) return std::make_unique<HalvingSampler>(spec, std::move(points));
  return points;
}

}  // namespace gaitsweep::search
