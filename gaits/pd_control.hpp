#pragma once
// The seed's three trackers for one leg: joint PD (eq. 13), Cartesian PD through J^T (eq. 14), both (eq. 15).

#include <Eigen/Core>

namespace gaitsweep::gaits {

struct JointGains {
  Eigen::Vector3d kp = Eigen::Vector3d::Zero();  ///< per joint (hip, thigh, calf) [N m/rad]
  Eigen::Vector3d kd = Eigen::Vector3d::Zero();  ///< [N m s/rad]
};

struct CartesianGains {
  Eigen::Vector3d kp = Eigen::Vector3d::Zero();  ///< diagonal of K_p,Cartesian [N/m]
  Eigen::Vector3d kd = Eigen::Vector3d::Zero();  ///< diagonal of K_d,Cartesian [N s/m]
};

/// Section II.C.1 simplification: K_p = [2G_p, G_p, G_p], K_d = [G_d, G_d/4, G_d/4].
[[nodiscard]] JointGains simplified_joint_gains(double G_p, double G_d);
/// Section II.C.1 simplification: K_p = 2 G_p I, K_d = G_d I.
[[nodiscard]] CartesianGains simplified_cartesian_gains(double G_p, double G_d);

/// Eq. 13: tau = K_p * (q_d - q) + K_d * (q_dot_d - q_dot), element-wise.
[[nodiscard]] Eigen::Vector3d joint_pd(const JointGains& g, const Eigen::Vector3d& q_d,
                                       const Eigen::Vector3d& q, const Eigen::Vector3d& q_dot_d,
                                       const Eigen::Vector3d& q_dot);

/// Eq. 14: tau = J^T [K_p (p_d - p) + K_d (v_d - v)].
[[nodiscard]] Eigen::Vector3d cartesian_pd(const CartesianGains& g, const Eigen::Matrix3d& J,
                                           const Eigen::Vector3d& p_d, const Eigen::Vector3d& p,
                                           const Eigen::Vector3d& v_d, const Eigen::Vector3d& v);

}  // namespace gaitsweep::gaits
