#pragma once
// One headless Bullet world holding one A1 on flat ground (plus optional terrain). Owns all its Bullet
// objects: build one World per run, inside the task that uses it, and share nothing between threads.

#include <memory>
#include <optional>
#include <string>

#include "sim/a1_model.hpp"
#include "sim/sim_state.hpp"
#include "sim/world_config.hpp"

namespace gaitsweep::sim {

/// Why a simulation could not go on.
struct SimFailure {
  std::string reason;  ///< e.g. "non-finite joint velocity at t = 3.412 s"
};

/// The framework's settling phase: joint PD towards the start pose, not counted as simulated time.
struct Settling {
  double kp = 55.0;  ///< [N m/rad]
  double kd = 0.8;   ///< [N m s/rad]
  int steps = 1000;  ///< 1 s at dt = 1 ms
};

/// The framework's motor-model PD towards the start pose (fact sheet §4.1): kp (q0 - q) - kd q_dot, before
/// the clip. The settling phase and the standing benchmarks hold the robot with it.
[[nodiscard]] JointVector settling_torque(const Settling& settling, const WorldConfig& config,
                                          const SimState& state);

class World {
 public:
  /// Builds the world with the robot at config.init_position, legs at config.init_leg_q.
  /// Throws ModelError when the configuration is invalid.
  World(const A1Model& model, const WorldConfig& config);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Runs the settling phase, then resets simulated time to 0. Returns a failure if the state blew up.
  std::optional<SimFailure> settle(const Settling& settling = {});

  /// Clips tau to ±torque_limit, applies it for one dt step and updates state(). Allocation-free.
  std::optional<SimFailure> step(const JointVector& tau);

  [[nodiscard]] const SimState& state() const;
  [[nodiscard]] const WorldConfig& config() const;
  /// Solver iterations used by the last step (needs count_solver_iterations), else -1.
  [[nodiscard]] int last_solver_iterations() const;
  /// Total mass of the simulated robot, payload included [kg].
  [[nodiscard]] double robot_mass() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaitsweep::sim
