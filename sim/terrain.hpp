#pragma once
// Static geometry on top of the flat ground: the framework's random boxes, walls, steps.

#include <vector>

#include <Eigen/Core>

namespace gaitsweep::sim {

/// A static box resting in the world.
struct TerrainBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();        ///< world position [m]
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  ///< [m], each > 0
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();           ///< roll, pitch, yaw [rad]
  bool operator==(const TerrainBox&) const = default;
};

/// Flat ground (top face at z = 0, the framework's 200 x 200 m plane at x = 80) plus optional boxes.
struct Terrain {
  std::vector<TerrainBox> boxes;
  bool operator==(const Terrain&) const = default;
};

}  // namespace gaitsweep::sim
