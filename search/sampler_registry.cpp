// The samplers a specification can name: the registry behind make_sampler (search/sampler.hpp).

#include "search/cmaes_sampler.hpp"
#include "search/front_sampler.hpp"
#include "search/grid_sampler.hpp"
#include "search/halving_sampler.hpp"
#include "search/lhs_sampler.hpp"
#include "search/nsga2_sampler.hpp"
#include "search/race_sampler.hpp"
#include "search/random_sampler.hpp"
#include "search/refine_sampler.hpp"
#include "search/validation_sampler.hpp"

namespace gaitsweep::search {

std::unique_ptr<IndexedSampler> make_point_set(const SearchSpec& spec) {
  if (spec.sampler == SamplerKind::cmaes || spec.sampler == SamplerKind::nsga2) return nullptr;
  if (spec.sampler == SamplerKind::random) return std::make_unique<RandomSampler>(spec);
  if (spec.sampler == SamplerKind::lhs) return std::make_unique<LhsSampler>(spec);
  return std::make_unique<GridSampler>(spec);
}

std::unique_ptr<Sampler> make_sampler(const SearchSpec& spec) {
  std::unique_ptr<Sampler> search = make_search_stage(spec);
  if (spec.multi_objective())
    return spec.front.validate ? std::make_unique<FrontSampler>(spec, std::move(search)) : std::move(search);
  if (!spec.validate) return search;
  return std::make_unique<ValidationSampler>(spec, std::move(search));
}

std::unique_ptr<Sampler> make_search_stage(const SearchSpec& spec) {
  std::unique_ptr<Sampler> screen = make_screen(spec);
  if (!spec.refine) return screen;
  return std::make_unique<RefineSampler>(spec, std::move(screen));
}

std::unique_ptr<Sampler> make_screen(const SearchSpec& spec) {
  if (spec.sampler == SamplerKind::cmaes) return std::make_unique<CmaesSampler>(spec);
  if (spec.sampler == SamplerKind::nsga2) return std::make_unique<Nsga2Sampler>(spec);
  std::unique_ptr<IndexedSampler> points = make_point_set(spec);
  if (spec.race) return std::make_unique<RaceSampler>(spec, std::move(points));
  if (spec.halving) return std::make_unique<HalvingSampler>(spec, std::move(points));
  return points;
}

}  // namespace gaitsweep::search
