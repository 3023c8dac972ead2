#pragma once
// The peer: the same A1 model (our URDF, loaded by MuJoCo's compiler with a free base and one torque motor
// per joint) on a flat plane in MuJoCo, stepped like sim::World. Built only when Debian's libmujoco-dev is
// installed; MuJoCo types stay behind this interface. Used by `gaitsweep bench --peer mujoco`.

#include <memory>
#include <optional>
#include <string_view>

#include "sim/sim_state.hpp"
#include "sim/world.hpp"
#include "sim/world_config.hpp"

namespace gaitsweep::sim {

class MujocoWorld {
 public:
  /// Compiles the URDF (MuJoCo uses the file's full inertia tensors) with dt, gravity, the start pose and the
  /// torque limit of `config`; its solver is MuJoCo's default (Newton, pyramidal cones). Throws ModelError on
  /// failure.
  MujocoWorld(std::string_view urdf_xml, const WorldConfig& config);
  ~MujocoWorld();
  MujocoWorld(const MujocoWorld&) = delete;
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  std::optional<SimFailure> settle(const Settling& settling = {});
  std::optional<SimFailure> step(const JointVector& tau);
  [[nodiscard]] const SimState& state() const;
  [[nodiscard]] static const char* version();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaitsweep::sim
