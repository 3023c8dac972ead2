#include "search/record_filter.hpp"

#include <memory>
#include <string>

#include "search/candidate.hpp"
#include "search/sampler.hpp"

namespace gaitsweep::search {

engine::RecordFilter record_filter(const SearchSpec& spec) {
  std::shared_ptr<const Sampler> sampler = make_sampler(spec);
  auto bases = std::make_shared<std::vector<engine::Scenario>>();
  for (std::size_t g = 0; g < spec.gaits.size(); ++g) bases->push_back(base_scenario(spec, g));
  return [&spec, sampler, bases](const engine::RunRecord& r) -> std::optional<std::string> {
    if (r.gait_index >= spec.gaits.size() || spec.gaits[r.gait_index] != r.gait)
      return "gait " + r.gait + " (index " + std::to_string(r.gait_index) + ") is not one of this search's";
    const auto* fixed = dynamic_cast<const IndexedSampler*>(sampler.get());
    if (!fixed) return std::nullopt;
    if (r.index >= fixed->count())
      return "index " + std::to_string(r.index) + " is outside this search (" +
             std::to_string(fixed->count()) + " runs)";
    const Candidate c = fixed->at(r.index);
    const std::string id = run_id(scenario_for(spec, (*bases)[c.gait_index], c));
    if (id != r.run_id)
      return "run " + r.run_id + " at index " + std::to_string(r.index) + " is not this search's (it gives " +
             id + ")";
    return std::nullopt;
  };
}

}  // namespace gaitsweep::search
