#include "sim/world_config.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "sim/model_error.hpp"

namespace gaitsweep::sim {

void validate(const WorldConfig& c) {
  auto fail = [](const std::string& field, double v, const std::string& accepted) {
    std::ostringstream s;
    s << "world: " << field << " = " << v << " is invalid; expected " << accepted;
    throw ModelError(s.str());
  };
  if (!(c.dt > 0) || !std::isfinite(c.dt)) fail("dt", c.dt, "0 < dt [s]");
  if (!std::isfinite(c.gravity)) fail("gravity", c.gravity, "a finite value [m/s^2]");
  if (c.solver.iterations < 1) fail("solver.iterations", c.solver.iterations, ">= 1");
  if (!(c.solver.residual_threshold >= 0))
    fail("solver.residual_threshold", c.solver.residual_threshold, ">= 0");
  if (!(c.robot_friction >= 0) || !std::isfinite(c.robot_friction))
    fail("robot_friction", c.robot_friction, ">= 0");
  if (!(c.ground_friction >= 0) || !std::isfinite(c.ground_friction))
    fail("ground_friction", c.ground_friction, ">= 0");
  if (!(c.torque_limit > 0)) fail("torque_limit", c.torque_limit, "> 0 [N m]");
  if (!(c.max_coordinate_velocity > 0)) fail("max_coordinate_velocity", c.max_coordinate_velocity, "> 0");
  if (!(c.payload.mass >= 0) || c.payload.mass > 100)
    fail("payload.mass", c.payload.mass, "0 <= mass <= 100 [kg]");
  for (const TerrainBox& b : c.terrain.boxes)
    if (!((b.half_extents.array() > 0).all()) || !b.center.allFinite() || !b.rpy.allFinite())
      throw ModelError("world: terrain box with non-positive size or non-finite pose");
}

}  // namespace gaitsweep::sim
