#pragma once
// Kinematics of one A1 leg in its leg frame (a frame at the hip joint, axes parallel to the trunk):
// forward kinematics, the 3x3 Jacobian (seed eq. 12) and analytic inverse kinematics (fact sheet §4).

#include <Eigen/Core>

namespace gaitsweep::gaits {

/// Foot-sphere centre for joint angles q = (hip, thigh, calf), from the chain R_x(q0)[(0, s l1, 0) +
/// R_y(q1)((0,0,-l2)
/// + R_y(q2)(0,0,-l3))].
[[nodiscard]] Eigen::Vector3d leg_fk(const Eigen::Vector3d& q, double side_sign);

/// Eq. 12: J = dp/dq, so that v = J q_dot.
[[nodiscard]] Eigen::Matrix3d leg_jacobian(const Eigen::Vector3d& q, double side_sign);

struct LegFkJacobian {
  Eigen::Vector3d p;  ///< leg_fk(q)
  Eigen::Matrix3d J;  ///< leg_jacobian(q)
};

/// Both at once, sharing the trigonometry (the controller's per-step call).
[[nodiscard]] LegFkJacobian leg_fk_jacobian(const Eigen::Vector3d& q, double side_sign);

struct IkResult {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  bool reachable = true;  ///< false when the target was outside the workspace and clamped to its boundary
};

/// Analytic IK, knee-backward branch (q2 <= 0). A target out of reach is clamped to the workspace boundary
/// and flagged; the result is always finite.
[[nodiscard]] IkResult leg_ik(const Eigen::Vector3d& p, double side_sign);

}  // namespace gaitsweep::gaits
