#pragma once
// The controller that joins the gait math: CPG -> foot targets -> joint/Cartesian PD (+ VMC) -> 12 torques.
// It owns no simulator: it is given the sensed state each step and returns torques plus what metrics and
// plots need.

#include <Eigen/Core>

#include "gaits/gait_params.hpp"
#include "gaits/hopf.hpp"
#include "gaits/legs.hpp"

namespace gaitsweep::gaits {

/// What the controller senses each step.
struct ControllerInput {
  Vector12d q = Vector12d::Zero();      ///< joint angles [rad]
  Vector12d q_dot = Vector12d::Zero();  ///< joint velocities [rad/s]
  Eigen::Matrix3d R_world_base = Eigen::Matrix3d::Identity();
  double yaw = 0.0;                                      ///< base yaw [rad]
  Eigen::Vector3d omega_base = Eigen::Vector3d::Zero();  ///< base angular velocity, base frame [rad/s] (gyro)
  PerLeg<bool> contact{};                                ///< feet in contact with the ground
  PerLeg<double> normal_force{};  ///< each foot's normal ground reaction [N] (the Tegotae feedback's N_i)
};

/// What the controller produced in its last update.
struct ControllerOutput {
  Vector12d tau = Vector12d::Zero();        ///< total torque, eq. 26, before the actuator clip [N m]
  Vector12d q_desired = Vector12d::Zero();  ///< IK of the desired foot positions [rad]
  PerLeg<Eigen::Vector3d> p_desired{};      ///< desired foot positions, leg frame [m]
  PerLeg<Eigen::Vector3d> p_actual{};       ///< FK of the sensed joint angles, leg frame [m]
  bool vmc_applied = false;                 ///< VMC forces acted this step
  int ik_clamped = 0;                       ///< legs whose target was out of reach this step
};

class CpgController {
 public:
  /// params must have passed validate(); dt is the control period [s].
  CpgController(const GaitParams& params, const HopfState& initial, double dt);

  /// Advances the CPG by dt and computes the torques for the sensed state. Allocation-free.
  const ControllerOutput& update(const ControllerInput& in);

  /// Runs new parameters from the next update on, keeping the oscillators' state (a gait transition,
  /// gaits/gait_schedule.hpp). params must have passed validate() or be a blend of two that did.
  void set_params(const GaitParams& params) { params_ = params; }

  [[nodiscard]] const HopfState& cpg_state() const { return cpg_; }
  /// Eq. 1 rates at the current state under the last update's foot loads (the Tegotae term when sigma > 0),
  /// computed on request: only traces need them.
  [[nodiscard]] HopfRates cpg_rates() const { return hopf_rates(params_.hopf, params_.phi, cpg_, load_); }
  [[nodiscard]] const ControllerOutput& output() const { return out_; }
  [[nodiscard]] const GaitParams& params() const { return params_; }

 private:
  GaitParams params_;
  double dt_;
  HopfState cpg_;
  Eigen::Vector4d load_ = Eigen::Vector4d::Zero();  ///< the last update's normal forces [N]
  ControllerOutput out_;
};

}  // namespace gaitsweep::gaits
