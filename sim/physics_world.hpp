#pragma once
// What a run needs from a simulator, whatever the engine behind it: a world built from an A1Model and a
// WorldConfig that settles, steps with joint torques, exposes its state, and can be snapshotted and restored.
// The Bullet world (sim/bullet_world.hpp) and the MuJoCo world (sim/mujoco/) implement it; make_world
// (sim/world_factory.hpp) builds one by backend. Plain Eigen and std types only: no engine type crosses it.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/sim_state.hpp"
#include "sim/types.hpp"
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

/// What a backend is and which settings it runs with, for the records of a search.
struct PhysicsInfo {
  std::string backend;                                   ///< "bullet", "mujoco"
  std::string engine;                                    ///< e.g. "Bullet btMultiBody, double precision"
  std::string version;                                   ///< of the physics library
  std::vector<std::pair<std::string, double>> settings;  ///< solver and contact settings in effect
};

/// The full dynamic state of one world at one instant. Opaque: only the world type that took it reads it.
/// A trunk faster than this is a numerical blow-up [m/s].
inline constexpr double kExplodedSpeed = 50.0;

/// The failure a state shows after a step: non-finite joint angles or velocities, base position or velocity,
/// or a trunk faster than kExplodedSpeed ("... at t = 0.123 s"); empty for a sound state.
[[nodiscard]] std::optional<SimFailure> check_state(const SimState& s);

class WorldSnapshot {
 public:
  virtual ~WorldSnapshot() = default;
};

class PhysicsWorld {
 public:
  virtual ~PhysicsWorld() = default;
  PhysicsWorld() = default;
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Runs the settling phase, then resets simulated time to 0. Returns a failure if the state blew up.
  std::optional<SimFailure> settle(const Settling& settling = {});

  /// Clips tau to ±torque_limit, applies it for one dt step and updates state(), with the checks every
  /// backend shares: a non-finite command fails before the step, a non-finite or exploded state after it
  /// (check_state). Allocation-free unless it fails.
  std::optional<SimFailure> step(const JointVector& tau);
  /// An external force on the trunk's centre of mass, world frame [N] (a push), acting in every step from
  /// now until it is set again; restore() and reset() set it back to zero.
  virtual void set_base_force(const Eigen::Vector3d& force_world) = 0;

  [[nodiscard]] virtual const SimState& state() const = 0;
  [[nodiscard]] virtual const WorldConfig& config() const = 0;
  /// Total mass of the simulated robot, payload included [kg].
  [[nodiscard]] virtual double robot_mass() const = 0;
  [[nodiscard]] virtual PhysicsInfo info() const = 0;

  /// Everything the future of this world depends on, as of now.
  [[nodiscard]] virtual std::unique_ptr<WorldSnapshot> snapshot() const = 0;
  /// Returns to a snapshot taken from this world or from another one of the same backend built from the same
  /// model and config. Two restores of one snapshot continue identically, step for step. Throws ModelError
  /// for a snapshot of another backend.
  virtual void restore(const WorldSnapshot& snapshot) = 0;
  /// Back to the state the world was built in (before settling).
  virtual void reset() = 0;

 protected:
  /// Sets the simulated clock (settle() zeroes it).
  virtual void set_time(double t) = 0;
  /// The backend's own step: tau finite and within ±torque_limit, applied for one dt; updates state(),
  /// tau included.
  virtual void advance(const JointVector& tau) = 0;
};

}  // namespace gaitsweep::sim
