#pragma once
// The physics backends and the one place that builds a world by name.

#include <array>
#include <memory>
#include <string_view>
#include <vector>

#include "sim/a1_model.hpp"
#include "sim/physics_world.hpp"
#include "sim/world_config.hpp"

namespace gaitsweep::sim {

enum class Backend {
  bullet,  ///< Bullet btMultiBody, double precision, the course framework's PyBullet set-up (default)
  mujoco,  ///< MuJoCo, its default Newton solver (built when Debian's libmujoco-dev is present)
};

/// Every backend's name, built in or not, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 2> enum_names(Backend) {
  return {"bullet", "mujoco"};
}
/// Whether this build has the backend.
[[nodiscard]] bool backend_available(Backend b);

/// Builds a world of `backend`. Throws ModelError when the backend is not built in, or the model or the
/// config is invalid, or the backend cannot honour a setting of the config.
[[nodiscard]] std::unique_ptr<PhysicsWorld> make_world(Backend backend, const A1Model& model,
                                                       const WorldConfig& config);

}  // namespace gaitsweep::sim
