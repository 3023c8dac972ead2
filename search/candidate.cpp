#include "search/candidate.hpp"

#include <cstdio>

#include "engine/run_result_json.hpp"
#include "engine/scenario_fields.hpp"
#include "engine/scenario_json.hpp"
#include "gaits/gait_params.hpp"

namespace gaitsweep::search {

engine::Scenario scenario_for(const SearchSpec& spec, const engine::Scenario& gait_base, const Candidate& c) {
  engine::Scenario s = gait_base;
  for (std::size_t i = 0; i < spec.dimensions.size(); ++i) {
    const Dimension& d = spec.dimensions[i];
    if (d.scenario_field) {
      const engine::ScenarioField& f = *engine::find_scenario_field(d.name);
      f.set(s, engine::checked_value(f, d.value_json(c.values[i]), "dimension " + d.name));
    } else {
      gaits::set_param(s.params, d.name, c.values[i]);
    }
  }
  return s;
}

nlohmann::json point_json(const SearchSpec& spec, const Candidate& c) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < spec.dimensions.size(); ++i)
    j[spec.dimensions[i].name] = spec.dimensions[i].value_json(c.values[i]);
  return j;
}

std::string run_id(const engine::Scenario& scenario) {
  const std::string text = engine::to_json(scenario).dump();
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 0x100000001b3ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace gaitsweep::search
