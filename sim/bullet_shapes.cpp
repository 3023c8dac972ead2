#include "sim/bullet_shapes.hpp"

#include <cmath>
#include <numbers>

namespace gaitsweep::sim::detail {

std::unique_ptr<btCollisionShape> make_bullet_shape(const CollisionShape& s) {
  switch (s.kind) {
    case CollisionShape::Kind::box: {
      auto b = std::make_unique<btBoxShape>(to_bullet(Eigen::Vector3d(s.size / 2)));
      b->setMargin(kUrdfMargin);
      return b;
    }
    case CollisionShape::Kind::sphere:
      return std::make_unique<btSphereShape>(s.size.x());  // a sphere's margin is its radius
    case CollisionShape::Kind::cylinder: {
      constexpr int sides = 32;
      auto hull = std::make_unique<btConvexHullShape>();
      const double r = s.size.x(), half = s.size.y() / 2;
      for (int i = 0; i < sides; ++i) {
        const double a = 2.0 * std::numbers::pi * i / sides;
        hull->addPoint(btVector3(r * std::sin(a), r * std::cos(a), -half), false);
        hull->addPoint(btVector3(r * std::sin(a), r * std::cos(a), half), false);
      }
      hull->setMargin(kUrdfMargin);
      hull->recalcLocalAabb();
      return hull;
    }
  }
  return nullptr;
}

btTransform to_bullet(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return btTransform(
      btMatrix3x3(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
      to_bullet(Eigen::Vector3d(X.translation())));
}

}  // namespace gaitsweep::sim::detail
