#pragma once
// The robot and the terrain as JSON for the pages: every link's joint frame, axis and collision shapes in
// PyBullet's link order, so a page can compute the link poses from the base pose and joint angles with the
// same kinematics as the simulation.

#include <nlohmann/json.hpp>

#include "sim/a1_model.hpp"
#include "sim/terrain.hpp"

namespace gaitsweep::reports {

/// {"links": [{name, parent, joint, origin: [x, y, z], rotation: [9, row-major], axis, shapes: [...]}, ...],
///  "motor_links": [12], "foot_links": [4]}; a shape is {kind, size, origin, rotation}.
[[nodiscard]] nlohmann::json model_json(const sim::A1Model& model);

/// [{center, half_extents, rpy}, ...]
[[nodiscard]] nlohmann::json terrain_json(const sim::Terrain& terrain);

}  // namespace gaitsweep::reports
