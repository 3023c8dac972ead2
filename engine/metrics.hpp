#pragma once
// Accumulates a run's metrics step by step, without allocating, and turns them into a RunResult.

#include <vector>

#include "engine/controller.hpp"
#include "engine/run_result.hpp"
#include "engine/scenario.hpp"
#include "gaits/cpg_controller.hpp"
#include "sim/sim_state.hpp"

namespace gaitsweep::engine {

class MetricsRecorder {
 public:
  /// `start` is the state at t = 0 (after settling); `terms` what only the controller defines (eq. 16-17's
  /// synchronised legs, the heading target); torque_limit is the actuator clip [N m].
  MetricsRecorder(const Scenario& scenario, const ControllerTerms& terms, const sim::SimState& start,
                  double torque_limit);

  /// One control step: the controller's output for this step and the state after it.
  void record(const gaits::ControllerOutput& out, const sim::SimState& after);

  /// True once eq. 18 has fired (the objective is 0 from then on).
  [[nodiscard]] bool eq18_fired() const { return eq18_time_ >= 0; }

  [[nodiscard]] RunResult finish(const sim::SimState& last) const;

  /// Reads its constants (eq. 27's, eq. 16's weights) from `scenario` from now on: a rollout continued from
  /// another's end state carries that one's recorder over (engine/rollout.hpp).
  void rebind(const Scenario& scenario) { scenario_ = &scenario; }

 private:
  struct ContactRun {
    bool state = false;
    bool seen_change = false;  // the first run is partial
    long length = 0;
    long stance_sum = 0, swing_sum = 0;
    int stance_count = 0, swing_count = 0;
  };

  const Scenario* scenario_;
  double dt_;
  double torque_limit_;
  Eigen::Vector3d x0_;
  long steps_ = 0;
  gaits::PerLeg<ContactRun> contact_{};
  std::vector<std::vector<int>> groups_;
  std::optional<double> psi_target_;
  long synchronous_ = 0;
  double power_sum_ = 0;
  gaits::PerLeg<Eigen::Vector3d> foot_err_{}, joint_err_{};
  double roll_sum_ = 0, roll_sq_ = 0, roll_max_ = 0, pitch_sum_ = 0, pitch_sq_ = 0, pitch_max_ = 0;
  double yaw_err_sum_ = 0, yaw_err_last_ = 0, yaw_last_outside_ = 0;
  long vmc_steps_ = 0, saturated_steps_ = 0, ik_clamped_steps_ = 0;
  gaits::Vector12d tau_abs_sum_ = gaits::Vector12d::Zero(), tau_peak_ = gaits::Vector12d::Zero();
  double fall_time_ = -1, eq18_time_ = -1;
};

/// Eq. 16-18: (w_bv o_bv + w_fw o_fw + w_fb o_fb) w_fall.
[[nodiscard]] double objective_eq16(const ObjectiveWeights& w, double w_fb, double o_bv, double o_fw,
                                    double o_fb, double w_fall);

}  // namespace gaitsweep::engine
