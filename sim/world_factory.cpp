#include "sim/world_factory.hpp"

#include <string>

#include "sim/bullet_world.hpp"
#include "sim/model_error.hpp"
#ifdef GAITSWEEP_HAVE_MUJOCO
#include "sim/mujoco/mujoco_world.hpp"
#endif

namespace gaitsweep::sim {

bool backend_available(Backend b) {
#ifdef GAITSWEEP_HAVE_MUJOCO
  (void)b;
  return true;
#else
  return b == Backend::bullet;
#endif
}

std::unique_ptr<PhysicsWorld> make_world(Backend backend, const A1Model& model, const WorldConfig& config) {
  switch (backend) {
    case Backend::bullet:
      return std::make_unique<BulletWorld>(model, config);
    case Backend::mujoco:
#ifdef GAITSWEEP_HAVE_MUJOCO
      return std::make_unique<MujocoWorld>(model, config);
#else
      throw ModelError(
          "backend = 'mujoco' is not built into this gaitsweep; install libmujoco-dev and rebuild (accepted "
          "here: bullet)");
#endif
  }
  throw ModelError("backend: unknown value");
}

}  // namespace gaitsweep::sim
