#include "gaits/vmc.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "gaits/gait.hpp"

namespace gaitsweep::gaits {

Eigen::Matrix<double, 3, 4> vmc_h_points() {
  Eigen::Matrix<double, 3, 4> H;
  H << 1, 1, -1, -1,  //
      -1, 1, -1, 1,   //
      0, 0, 0, 0;
  return H;
}

PerLeg<Eigen::Vector3d> vmc_attitude_forces(const Eigen::Matrix3d& R_world_base, double k_att) {
  return vmc_attitude_forces(R_world_base, k_att, Eigen::Vector3d::Zero(), 0.0);
}

PerLeg<Eigen::Vector3d> vmc_attitude_forces(const Eigen::Matrix3d& R_world_base, double k_att,
                                            const Eigen::Vector3d& omega_base, double d_att) {
  const Eigen::Matrix<double, 3, 4> G = R_world_base.transpose() * vmc_h_points();  // eq. 20
  PerLeg<Eigen::Vector3d> F;
  for (int i = 0; i < kNumLegs; ++i) {
    const Eigen::Vector3d G_dot = -omega_base.cross(G.col(i));
    F[i] = Eigen::Vector3d(0, 0, k_att * G(2, i) + d_att * G_dot.z());  // eq. 21-22 (+ damper)
  }
  return F;
}

PerLeg<Eigen::Vector3d> vmc_heading_forces(double psi_target, double psi, double k_heading) {
  const double dpsi = wrap_pi(psi_target - psi);
  const Eigen::Vector3d f(k_heading * std::cos(dpsi), k_heading * std::sin(dpsi), 0);  // eq. 24
  return {f, f, -f, -f};
}

bool vmc_active(const PerLeg<bool>& stance) {
  int n = 0;
  for (bool s : stance) n += s ? 1 : 0;
  return n > 1;
}

Eigen::Vector3d vmc_torque(const Eigen::Matrix3d& J, const Eigen::Vector3d& F) {
  return -J.transpose() * F;
}

}  // namespace gaitsweep::gaits
