#include "engine/scenario_json.hpp"

#include "engine/config_error.hpp"
#include "engine/params_json.hpp"
#include "engine/presets.hpp"

namespace gaitsweep::engine {

nlohmann::json to_json(const Scenario& s) {
  return {{"preset", s.preset},
          {"terrain", std::string(to_string(s.terrain))},
          {"payload", s.payload_mass},
          {"friction", s.ground_friction},
          {"iterations", s.solver_iterations},
          {"duration", s.duration},
          {"dt", s.dt},
          {"seed", s.seed},
          {"stop_on_fall", s.stop_on_fall},
          {"merge_fixed_links", s.merge_fixed_links},
          {"objective", {{"w_bv", s.objective.w_bv}, {"w_fw", s.objective.w_fw}, {"w_fb", s.objective.w_fb}}},
          {"cot", {{"mass", s.cot.mass}, {"g", s.cot.g}}},
          {"params", params_to_json(s.params)}};
}

void apply_scenario_json(Scenario& s, const nlohmann::json& o, std::string_view where) {
  const std::string at = std::string(where) + ": ";
  if (!o.is_object()) throw ConfigError(at + "a scenario must be a JSON object; got " + o.dump());
  auto number = [&](const nlohmann::json& v, const std::string& key) {
    try {
      return json_number(v, key);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(at + e.what());
    }
  };
  // A preset resets the parameters; then "params" and any flat parameter keys ("controller", "g_c", ...)
  // apply.
  if (o.contains("preset")) {
    if (!o["preset"].is_string()) throw ConfigError(at + "preset must be a string");
    s.preset = o["preset"].get<std::string>();
    try {
      s.params = preset_params(s.preset);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(at + e.what());
    }
  }
  nlohmann::json flat_params = nlohmann::json::object();
  for (const auto& [key, v] : o.items()) {
    if (key == "preset") {
      continue;
    } else if (key == "terrain") {
      if (!v.is_string()) throw ConfigError(at + "terrain must be a string (flat or boxes)");
      try {
        s.terrain = terrain_from_string(v.get<std::string>());
      } catch (const std::invalid_argument& e) {
        throw ConfigError(at + e.what());
      }
    } else if (key == "payload") {
      s.payload_mass = number(v, key);
    } else if (key == "friction") {
      s.ground_friction = number(v, key);
    } else if (key == "iterations") {
      if (!v.is_number_integer()) throw ConfigError(at + "iterations must be an integer");
      s.solver_iterations = v.get<int>();
    } else if (key == "duration") {
      s.duration = number(v, key);
    } else if (key == "dt") {
      s.dt = number(v, key);
    } else if (key == "seed") {
      if (!v.is_number_integer() ||
          (v.is_number_integer() && !v.is_number_unsigned() && v.get<std::int64_t>() < 0))
        throw ConfigError(at + "seed must be a non-negative integer; got " + v.dump());
      s.seed = v.get<std::uint64_t>();
    } else if (key == "stop_on_fall") {
      if (!v.is_boolean()) throw ConfigError(at + "stop_on_fall must be true or false");
      s.stop_on_fall = v.get<bool>();
    } else if (key == "merge_fixed_links") {
      if (!v.is_boolean()) throw ConfigError(at + "merge_fixed_links must be true or false");
      s.merge_fixed_links = v.get<bool>();
    } else if (key == "objective") {
      if (!v.is_object()) throw ConfigError(at + "objective must be an object {w_bv, w_fw, w_fb}");
      for (const auto& [k, w] : v.items()) {
        if (k == "w_bv")
          s.objective.w_bv = number(w, "objective.w_bv");
        else if (k == "w_fw")
          s.objective.w_fw = number(w, "objective.w_fw");
        else if (k == "w_fb")
          s.objective.w_fb = number(w, "objective.w_fb");
        else
          throw ConfigError(at + "objective." + k + " is unknown; accepted: w_bv, w_fw, w_fb");
      }
    } else if (key == "cot") {
      if (!v.is_object()) throw ConfigError(at + "cot must be an object {mass, g}");
      for (const auto& [k, w] : v.items()) {
        if (k == "mass")
          s.cot.mass = number(w, "cot.mass");
        else if (k == "g")
          s.cot.g = number(w, "cot.g");
        else
          throw ConfigError(at + "cot." + k + " is unknown; accepted: mass, g");
      }
    } else if (key == "params") {
      apply_params_json(s.params, v, std::string(where) + " params");
    } else {
      flat_params[key] = v;
    }
  }
  try {
    apply_params_json(s.params, flat_params, where);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string(e.what()) +
                      " (scenario keys: preset, terrain, payload, friction, iterations, duration, dt, seed, "
                      "stop_on_fall, merge_fixed_links, objective, cot, params)");
  }
}

}  // namespace gaitsweep::engine
