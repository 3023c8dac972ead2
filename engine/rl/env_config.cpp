#include "engine/rl/env_config.hpp"

#include <cmath>
#include <functional>
#include <sstream>

#include "engine/config_error.hpp"

namespace gaitsweep::engine::rl {
namespace {

struct Field {
  const char* name;
  double lo, hi;
  std::function<double&(EnvConfig&)> at;
};

const std::vector<Field>& fields() {
  static const std::vector<Field> f = {
      {"w_b", 0, 1e6, [](EnvConfig& c) -> double& { return c.straight.w_b; }},
      {"w_e", 0, 1e6, [](EnvConfig& c) -> double& { return c.straight.w_e; }},
      {"w_f", 0, 1e6,
       [](EnvConfig& c) -> double& { return c.task == Task::straight ? c.straight.w_f : c.rough.w_f; }},
      {"v_max", 0.01, 100, [](EnvConfig& c) -> double& { return c.straight.v_max; }},
      {"w_lv", 0, 1e6, [](EnvConfig& c) -> double& { return c.rough.w_lv; }},
      {"w_bs", 0, 1e6, [](EnvConfig& c) -> double& { return c.rough.w_bs; }},
      {"w_adv", 0, 1e6, [](EnvConfig& c) -> double& { return c.rough.w_adv; }},
      {"w_hb", 0, 1e6, [](EnvConfig& c) -> double& { return c.rough.w_hb; }},
      {"v_cmd_x", -5, 5, [](EnvConfig& c) -> double& { return c.rough.v_cmd.x(); }},
      {"v_cmd_y", -5, 5, [](EnvConfig& c) -> double& { return c.rough.v_cmd.y(); }},
      {"friction_min", 0.05, 10, [](EnvConfig& c) -> double& { return c.randomisation.friction_min; }},
      {"friction_max", 0.05, 10, [](EnvConfig& c) -> double& { return c.randomisation.friction_max; }},
      {"payload_max", 0, 8, [](EnvConfig& c) -> double& { return c.randomisation.payload_max; }},
      {"observation_noise", 0, 1, [](EnvConfig& c) -> double& { return c.observation_noise; }},
      {"episode_length", 0.01, 600, [](EnvConfig& c) -> double& { return c.episode_length; }},
  };
  return f;
}

std::string str(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

void require_in(const char* name, double v, double lo, double hi) {
  if (!(std::isfinite(v) && v >= lo && v <= hi))
    throw ConfigError(std::string("env: ") + name + " = " + str(v) +
                      " is out of range; accepted: " + str(lo) + " .. " + str(hi));
}

}  // namespace

std::string_view to_string(Task t) {
  return t == Task::straight ? "straight" : "rough";
}

Task task_from_string(std::string_view name) {
  if (name == "straight") return Task::straight;
  if (name == "rough") return Task::rough;
  throw ConfigError("task = \"" + std::string(name) + "\" is unknown; accepted: straight, rough");
}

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
  for (const Field& f : fields()) n.emplace_back(f.name);
  n.emplace_back("boxes");
  return n;
}

void set_env_field(EnvConfig& c, std::string_view name, double value) {
  if (name == "boxes") {
    if (value != 0.0 && value != 1.0)
      throw ConfigError("env: boxes = " + str(value) + " is not accepted; accepted: 0 (flat), 1 (box field)");
    c.randomisation.boxes = value == 1.0;
    return;
  }
  for (const Field& f : fields())
    if (name == f.name) {
      require_in(f.name, value, f.lo, f.hi);
      f.at(c) = value;
      return;
    }
  std::string accepted;
  for (const std::string& n : env_field_names()) accepted.append(accepted.empty() ? "" : ", ").append(n);
  throw ConfigError("env: \"" + std::string(name) + "\" is no field; accepted: " + accepted);
}

void validate(const EnvConfig& c) {
  EnvConfig copy = c;
  for (const Field& f : fields()) require_in(f.name, f.at(copy), f.lo, f.hi);
  if (c.randomisation.friction_min > c.randomisation.friction_max)
    throw ConfigError("env: friction_min = " + str(c.randomisation.friction_min) +
                      " exceeds friction_max = " + str(c.randomisation.friction_max) +
                      "; accepted: friction_min <= friction_max");
  if (c.action_repeat < 1 || c.action_repeat > 1000)
    throw ConfigError("env: action_repeat = " + std::to_string(c.action_repeat) +
                      " is out of range; accepted: 1 .. 1000");
  if (c.solver_iterations < 1 || c.solver_iterations > 10000)
    throw ConfigError("env: solver_iterations = " + std::to_string(c.solver_iterations) +
                      " is out of range; accepted: 1 .. 10000");
}

}  // namespace gaitsweep::engine::rl
