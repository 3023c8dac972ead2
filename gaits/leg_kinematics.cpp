#include "gaits/leg_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "gaits/legs.hpp"

namespace gaitsweep::gaits {

LegFkJacobian leg_fk_jacobian(const Eigen::Vector3d& q, double s) {
  constexpr double l1 = kHipLength, l2 = kThighLength, l3 = kCalfLength;
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  const double s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);
  const double a = l2 * c2 + l3 * c23;  // the thigh-calf chain projected on the leg's vertical
  const double b = l2 * s2 + l3 * s23;  // ... and on the leg's forward axis
  LegFkJacobian out;
  out.p = Eigen::Vector3d(-b, s * l1 * c1 + s1 * a, s * l1 * s1 - c1 * a);
  out.J << 0, -a, -l3 * c23,                           //
      -s * l1 * s1 + c1 * a, -s1 * b, -l3 * s23 * s1,  //
      s * l1 * c1 + s1 * a, c1 * b, l3 * s23 * c1;     // eq. 12
  return out;
}

Eigen::Vector3d leg_fk(const Eigen::Vector3d& q, double s) {
  return leg_fk_jacobian(q, s).p;
}

Eigen::Matrix3d leg_jacobian(const Eigen::Vector3d& q, double s) {
  return leg_fk_jacobian(q, s).J;
}

IkResult leg_ik(const Eigen::Vector3d& p, double s) {
  constexpr double l1 = kHipLength, l2 = kThighLength, l3 = kCalfLength;
  IkResult out;
  const double x = p.x(), y = p.y(), z = p.z();
  if (!p.allFinite()) {
    out.reachable = false;
    return out;
  }
  const double D = (x * x + y * y + z * z - l1 * l1 - l2 * l2 - l3 * l3) / (2 * l2 * l3);
  const double Dc = std::clamp(D, -1.0, 1.0);
  const double rho2 = y * y + z * z - l1 * l1;
  out.reachable = D == Dc && rho2 >= 0;
  const double q2 = std::atan2(-std::sqrt(1 - Dc * Dc), Dc);
  const double rho = std::sqrt(std::max(rho2, 0.0));
  const double q0 = std::atan2(z, y) + std::atan2(rho, s * l1);
  const double q1 = std::atan2(-x, rho) - std::atan2(l3 * std::sin(q2), l2 + l3 * std::cos(q2));
  // atan2(z, y) + atan2(rho, s l1) lands in (-2π, 2π); bring the hip angle to (-π, π].
  double q0w = std::remainder(q0, 2 * M_PI);
  out.q = Eigen::Vector3d(q0w, q1, q2);
  return out;
}

}  // namespace gaitsweep::gaits
