#include "engine/scenario_fields.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "engine/config_error.hpp"
#include "engine/json_input.hpp"
#include "engine/params_json.hpp"
#include "engine/presets.hpp"

namespace gaitsweep::engine {
namespace {

using nlohmann::json;

std::string text_of(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

const std::vector<ScenarioField>& scenario_fields() {
  static const std::vector<ScenarioField> table = {
      {"preset",
       FieldKind::text,
       "",
       0,
       0,
       {},
       "the gait preset the parameters start from (resets them)",
       false,
       false,
       [](const Scenario& s) { return json(s.preset); },
       [](Scenario& s, const json& v) {
         s.preset = v.get<std::string>();
         try {
           s.params = preset_params(s.preset);
         } catch (const std::invalid_argument& e) {
           throw ConfigError(e.what());
         }
       }},
      {"backend",
       FieldKind::choice,
       "",
       0,
       0,
       {"bullet", "mujoco"},
       "physics engine: bullet (the course framework's PyBullet set-up) or mujoco",
       true,
       true,
       [](const Scenario& s) { return json(std::string(sim::to_string(s.backend))); },
       [](Scenario& s, const json& v) { s.backend = sim::backend_from_string(v.get<std::string>()); }},
      {"terrain",
       FieldKind::choice,
       "",
       0,
       0,
       {"flat", "boxes"},
       "flat ground, or the framework's random box field drawn from the seed",
       true,
       false,
       [](const Scenario& s) { return json(std::string(to_string(s.terrain))); },
       [](Scenario& s, const json& v) { s.terrain = terrain_from_string(v.get<std::string>()); }},
      {"payload",
       FieldKind::number,
       "kg",
       0,
       8,
       {},
       "payload mass at a seeded offset on the trunk",
       true,
       false,
       [](const Scenario& s) { return json(s.payload_mass); },
       [](Scenario& s, const json& v) { s.payload_mass = v.get<double>(); }},
      {"friction",
       FieldKind::number,
       "-",
       0,
       10,
       {},
       "ground friction (product rule with the robot's 1.0)",
       true,
       false,
       [](const Scenario& s) { return json(s.ground_friction); },
       [](Scenario& s, const json& v) { s.ground_friction = v.get<double>(); }},
      {"iterations",
       FieldKind::integer,
       "",
       1,
       10000,
       {},
       "solver iterations per step",
       true,
       false,
       [](const Scenario& s) { return json(s.solver_iterations); },
       [](Scenario& s, const json& v) { s.solver_iterations = v.get<int>(); }},
      {"duration",
       FieldKind::number,
       "s",
       1e-3,
       3600,
       {},
       "simulated seconds after the 1 s settling",
       true,
       false,
       [](const Scenario& s) { return json(s.duration); },
       [](Scenario& s, const json& v) { s.duration = v.get<double>(); }},
      {"dt",
       FieldKind::number,
       "s",
       1e-5,
       0.01,
       {},
       "time step",
       true,
       false,
       [](const Scenario& s) { return json(s.dt); },
       [](Scenario& s, const json& v) { s.dt = v.get<double>(); }},
      {"seed",
       FieldKind::count,
       "",
       0,
       0,
       {},
       "seed of the CPG start, terrain and payload draws",
       true,
       false,
       [](const Scenario& s) { return json(s.seed); },
       [](Scenario& s, const json& v) { s.seed = v.get<std::uint64_t>(); }},
      {"replicate",
       FieldKind::count,
       "",
       0,
       0,
       {},
       "replicate index: an independent CPG start for the same scenario (0: the seed's own)",
       true,
       true,
       [](const Scenario& s) { return json(s.replicate); },
       [](Scenario& s, const json& v) { s.replicate = v.get<std::uint64_t>(); }},
      {"stop_on_fall",
       FieldKind::flag,
       "",
       0,
       0,
       {},
       "end the run when eq. 18 fires (objective 0)",
       true,
       false,
       [](const Scenario& s) { return json(s.stop_on_fall); },
       [](Scenario& s, const json& v) { s.stop_on_fall = v.get<bool>(); }},
      {"merge_fixed_links",
       FieldKind::flag,
       "",
       0,
       0,
       {},
       "simulate the model with fixed links merged (faster, same physics to ~3 digits)",
       true,
       false,
       [](const Scenario& s) { return json(s.merge_fixed_links); },
       [](Scenario& s, const json& v) { s.merge_fixed_links = v.get<bool>(); }},
      {"objective.w_bv",
       FieldKind::number,
       "",
       -1e6,
       1e6,
       {},
       "eq. 16 weight of the base velocity",
       false,
       false,
       [](const Scenario& s) { return json(s.objective.w_bv); },
       [](Scenario& s, const json& v) { s.objective.w_bv = v.get<double>(); }},
      {"objective.w_fw",
       FieldKind::number,
       "",
       -1e6,
       1e6,
       {},
       "eq. 16 weight of the forward displacement",
       false,
       false,
       [](const Scenario& s) { return json(s.objective.w_fw); },
       [](Scenario& s, const json& v) { s.objective.w_fw = v.get<double>(); }},
      {"objective.w_fb",
       FieldKind::number,
       "",
       -1e6,
       1e6,
       {},
       "eq. 16-17 weight of the foot-synchrony counter",
       false,
       false,
       [](const Scenario& s) { return json(s.objective.w_fb); },
       [](Scenario& s, const json& v) { s.objective.w_fb = v.get<double>(); }},
      {"cot.mass",
       FieldKind::number,
       "kg",
       1e-3,
       1e3,
       {},
       "m of eq. 27",
       false,
       false,
       [](const Scenario& s) { return json(s.cot.mass); },
       [](Scenario& s, const json& v) { s.cot.mass = v.get<double>(); }},
      {"cot.g",
       FieldKind::number,
       "m/s^2",
       1e-3,
       100,
       {},
       "g of eq. 27",
       false,
       false,
       [](const Scenario& s) { return json(s.cot.g); },
       [](Scenario& s, const json& v) { s.cot.g = v.get<double>(); }},
  };
  return table;
}

const ScenarioField* find_scenario_field(std::string_view name) {
  for (const ScenarioField& f : scenario_fields())
    if (f.name == name) return &f;
  return nullptr;
}

std::string accepted_values(const ScenarioField& f) {
  switch (f.kind) {
    case FieldKind::text:
      return "a string";
    case FieldKind::choice: {
      std::string s;
      for (std::string_view c : f.choices) s += (s.empty() ? "" : " | ") + std::string(c);
      return s;
    }
    case FieldKind::number:
    case FieldKind::integer:
      return text_of(f.min) + " <= " + std::string(f.name) + " <= " + text_of(f.max) +
             (f.unit.empty() || f.unit == "-" ? "" : " [" + std::string(f.unit) + "]") +
             (f.kind == FieldKind::integer ? ", a whole number" : "");
    case FieldKind::count:
      return "a whole number from 0 to 18446744073709551615";
    case FieldKind::flag:
      return "true | false";
  }
  return "";
}

json checked_value(const ScenarioField& f, const json& v, std::string_view where) {
  auto bad = [&](const std::string& why) -> ConfigError {
    return ConfigError(std::string(where) + ": " + std::string(f.name) + " = " + v.dump() + " " + why +
                       "; accepted: " + accepted_values(f));
  };
  switch (f.kind) {
    case FieldKind::text:
      if (!v.is_string()) throw bad("is not a string");
      return v;
    case FieldKind::choice:
      if (!v.is_string()) throw bad("is not a name");
      for (std::string_view c : f.choices)
        if (v.get<std::string>() == c) return v;
      throw bad("is unknown");
    case FieldKind::flag:
      if (!v.is_boolean()) throw bad("is not true or false");
      return v;
    case FieldKind::count:
      if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
        throw bad("is not a non-negative whole number");
      return v;
    case FieldKind::integer: {
      if (!v.is_number_integer()) throw bad("is not a whole number");
      const double d = v.is_number_unsigned() ? static_cast<double>(v.get<std::uint64_t>())
                                              : static_cast<double>(v.get<std::int64_t>());
      if (!(d >= f.min && d <= f.max)) throw bad("is out of range");
      return json(static_cast<std::int64_t>(d));
    }
    case FieldKind::number: {
      double d = 0;
      try {
        d = json_number(v, f.name);
      } catch (const std::invalid_argument&) {
        throw bad("is not a number");
      }
      if (!std::isfinite(d)) throw bad("is not finite");
      return json(d);
    }
  }
  throw bad("has an unknown type");
}

json value_from_text(const ScenarioField& f, const std::string& text) {
  if (f.kind == FieldKind::text || f.kind == FieldKind::choice) return json(text);
  if (f.kind == FieldKind::flag && (text == "true" || text == "false")) return json(text == "true");
  return try_parse_json(text).value_or(json(text));
}

std::string accepted_scenario_keys() {
  std::string keys;
  std::string group;
  for (const ScenarioField& f : scenario_fields()) {
    const std::string_view name = f.name;
    const std::size_t dot = name.find('.');
    const std::string top(name.substr(0, dot));
    if (dot != std::string_view::npos && top == group) continue;
    group = dot == std::string_view::npos ? "" : top;
    keys += (keys.empty() ? "" : ", ") + top;
  }
  return keys + ", params";
}

}  // namespace gaitsweep::engine
