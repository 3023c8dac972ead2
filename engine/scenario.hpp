#pragma once
// A scenario: everything one run needs besides the robot model — the gait parameters, the world, how long,
// which seed, and how the run is scored.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gaits/gait_params.hpp"
#include "gaits/gait_schedule.hpp"
#include "sim/world_config.hpp"
#include "sim/world_factory.hpp"

namespace gaitsweep::engine {

enum class TerrainKind { flat, boxes };
/// The terrains' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 2> enum_names(TerrainKind) {
  return {"flat", "boxes"};
}

/// Eq. 16-17 weights. w_fb applies only to gaits with synchronised legs (zero for walk, gallop and custom,
/// eq. 17).
struct ObjectiveWeights {
  double w_bv = 50.0;  ///< base velocity weight
  double w_fw = 50.0;  ///< forward displacement weight
  double w_fb = 1e-3;  ///< foot-synchrony counter weight
};

/// The constants of eq. 27. The seed uses m = 12 kg and g = 9.81; the model weighs 12.454 kg under g = 9.8.
struct CotConstants {
  double mass = 12.0;  ///< [kg]
  double g = 9.81;     ///< [m/s^2]
};

/// A lateral push: an impulse on the trunk's centre of mass along world y, spread evenly over `duration`
/// from `time` on (a force of impulse / duration). Zero impulse: no push.
struct Push {
  double impulse = 0.0;   ///< [N s], + pushes towards the robot's start-left (world +y)
  double time = 2.0;      ///< [s] after t = 0
  double duration = 0.1;  ///< [s]
};

/// Every field of a scenario is declared once, with its JSON key, type, unit, range, help text and
/// command-line flag, in engine/scenario_fields.cpp; JSON reading and writing, validation and `gaitsweep
/// run`'s flags come from that table. Adding a field: a member here, a row there, its test.
struct Scenario {
  std::string preset = "trot";  ///< the preset the parameters started from (informational)
  gaits::GaitParams params;     ///< what the controller runs
  /// Gait transitions on command (gaits/gait_schedule.hpp); empty: `params` throughout. With a schedule,
  /// `params` are its first segment's.
  gaits::GaitSchedule schedule;
  sim::Backend backend = sim::Backend::bullet;
  TerrainKind terrain = TerrainKind::flat;
  double payload_mass = 0.0;  ///< [kg], 0..20, at an offset drawn from the seed within ±(0.15, 0.05, 0.05) m
  double ground_friction = 1.0;  ///< [-]
  double box_height = 0.04;      ///< the box field's tallest box [m]; heights are uniform in [h/8, h]
  Push push;
  int solver_iterations = 300;
  double duration = 10.0;  ///< simulated seconds after the 1 s settling [s]
  /// Times [s], increasing, in (0, duration], at which the run restores its world from its own snapshot: from
  /// there its physics depends on the state alone (no contact cache carried over), so a run of the same
  /// scenario with a longer duration can continue from this one's state there instead of re-simulating it
  /// (engine/continuation_store.hpp). One at the duration keeps the end state for such a run. Successive
  /// halving sets its rungs' durations; empty elsewhere.
  std::vector<double> checkpoints;
  double dt = 0.001;       ///< [s]
  std::uint64_t seed = 0;  ///< CPG initial amplitudes, terrain and payload draws
  /// Replicate k > 0 of a search point: the CPG's initial amplitudes come from an independent stream
  /// (derive_seed(derive_seed(seed, 0), k)); the world's draws stay those of `seed`. 0: the seed's own start.
  std::uint64_t replicate = 0;
  bool stop_on_fall = false;       ///< end the run when eq. 18 fires (the objective is then exactly 0)
  bool merge_fixed_links = false;  ///< simulate the merged model (faster; not PyBullet's link layout)
  ObjectiveWeights objective;
  CotConstants cot;
};

/// Throws ConfigError naming the first invalid field, its value and what is accepted (the gait parameters
/// first, then every scenario field in table order, then whether this build has the backend).
void validate(const Scenario& s);
/// Throws ConfigError when the scenario's push does not end before its run does (a push that never comes).
/// Not part of validate: a halving rung or a continued run's prefix legitimately ends before a later push.
/// The commands check it on the run a user states (run, a search's base and corners, an envelope).
void require_push_within_run(const Scenario& s);
/// The scenario, validated (for member initialisers): throws as validate() does.
[[nodiscard]] inline const Scenario& validated(const Scenario& s) {
  validate(s);
  return s;
}

/// The world a scenario runs in: the framework's settings plus terrain, payload and friction from the
/// scenario.
[[nodiscard]] sim::WorldConfig world_config(const Scenario& s);

}  // namespace gaitsweep::engine
