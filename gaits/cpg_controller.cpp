#include "gaits/cpg_controller.hpp"

#include "gaits/foot_mapping.hpp"
#include "gaits/leg_kinematics.hpp"
#include "gaits/pd_control.hpp"
#include "gaits/vmc.hpp"

namespace gaitsweep::gaits {

CpgController::CpgController(const GaitParams& params, const HopfState& initial, double dt)
    : params_(params), dt_(dt), cpg_(initial) {}

const ControllerOutput& CpgController::update(const ControllerInput& in) {
  load_ = Eigen::Vector4d(in.normal_force[0], in.normal_force[1], in.normal_force[2], in.normal_force[3]);
  cpg_ = hopf_step(params_.hopf, params_.phi, cpg_, dt_, params_.integrator, load_);

  const bool use_joint = params_.controller != ControllerKind::cartesian;
  const bool use_cartesian = params_.controller != ControllerKind::joint;
  const bool attitude = params_.k_att > 0 || params_.d_att > 0;
  const bool vmc_wanted = attitude || params_.heading_control;
  out_.vmc_applied = vmc_wanted && vmc_active(in.contact);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  PerLeg<Eigen::Vector3d> f_att = {zero, zero, zero, zero},
                          f_head = f_att;  // Eigen's {} leaves them uninitialised
  if (out_.vmc_applied && attitude)
    f_att = vmc_attitude_forces(in.R_world_base, params_.k_att, in.omega_base, params_.d_att);
  if (out_.vmc_applied && params_.heading_control)
    f_head = vmc_heading_forces(params_.psi_target, in.yaw, params_.k_heading);

  out_.ik_clamped = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double s = kSideSign[leg];
    const Eigen::Vector3d q = in.q.segment<3>(3 * leg);
    const Eigen::Vector3d q_dot = in.q_dot.segment<3>(3 * leg);
    const Eigen::Vector3d p_d = foot_position(params_.foot, cpg_.r[leg], cpg_.theta[leg], s);
    const IkResult ik = leg_ik(p_d, s);
    out_.ik_clamped += ik.reachable ? 0 : 1;
    const LegFkJacobian kin = leg_fk_jacobian(q, s);
    const Eigen::Matrix3d& J = kin.J;
    const Eigen::Vector3d& p = kin.p;

    Eigen::Vector3d tau = Eigen::Vector3d::Zero();
    if (use_joint) tau += joint_pd(params_.joint_gains, ik.q, q, zero, q_dot);                    // eq. 13
    if (use_cartesian) tau += cartesian_pd(params_.cartesian_gains, J, p_d, p, zero, J * q_dot);  // eq. 14-15
    if (out_.vmc_applied && in.contact[leg]) tau += vmc_torque(J, f_att[leg] + f_head[leg]);      // eq. 23-26

    out_.tau.segment<3>(3 * leg) = tau;
    out_.q_desired.segment<3>(3 * leg) = ik.q;
    out_.p_desired[leg] = p_d;
    out_.p_actual[leg] = p;
  }
  return out_;
}

}  // namespace gaitsweep::gaits
