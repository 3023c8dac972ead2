#pragma once
// Internal to sim/: the Bullet collision shapes of the model's primitives, built as PyBullet's URDF importer
// builds them, and Eigen <-> Bullet conversions. Not part of sim's interface (it exposes Bullet types).

#include <memory>

#include <btBulletCollisionCommon.h>
#include <Eigen/Geometry>

#include "sim/a1_model.hpp"

namespace gaitsweep::sim::detail {

/// PyBullet's URDF importer margin (gUrdfDefaultCollisionMargin), for shapes and link compounds.
inline constexpr double kUrdfMargin = 0.001;

/// Box (margin 0.001, outer size kept), sphere, or a URDF cylinder as the convex hull of a 32-gon prism with
/// margin 0.001 (URDF_USE_IMPLICIT_CYLINDER is not set in the framework).
[[nodiscard]] std::unique_ptr<btCollisionShape> make_bullet_shape(const CollisionShape& s);

[[nodiscard]] btTransform to_bullet(const Eigen::Isometry3d& X);
[[nodiscard]] inline btVector3 to_bullet(const Eigen::Vector3d& v) {
  return btVector3(v.x(), v.y(), v.z());
}
[[nodiscard]] inline Eigen::Vector3d to_eigen(const btVector3& v) {
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

}  // namespace gaitsweep::sim::detail
