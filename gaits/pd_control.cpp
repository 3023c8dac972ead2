#include "gaits/pd_control.hpp"

namespace gaitsweep::gaits {

JointGains simplified_joint_gains(double G_p, double G_d) {
  return {Eigen::Vector3d(2 * G_p, G_p, G_p), Eigen::Vector3d(G_d, G_d / 4, G_d / 4)};
}

CartesianGains simplified_cartesian_gains(double G_p, double G_d) {
  return {Eigen::Vector3d::Constant(2 * G_p), Eigen::Vector3d::Constant(G_d)};
}

Eigen::Vector3d joint_pd(const JointGains& g, const Eigen::Vector3d& q_d, const Eigen::Vector3d& q,
                         const Eigen::Vector3d& q_dot_d, const Eigen::Vector3d& q_dot) {
  return g.kp.cwiseProduct(q_d - q) + g.kd.cwiseProduct(q_dot_d - q_dot);
}

Eigen::Vector3d cartesian_pd(const CartesianGains& g, const Eigen::Matrix3d& J, const Eigen::Vector3d& p_d,
                             const Eigen::Vector3d& p, const Eigen::Vector3d& v_d, const Eigen::Vector3d& v) {
  return J.transpose() * (g.kp.cwiseProduct(p_d - p) + g.kd.cwiseProduct(v_d - v));
}

}  // namespace gaitsweep::gaits
