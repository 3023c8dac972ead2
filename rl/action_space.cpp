#include "rl/action_space.hpp"

#include <algorithm>
#include <numbers>
#include <string>

#include "engine/config_error.hpp"
#include "gaits/leg_kinematics.hpp"
#include "gaits/legs.hpp"

namespace gaitsweep::rl {

ActionTargets action_targets(ActionSpace space, const Eigen::Ref<const Eigen::VectorXd>& u) {
  ActionTargets t;
  const Eigen::Vector3d cartesian_box(0.1, 0.05, 0.08);
  const Eigen::Vector3d joint_centre(0.0, std::numbers::pi / 4, -std::numbers::pi / 2);
  const Eigen::Vector3d joint_box(0.2, 0.4, 0.4);
  for (int leg = 0; leg < gaits::kNumLegs; ++leg) {
    const Eigen::Vector3d ul = u.segment<3>(3 * leg).cwiseMax(-1.0).cwiseMin(1.0);
    const double s = gaits::kSideSign[leg];
    if (space == ActionSpace::cartesian) {
      t.p_desired[leg] = Eigen::Vector3d(0.0, s * gaits::kHipLength, -0.25) + cartesian_box.cwiseProduct(ul);
      const gaits::IkResult ik = gaits::leg_ik(t.p_desired[leg], s);
      t.q_desired.segment<3>(3 * leg) = ik.q;
      t.ik_clamped += ik.reachable ? 0 : 1;
    } else {
      const Eigen::Vector3d q = joint_centre + joint_box.cwiseProduct(ul);
      t.q_desired.segment<3>(3 * leg) = q;
      t.p_desired[leg] = gaits::leg_fk(q, s);
    }
  }
  return t;
}

void track(ActionSpace space, const TrackingGains& gains, const ActionTargets& targets,
           const gaits::ControllerInput& in, gaits::ControllerOutput& out) {
  out.q_desired = targets.q_desired;
  out.p_desired = targets.p_desired;
  out.ik_clamped = targets.ik_clamped;
  out.vmc_applied = false;
  for (int leg = 0; leg < gaits::kNumLegs; ++leg) {
    const Eigen::Vector3d q = in.q.segment<3>(3 * leg);
    const Eigen::Vector3d q_dot = in.q_dot.segment<3>(3 * leg);
    const gaits::LegFkJacobian fk = gaits::leg_fk_jacobian(q, gaits::kSideSign[leg]);
    out.p_actual[leg] = fk.p;
    out.tau.segment<3>(3 * leg) = space == ActionSpace::cartesian
                                      ? gaits::cartesian_pd(gains.cartesian, fk.J, targets.p_desired[leg],
                                                            fk.p, Eigen::Vector3d::Zero(), fk.J * q_dot)
                                      : gaits::joint_pd(gains.joint, targets.q_desired.segment<3>(3 * leg), q,
                                                        Eigen::Vector3d::Zero(), q_dot);
  }
}

}  // namespace gaitsweep::rl
