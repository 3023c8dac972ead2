#include "engine/scenario_fields.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/json_input.hpp"
#include "engine/params_json.hpp"
#include "engine/presets.hpp"
#include "engine/schedule_json.hpp"

namespace gaitsweep::engine {
namespace {

// A JSON float that is a whole number (1e3, 1000.0), as a double; empty for anything else.
std::optional<double> integral_float(const nlohmann::json& v) {
  if (!v.is_number_float()) return std::nullopt;
  const double d = v.get<double>();
  if (!std::isfinite(d) || std::trunc(d) != d) return std::nullopt;
  return d;
}

}  // namespace

using nlohmann::json;

const gaits::FieldTable<Scenario, json>& scenario_fields() {
  static const gaits::FieldTable<Scenario, json> table = {
      {.key = "preset",
       .kind = FieldKind::text,
       .help = "the gait preset the parameters start from (resets them)",
       .get = [](const Scenario& s) { return json(s.preset); },
       .set =
           [](Scenario& s, const json& v) {
             s.preset = v.get<std::string>();
             try {
               s.params = preset_params(s.preset);
             } catch (const std::invalid_argument& e) {
               throw ConfigError(e.what());
             }
           }},
      {.key = "schedule",
       .kind = FieldKind::object,
       .help =
           "gait transitions on command: {blend, segments: [{t, preset, params}]} or {blend, speed, gaits}",
       .written = [](const Scenario& s) { return !s.schedule.empty(); },
       .get = [](const Scenario& s) { return schedule_to_json(s.schedule); },
       .set =
           [](Scenario& s, const json& v) {
             s.schedule = schedule_from_json(v, s.params, "schedule");
             gaits::validate(s.schedule);
             s.params = s.schedule.segments[0].params;
           }},
      {.key = "backend",
       .kind = FieldKind::choice,
       .choices = name_list<sim::Backend>,
       .help = "physics engine: bullet (the course framework's PyBullet set-up) or mujoco",
       .cli = true,
       .written = [](const Scenario& s) { return s.backend != sim::Backend::bullet; },
       .get = [](const Scenario& s) { return json(std::string(name_of(s.backend))); },
       .set = [](Scenario& s,
                 const json& v) { s.backend = parse_enum<sim::Backend>("backend", v.get<std::string>()); }},
      {.key = "terrain",
       .kind = FieldKind::choice,
       .choices = name_list<TerrainKind>,
       .help = "flat ground, or the framework's random box field drawn from the seed",
       .cli = true,
       .get = [](const Scenario& s) { return json(std::string(name_of(s.terrain))); },
       .set = [](Scenario& s,
                 const json& v) { s.terrain = parse_enum<TerrainKind>("terrain", v.get<std::string>()); }},
      {.key = "payload",
       .unit = "kg",
       .min = 0,
       .max = 20,
       .help = "payload mass at a seeded offset on the trunk",
       .cli = true,
       .get = [](const Scenario& s) { return json(s.payload_mass); },
       .set = [](Scenario& s, const json& v) { s.payload_mass = v.get<double>(); }},
      {.key = "friction",
       .unit = "-",
       .min = 0,
       .max = 10,
       .help = "ground friction (product rule with the robot's 1.0)",
       .cli = true,
       .get = [](const Scenario& s) { return json(s.ground_friction); },
       .set = [](Scenario& s, const json& v) { s.ground_friction = v.get<double>(); }},
      {.key = "box_height",
       .unit = "m",
       .min = 0.005,
       .max = 0.3,
       .help = "the box field's tallest box; heights uniform in [box_height/8, box_height] (terrain boxes)",
       .cli = true,
       .written = [](const Scenario& s) { return s.box_height != 0.04; },
       .get = [](const Scenario& s) { return json(s.box_height); },
       .set = [](Scenario& s, const json& v) { s.box_height = v.get<double>(); }},
      {.key = "push.impulse",
       .unit = "N s",
       // 500 N s sends the 12 kg trunk off at about 40 m/s: it falls and the run ends as fallen; past
       // about 600 the trunk passes the 50 m/s blow-up check, which is a failed run, not a measurement.
       .min = -500,
       .max = 500,
       .help = "a lateral push on the trunk along world y (0: none)",
       .cli = true,
       .written = [](const Scenario& s) { return s.push.impulse != 0; },
       .get = [](const Scenario& s) { return json(s.push.impulse); },
       .set = [](Scenario& s, const json& v) { s.push.impulse = v.get<double>(); }},
      {.key = "push.time",
       .unit = "s",
       .min = 0,
       .max = 3600,
       .help = "when the push starts",
       .cli = true,
       .written = [](const Scenario& s) { return s.push.impulse != 0; },
       .get = [](const Scenario& s) { return json(s.push.time); },
       .set = [](Scenario& s, const json& v) { s.push.time = v.get<double>(); }},
      {.key = "push.duration",
       .unit = "s",
       .min = 1e-3,
       .max = 1,
       .help = "over how long the push's impulse is spread",
       .cli = true,
       .written = [](const Scenario& s) { return s.push.impulse != 0; },
       .get = [](const Scenario& s) { return json(s.push.duration); },
       .set = [](Scenario& s, const json& v) { s.push.duration = v.get<double>(); }},
      {.key = "iterations",
       .kind = FieldKind::whole,
       .min = 1,
       .max = 10000,
       .help = "solver iterations per step",
       .cli = true,
       .get = [](const Scenario& s) { return json(s.solver_iterations); },
       .set = [](Scenario& s, const json& v) { s.solver_iterations = v.get<int>(); }},
      {.key = "duration",
       .unit = "s",
       .min = 1e-3,
       .max = 3600,
       .help = "simulated seconds after the 1 s settling",
       .cli = true,
       .get = [](const Scenario& s) { return json(s.duration); },
       .set = [](Scenario& s, const json& v) { s.duration = v.get<double>(); }},
      {.key = "checkpoints",
       .kind = FieldKind::object,
       .unit = "s",
       .help = "times at which the run restores its world from its own snapshot, so a longer run can "
               "continue from there (successive halving's rungs): increasing, in (0, duration]",
       .written = [](const Scenario& s) { return !s.checkpoints.empty(); },
       .get = [](const Scenario& s) { return json(s.checkpoints); },
       .set =
           [](Scenario& s, const json& v) {
             if (!v.is_array())
               throw ConfigError("checkpoints = " + v.dump() + " is invalid; expected an array of times [s]");
             std::vector<double> times;
             for (const json& t : v) {
               if (!t.is_number() || !(t.get<double>() > (times.empty() ? 0.0 : times.back())))
                 throw ConfigError("checkpoints = " + v.dump() +
                                   " is invalid; expected increasing times > 0 [s]");
               times.push_back(t.get<double>());
             }
             s.checkpoints = std::move(times);
           }},
      {.key = "dt",
       .unit = "s",
       .min = 1e-5,
       .max = 0.01,
       .help = "time step",
       .cli = true,
       .get = [](const Scenario& s) { return json(s.dt); },
       .set = [](Scenario& s, const json& v) { s.dt = v.get<double>(); }},
      {.key = "seed",
       .kind = FieldKind::count,
       .help = "seed of the CPG start, terrain and payload draws",
       .cli = true,
       .get = [](const Scenario& s) { return json(s.seed); },
       .set = [](Scenario& s, const json& v) { s.seed = v.get<std::uint64_t>(); }},
      {.key = "replicate",
       .kind = FieldKind::count,
       .help = "replicate index: an independent CPG start for the same scenario (0: the seed's own)",
       .cli = true,
       .written = [](const Scenario& s) { return s.replicate != 0; },
       .get = [](const Scenario& s) { return json(s.replicate); },
       .set = [](Scenario& s, const json& v) { s.replicate = v.get<std::uint64_t>(); }},
      {.key = "stop_on_fall",
       .kind = FieldKind::flag,
       .help = "end the run when eq. 18 fires (objective 0)",
       .cli = true,
       .get = [](const Scenario& s) { return json(s.stop_on_fall); },
       .set = [](Scenario& s, const json& v) { s.stop_on_fall = v.get<bool>(); }},
      {.key = "merge_fixed_links",
       .kind = FieldKind::flag,
       .help = "simulate the model with fixed links merged (faster, same physics to ~3 digits)",
       .cli = true,
       .get = [](const Scenario& s) { return json(s.merge_fixed_links); },
       .set = [](Scenario& s, const json& v) { s.merge_fixed_links = v.get<bool>(); }},
      {.key = "objective.w_bv",
       .min = -1e6,
       .max = 1e6,
       .help = "eq. 16 weight of the base velocity",
       .get = [](const Scenario& s) { return json(s.objective.w_bv); },
       .set = [](Scenario& s, const json& v) { s.objective.w_bv = v.get<double>(); }},
      {.key = "objective.w_fw",
       .min = -1e6,
       .max = 1e6,
       .help = "eq. 16 weight of the forward displacement",
       .get = [](const Scenario& s) { return json(s.objective.w_fw); },
       .set = [](Scenario& s, const json& v) { s.objective.w_fw = v.get<double>(); }},
      {.key = "objective.w_fb",
       .min = -1e6,
       .max = 1e6,
       .help = "eq. 16-17 weight of the foot-synchrony counter",
       .get = [](const Scenario& s) { return json(s.objective.w_fb); },
       .set = [](Scenario& s, const json& v) { s.objective.w_fb = v.get<double>(); }},
      {.key = "cot.mass",
       .unit = "kg",
       .min = 1e-3,
       .max = 1e3,
       .help = "m of eq. 27",
       .get = [](const Scenario& s) { return json(s.cot.mass); },
       .set = [](Scenario& s, const json& v) { s.cot.mass = v.get<double>(); }},
      {.key = "cot.g",
       .unit = "m/s^2",
       .min = 1e-3,
       .max = 100,
       .help = "g of eq. 27",
       .get = [](const Scenario& s) { return json(s.cot.g); },
       .set = [](Scenario& s, const json& v) { s.cot.g = v.get<double>(); }},
  };
  return table;
}

const ScenarioField* find_scenario_field(std::string_view name) {
  return gaits::find_field(scenario_fields(), name);
}

json checked_value(const ScenarioField& f, const json& v, std::string_view where) {
  auto bad = [&](const std::string& why) -> ConfigError {
    return ConfigError(std::string(where) + ": " + std::string(f.key) + " = " + v.dump() + " " + why +
                       "; accepted: " + gaits::accepted_values(f));
  };
  switch (f.kind) {
    case FieldKind::text:
      if (!v.is_string()) throw bad("is not a string");
      return v;
    case FieldKind::object:
      return v;
    case FieldKind::choice:
      if (!v.is_string()) throw bad("is not a name");
      for (std::string_view c : f.choices())
        if (v.get<std::string>() == c) return v;
      throw bad("is unknown");
    case FieldKind::flag:
      if (!v.is_boolean()) throw bad("is not true or false");
      return v;
    case FieldKind::count: {
      if (v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0)) return v;
      // 1e3 or 1000.0 is the whole number 1000, exactly, up to 2^53; past that a float is not exact.
      const std::optional<double> d = integral_float(v);
      if (d && *d >= 0 && *d <= 0x1p53) return json(static_cast<std::uint64_t>(*d));
      if (d && *d >= 0x1p64) throw bad("is out of range");
      if (d && *d >= 0)
        throw bad("is not exact as a float (above 2^53); write it without a fraction or exponent");
      throw bad("is not a non-negative whole number");
    }
    case FieldKind::whole: {
      const std::optional<double> integral = integral_float(v);
      if (!v.is_number_integer() && !integral) throw bad("is not a whole number");
      const double d = integral                 ? *integral
                       : v.is_number_unsigned() ? static_cast<double>(v.get<std::uint64_t>())
                                                : static_cast<double>(v.get<std::int64_t>());
      if (!(d >= f.min && d <= f.max)) throw bad("is out of range");
      return json(static_cast<std::int64_t>(d));
    }
    case FieldKind::real: {
      double d = 0;
      try {
        d = json_number(v, f.key);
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
    const std::string_view name = f.key;
    const std::size_t dot = name.find('.');
    const std::string top(name.substr(0, dot));
    if (dot != std::string_view::npos && top == group) continue;
    group = dot == std::string_view::npos ? "" : top;
    keys += (keys.empty() ? "" : ", ") + top;
  }
  return keys + ", params";
}

}  // namespace gaitsweep::engine
