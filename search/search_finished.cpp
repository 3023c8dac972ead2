#include "search/search_finished.hpp"

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/records/results_log.hpp"
#include "search/candidate.hpp"
#include "search/record_filter.hpp"
#include "search/sampler.hpp"

namespace gaitsweep::search {

bool search_finished(const SearchSpec& spec, const std::filesystem::path& log) {
  std::unordered_map<std::string, engine::RunRecord> logged;
  const engine::RecordFilter filter = record_filter(spec);
  (void)engine::for_each_record(log, [&](const engine::RunRecord& r) {
    if (!filter(r)) logged.emplace(r.run_id, r);
  });
  std::vector<engine::Scenario> bases;
  std::vector<std::optional<engine::Scenario>> incumbents;
  for (std::size_t g = 0; g < spec.gaits.size(); ++g) {
    bases.push_back(base_scenario(spec, g));
    incumbents.push_back(incumbent_scenario(spec, g));
  }
  const std::unique_ptr<Sampler> sampler = make_sampler(spec);
  // Every ask is told at once, so an empty ask means the sampler is done or waits for nothing it can get.
  while (const std::optional<Candidate> c = sampler->ask()) {
    const std::size_t g = c->gait_index;
    if (c->incumbent && !incumbents.at(g)) return false;
    const engine::Scenario s = scenario_for(spec, c->incumbent ? *incumbents[g] : bases.at(g), *c);
    auto it = logged.find(c->incumbent ? incumbent_run_id(s) : run_id(s));
    if (it == logged.end() && c->incumbent)
      it = logged.find(run_id(s));  // a folder of before, see candidate.hpp
    if (it == logged.end()) return false;
    sampler->tell(*c, it->second);
  }
  return sampler->exhausted();
}

}  // namespace gaitsweep::search
