#pragma once
// Virtual Model Control of the trunk (seed eq. 19-26): virtual springs for attitude, horizontal forces for
// heading. Forces are in the base frame; a force F meant for the trunk near hip i is produced by the stance
// foot pushing with -F, i.e. tau_i = -J_i^T F_i (eq. 23, 25).

#include <Eigen/Core>

#include "gaits/legs.hpp"

namespace gaitsweep::gaits {

/// Eq. 19: the H-plane points at the four hips, columns FR, FL, RR, RL, in the base frame.
[[nodiscard]] Eigen::Matrix<double, 3, 4> vmc_h_points();

/// Eq. 20-22: vertical spring forces F_i = (0, 0, k_att (G_i)_z) with G = R_base_world H, the horizontal
/// G-plane points seen from the base. R_world_base is the base orientation; the seed's R(q) in eq. 20 maps
/// world vectors into the base frame (with the other reading the springs would push the tilt further, see the
/// test).
[[nodiscard]] PerLeg<Eigen::Vector3d> vmc_attitude_forces(const Eigen::Matrix3d& R_world_base, double k_att);

/// Our extension of eq. 21: the same vertical springs with a virtual damper in parallel,
/// F_z,i = k_att (G_i)_z + d_att d/dt (G_i)_z with dG/dt = -omega_base x G (omega_base: base angular velocity
/// in the base frame). The seed's springs alone barely change a trot's roll and pitch; the damper lowers
/// both.
[[nodiscard]] PerLeg<Eigen::Vector3d> vmc_attitude_forces(const Eigen::Matrix3d& R_world_base, double k_att,
                                                          const Eigen::Vector3d& omega_base, double d_att);

/// Eq. 24: F_0 = F_1 = k (cos dpsi, sin dpsi, 0), F_2 = F_3 = -F_0, dpsi = psi_target - psi wrapped to (-π,
/// π]. The seed uses unit forces (k = 1).
[[nodiscard]] PerLeg<Eigen::Vector3d> vmc_heading_forces(double psi_target, double psi,
                                                         double k_heading = 1.0);

/// The VMC rule: forces act only while more than one foot is in stance, and only on the legs in stance.
[[nodiscard]] bool vmc_active(const PerLeg<bool>& stance);

/// Eq. 23 / 25: tau = -J^T F for one leg.
[[nodiscard]] Eigen::Vector3d vmc_torque(const Eigen::Matrix3d& J, const Eigen::Vector3d& F);

}  // namespace gaitsweep::gaits
