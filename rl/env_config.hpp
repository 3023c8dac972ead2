#pragma once
// One A1 learning environment, as data: the task (which reward), the observation and action spaces, the
// policy rate, the episode, the noise and the domain randomisation. task_defaults() gives the seed's two
// tasks; set_env_field() changes one field by name (gaitsweep train --set NAME=VALUE).

#include <array>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rl/action_space.hpp"
#include "rl/observation.hpp"
#include "rl/rewards.hpp"

namespace gaitsweep::rl {

enum class Task {
  straight,  ///< III.C.1: forward on flat ground with the least energy (eq. 31), 37-D observations
  rough,     ///< III.C.2: cross the random box field at a commanded velocity (eq. 39), 73-D observations
};
/// The tasks' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 2> enum_names(Task) {
  return {"straight", "rough"};
}

/// Drawn anew for each episode from its seed.
struct DomainRandomisation {
  double friction_min = 1.0;  ///< ground friction, uniform in [min, max] [-]
  double friction_max = 1.0;
  double payload_max = 0.0;  ///< an unknown payload, uniform in [0, max] kg at a seeded place on the trunk
  bool boxes = false;        ///< the random box field (a new one each episode)
};

struct EnvConfig {
  Task task = Task::straight;
  ObservationSpace observation = ObservationSpace::base37;  ///< the seed's authors' LR_BASE
  ActionSpace action = ActionSpace::cartesian;
  TrackingGains gains;
  int action_repeat = 10;           ///< simulation steps per policy step: 100 Hz over 1 kHz
  double episode_length = 10.0;     ///< [s] of simulated time after settling; 1 000 policy steps
  double dt = 0.001;                ///< [s]
  int solver_iterations = 30;       ///< the framework's int(300 / action_repeat)
  double observation_noise = 0.01;  ///< standard deviation of the Gaussian noise on every observation
  StraightWeights straight;
  RoughWeights rough;
  DomainRandomisation randomisation;
};

/// straight: flat ground, 37-D (the authors' LR_BASE; the seed's text says 28-D: joints28), eq. 31. rough:
/// the box field, 73-D, eq. 39 at v_cmd (1, 0) m/s, friction in [0.5, 1] and a payload of up to 8 kg (the
/// framework's range).
[[nodiscard]] EnvConfig task_defaults(Task t);

/// A setting's value: a number, or a name for a field of named values (reward_energy=sampled).
using Setting = std::variant<double, std::string>;

/// Sets one field by name; throws ConfigError naming the field, the value and what is accepted.
void set_env_field(EnvConfig& c, std::string_view name, const Setting& value);
/// The names set_env_field accepts.
[[nodiscard]] std::vector<std::string> env_field_names();
/// Throws ConfigError for the first field out of range.
void validate(const EnvConfig& c);

/// A task's defaults (task: straight | rough), with the observation and action spaces named (empty: the
/// task's) and each of `fields` set by name (set_env_field), validated. ConfigError naming what is wrong.
[[nodiscard]] EnvConfig make_env_config(std::string_view task, std::string_view observation,
                                        std::string_view action,
                                        const std::map<std::string, Setting>& fields);

}  // namespace gaitsweep::rl
