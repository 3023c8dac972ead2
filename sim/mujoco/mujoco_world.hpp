#pragma once
// The MuJoCo backend: the same A1Model (fixed links merged: MuJoCo needs no welded bodies) written as MJCF
// with a free base, one torque motor per joint, the ground, the terrain boxes and the payload, stepped like
// the Bullet world. Internal to sim/: build it through make_world (sim/world_factory.hpp). Built only when
// Debian's libmujoco-dev is installed; MuJoCo types stay in the .cpp.

#include <memory>
#include <optional>
#include <string>

#include "sim/a1_model.hpp"
#include "sim/physics_world.hpp"
#include "sim/world_config.hpp"

namespace gaitsweep::sim {

class MujocoWorld final : public PhysicsWorld {
 public:
  /// Throws ModelError when the model or config is invalid or MuJoCo's compiler refuses the model.
  MujocoWorld(const A1Model& model, const WorldConfig& config);
  ~MujocoWorld() override;

  void set_base_force(const Eigen::Vector3d& force_world) override;
  [[nodiscard]] const SimState& state() const override;
  [[nodiscard]] const WorldConfig& config() const override;
  [[nodiscard]] double robot_mass() const override;
  [[nodiscard]] PhysicsInfo info() const override;
  /// qpos, qvel, the solver's warm start, controls and the sensed state: MuJoCo's whole history.
  [[nodiscard]] std::unique_ptr<WorldSnapshot> snapshot() const override;
  void restore(const WorldSnapshot& snapshot) override;
  void reset() override;

  /// The MJCF text the world was compiled from.
  [[nodiscard]] const std::string& mjcf() const;

 protected:
  void set_time(double t) override;
  void advance(const JointVector& tau) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaitsweep::sim
