#pragma once
// One headless Bullet world holding one A1 on flat ground (plus optional terrain): the default backend. Owns
// all its Bullet objects: build one world per thread, inside the task that uses it, and share nothing
// between threads.

#include <memory>
#include <optional>

#include "sim/a1_model.hpp"
#include "sim/physics_world.hpp"
#include "sim/world_config.hpp"

namespace gaitsweep::sim {

class BulletWorld final : public PhysicsWorld {
 public:
  /// Builds the world with the robot at config.init_position, legs at config.init_leg_q.
  /// Throws ModelError when the configuration is invalid.
  BulletWorld(const A1Model& model, const WorldConfig& config);
  ~BulletWorld() override;

  void set_base_force(const Eigen::Vector3d& force_world) override;
  [[nodiscard]] const SimState& state() const override;
  [[nodiscard]] const WorldConfig& config() const override;
  [[nodiscard]] double robot_mass() const override;
  [[nodiscard]] PhysicsInfo info() const override;

  /// Body state (base pose and twist, joint angles and rates), the sensed state and the clock. Restoring it
  /// also clears the contact caches and rebuilds the broadphase in a fixed order, so that the continuation
  /// depends on the snapshot alone, not on what the world did before.
  [[nodiscard]] std::unique_ptr<WorldSnapshot> snapshot() const override;
  void restore(const WorldSnapshot& snapshot) override;
  void reset() override;

  /// Solver iterations used by the last step (needs count_solver_iterations), else -1.
  [[nodiscard]] int last_solver_iterations() const;

 protected:
  void set_time(double t) override;
  /// Allocation-free.
  void advance(const JointVector& tau) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaitsweep::sim
