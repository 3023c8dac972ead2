#include "rl/env_config.hpp"

#include <cmath>

#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "gaits/field.hpp"

namespace gaitsweep::rl {
namespace {

using gaits::FieldKind;

// The fields of a config (gaits/field.hpp); those with .cli are what `--set` reaches. w_f is the fall
// weight of whichever task the config is.
const gaits::FieldTable<EnvConfig, double>& env_fields() {
  static const gaits::FieldTable<EnvConfig, double> table = {
      {.key = "w_b",
       .min = 0,
       .max = 1e6,
       .help = "eq. 31 weight of the forward progress",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.straight.w_b; },
       .set = [](EnvConfig& c, double v) { c.straight.w_b = v; }},
      {.key = "w_e",
       .min = 0,
       .max = 1e6,
       .help = "eq. 31 weight of the energy",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.straight.w_e; },
       .set = [](EnvConfig& c, double v) { c.straight.w_e = v; }},
      {.key = "w_f",
       .min = 0,
       .max = 1e6,
       .help = "eq. 31 / 39 weight of a fall",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.task == Task::straight ? c.straight.w_f : c.rough.w_f; },
       .set = [](EnvConfig& c, double v) { (c.task == Task::straight ? c.straight.w_f : c.rough.w_f) = v; }},
      {.key = "v_max",
       .unit = "m/s",
       .min = 0.01,
       .max = 100,
       .help = "eq. 28 speed cap",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.straight.v_max; },
       .set = [](EnvConfig& c, double v) { c.straight.v_max = v; }},
      {.key = "reward_energy",
       .kind = FieldKind::choice,
       .choices = engine::name_list<EnergyReward>,
       .help = "eq. 29's energy: sampled on each policy step's last simulation step x dt (the seed's "
               "authors), or the integral over its simulation steps",
       .cli = true,
       .get = [](const EnvConfig& c) { return static_cast<double>(c.straight.energy); },
       .set = [](EnvConfig& c,
                 double v) { c.straight.energy = static_cast<EnergyReward>(static_cast<int>(v)); }},
      {.key = "w_lv",
       .min = 0,
       .max = 1e6,
       .help = "eq. 39 weight of the direction",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.rough.w_lv; },
       .set = [](EnvConfig& c, double v) { c.rough.w_lv = v; }},
      {.key = "w_bs",
       .min = 0,
       .max = 1e6,
       .help = "eq. 39 weight of the stabilisation",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.rough.w_bs; },
       .set = [](EnvConfig& c, double v) { c.rough.w_bs = v; }},
      {.key = "w_adv",
       .min = 0,
       .max = 1e6,
       .help = "eq. 39 weight of the advancement",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.rough.w_adv; },
       .set = [](EnvConfig& c, double v) { c.rough.w_adv = v; }},
      {.key = "w_hb",
       .min = 0,
       .max = 1e6,
       .help = "eq. 39 weight of the base height",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.rough.w_hb; },
       .set = [](EnvConfig& c, double v) { c.rough.w_hb = v; }},
      {.key = "v_cmd_x",
       .unit = "m/s",
       .min = -5,
       .max = 5,
       .help = "commanded velocity, x",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.rough.v_cmd.x(); },
       .set = [](EnvConfig& c, double v) { c.rough.v_cmd.x() = v; }},
      {.key = "v_cmd_y",
       .unit = "m/s",
       .min = -5,
       .max = 5,
       .help = "commanded velocity, y",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.rough.v_cmd.y(); },
       .set = [](EnvConfig& c, double v) { c.rough.v_cmd.y() = v; }},
      {.key = "friction_min",
       .min = 0.05,
       .max = 10,
       .help = "lowest ground friction drawn",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.randomisation.friction_min; },
       .set = [](EnvConfig& c, double v) { c.randomisation.friction_min = v; }},
      {.key = "friction_max",
       .min = 0.05,
       .max = 10,
       .help = "highest ground friction drawn",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.randomisation.friction_max; },
       .set = [](EnvConfig& c, double v) { c.randomisation.friction_max = v; }},
      {.key = "payload_max",
       .unit = "kg",
       .min = 0,
       .max = 8,
       .help = "heaviest payload drawn",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.randomisation.payload_max; },
       .set = [](EnvConfig& c, double v) { c.randomisation.payload_max = v; }},
      {.key = "observation_noise",
       .min = 0,
       .max = 1,
       .help = "standard deviation of the observation noise",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.observation_noise; },
       .set = [](EnvConfig& c, double v) { c.observation_noise = v; }},
      {.key = "episode_length",
       .unit = "s",
       .min = 0.01,
       .max = 600,
       .help = "simulated seconds per episode",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.episode_length; },
       .set = [](EnvConfig& c, double v) { c.episode_length = v; }},
      {.key = "boxes",
       .kind = FieldKind::flag,
       .help = "the random box field, a new one each episode (0 or 1)",
       .cli = true,
       .get = [](const EnvConfig& c) { return c.randomisation.boxes ? 1.0 : 0.0; },
       .set = [](EnvConfig& c, double v) { c.randomisation.boxes = v == 1.0; }},
      {.key = "action_repeat",
       .kind = FieldKind::whole,
       .min = 1,
       .max = 1000,
       .help = "simulation steps per policy step",
       .get = gaits::read_member<&EnvConfig::action_repeat>,
       .set = gaits::write_member<&EnvConfig::action_repeat>},
      {.key = "solver_iterations",
       .kind = FieldKind::whole,
       .min = 1,
       .max = 10000,
       .help = "solver iterations per simulation step",
       .get = gaits::read_member<&EnvConfig::solver_iterations>,
       .set = gaits::write_member<&EnvConfig::solver_iterations>},
  };
  return table;
}

std::string str(double v) {
  return gaits::out_of_range_value(v);
}

}  // namespace

EnvConfig task_defaults(Task t) {
  EnvConfig c;
  c.task = t;
  if (t == Task::rough) {
    c.observation = ObservationSpace::full73;
    c.randomisation = DomainRandomisation{0.5, 1.0, 8.0, true};
  }
  return c;
}

std::vector<std::string> env_field_names() {
  std::vector<std::string> n;
  for (const auto& f : env_fields())
    if (f.cli) n.emplace_back(f.key);
  return n;
}

void set_env_field(EnvConfig& c, std::string_view name, const Setting& value) {
  const auto* f = gaits::find_field(env_fields(), name);
  if (!f || !f->cli) {
    std::string accepted;
    for (const std::string& n : env_field_names()) accepted.append(accepted.empty() ? "" : ", ").append(n);
    throw engine::ConfigError("env: '" + std::string(name) + "' is no field; accepted: " + accepted);
  }
  if (const auto* text = std::get_if<std::string>(&value))
    gaits::set_field_named("env", env_fields(), c, name, *text);
  else
    gaits::set_field("env", env_fields(), c, name, std::get<double>(value));
}

void validate(const EnvConfig& c) {
  gaits::validate_fields("env", env_fields(), c);
  if (c.randomisation.friction_min > c.randomisation.friction_max)
    throw engine::ConfigError("env: friction_min = " + str(c.randomisation.friction_min) +
                              " exceeds friction_max = " + str(c.randomisation.friction_max) +
                              "; accepted: friction_min <= friction_max");
}

EnvConfig make_env_config(std::string_view task, std::string_view observation, std::string_view action,
                          const std::map<std::string, Setting>& fields) {
  EnvConfig c = task_defaults(engine::parse_enum<Task>("task", task));
  if (!observation.empty()) c.observation = engine::parse_enum<ObservationSpace>("observation", observation);
  if (!action.empty()) c.action = engine::parse_enum<ActionSpace>("action", action);
  for (const auto& [name, value] : fields) set_env_field(c, name, value);
  validate(c);
  return c;
}

}  // namespace gaitsweep::rl
