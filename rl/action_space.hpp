#pragma once
// What a policy's 12 numbers mean (section III.C.0a) and how they become torques. Each number u in [-1, 1]
// (clipped) moves a target within a box around the nominal pose, the course framework's action scaling:
//   cartesian (the seed's choice): p_d = (0, s 0.0838, -0.25) + (0.1, 0.05, 0.08) * u per leg, leg frame [m],
//                                  tracked by the Cartesian PD of eq. 14 (K_p 700, K_d 12, the framework's);
//   joint:                         q_d = (0, pi/4, -pi/2) + (0.2, 0.4, 0.4) * u per leg [rad],
//                                  tracked by the joint PD of eq. 13 (K_p 55, K_d 0.8, the framework's 2021).

#include <array>
#include <string_view>

#include <Eigen/Core>

#include "gaits/cpg_controller.hpp"
#include "gaits/pd_control.hpp"

namespace gaitsweep::rl {

enum class ActionSpace { cartesian, joint };
/// The action spaces' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 2> enum_names(ActionSpace) {
  return {"cartesian", "joint"};
}

inline constexpr int kActionSize = 12;

struct TrackingGains {
  gaits::CartesianGains cartesian{Eigen::Vector3d::Constant(700.0), Eigen::Vector3d::Constant(12.0)};
  gaits::JointGains joint{Eigen::Vector3d::Constant(55.0), Eigen::Vector3d::Constant(0.8)};
};

/// The targets of an action: desired foot positions (leg frames) and joint angles, one from the other.
struct ActionTargets {
  gaits::PerLeg<Eigen::Vector3d> p_desired{};
  gaits::Vector12d q_desired = gaits::Vector12d::Zero();
  int ik_clamped = 0;  ///< legs whose Cartesian target is out of reach (its IK is clamped)
};
[[nodiscard]] ActionTargets action_targets(ActionSpace space, const Eigen::Ref<const Eigen::VectorXd>& u);

/// The torques that track the targets at the sensed state (eq. 14 or eq. 13), filled into `out` with the
/// targets and the sensed foot positions, as the run's metrics read a controller's output.
void track(ActionSpace space, const TrackingGains& gains, const ActionTargets& targets,
           const gaits::ControllerInput& in, gaits::ControllerOutput& out);

}  // namespace gaitsweep::rl
