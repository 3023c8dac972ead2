#include "engine/scenario_json.hpp"

#include "engine/config_error.hpp"
#include "engine/params_json.hpp"
#include "engine/scenario_fields.hpp"

namespace gaitsweep::engine {
namespace {

// "objective.w_bv" -> j["objective"]["w_bv"].
nlohmann::json& slot(nlohmann::json& j, std::string_view name) {
  const std::size_t dot = name.find('.');
  if (dot == std::string_view::npos) return j[std::string(name)];
  return j[std::string(name.substr(0, dot))][std::string(name.substr(dot + 1))];
}

bool is_group(std::string_view key) {
  for (const ScenarioField& f : scenario_fields())
    if (f.key.size() > key.size() && f.key.substr(0, key.size()) == key && f.key[key.size()] == '.')
      return true;
  return false;
}

std::string group_keys(std::string_view group) {
  std::string keys;
  for (const ScenarioField& f : scenario_fields())
    if (f.key.size() > group.size() && f.key.substr(0, group.size()) == group && f.key[group.size()] == '.')
      keys += (keys.empty() ? "" : ", ") + std::string(f.key.substr(group.size() + 1));
  return keys;
}

}  // namespace

nlohmann::json to_json(const Scenario& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const ScenarioField& f : scenario_fields())
    if (!f.written || f.written(s)) slot(j, f.key) = f.get(s);
  j["params"] = params_to_json(s.params);
  return j;
}

void apply_scenario_json(Scenario& s, const nlohmann::json& o, std::string_view where) {
  const std::string at = std::string(where) + ": ";
  if (!o.is_object()) throw ConfigError(at + "a scenario must be a JSON object; got " + o.dump());
  auto apply = [&](const ScenarioField& f, const nlohmann::json& v) { f.set(s, checked_value(f, v, where)); };
  // A preset resets the parameters; then "params" and any flat parameter keys ("controller", "g_c", ...)
  // apply.
  if (o.contains("preset")) apply(*find_scenario_field("preset"), o["preset"]);
  nlohmann::json flat_params = nlohmann::json::object();
  for (const auto& [key, v] : o.items()) {
    if (key == "preset" || key == "schedule") continue;
    if (key == "params") {
      apply_params_json(s.params, v, std::string(where) + " params");
    } else if (const ScenarioField* f = find_scenario_field(key)) {
      apply(*f, v);
    } else if (is_group(key)) {
      if (!v.is_object()) throw ConfigError(at + key + " must be an object {" + group_keys(key) + "}");
      for (const auto& [k, w] : v.items()) {
        const ScenarioField* g = find_scenario_field(key + "." + k);
        if (!g) throw ConfigError(at + key + "." + k + " is unknown; accepted: " + group_keys(key));
        apply(*g, w);
      }
    } else {
      flat_params[key] = v;
    }
  }
  try {
    apply_params_json(s.params, flat_params, where);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string(e.what()) + " (scenario keys: " + accepted_scenario_keys() + ")");
  }
  // Last: a schedule's first segment without a preset starts from the parameters set above.
  if (o.contains("schedule")) apply(*find_scenario_field("schedule"), o["schedule"]);
}

}  // namespace gaitsweep::engine
