#pragma once
// The metrics of each segment of a gait schedule: speed, cost of transport and falls per segment, and the
// phase lags the CPG settled into, named by the nearest of the seed's gait matrices (eq. 2-7).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "engine/run_result.hpp"
#include "engine/scenario.hpp"
#include "sim/sim_state.hpp"

namespace gaitsweep::engine {

/// The seed gait whose phase-offset row phi(0, .) (eq. 2-7), read as footfall timing, is nearest to the lags
/// of FL, RR and RL behind FR, with the distance sum_j |wrap_pi(lag_j - phi(0, j))| [rad].
[[nodiscard]] std::pair<gaits::Gait, double> nearest_gait(const Eigen::Vector3d& phase_lag);

class SegmentMeter {
 public:
  /// `schedule` must be the scenario's (non-empty); `start` the state at t = 0.
  SegmentMeter(const Scenario& scenario, const sim::SimState& start);

  /// One control step: the state after it and the controller's phases (none: no lags are measured).
  void record(const sim::SimState& after, const std::optional<Eigen::Vector4d>& theta);

  [[nodiscard]] std::vector<SegmentResult> finish(const sim::SimState& last) const;

 private:
  struct Accumulator {
    double t_end = 0;  ///< planned end [s]
    double settled_from = 0;
    Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
    double energy = 0;
    Eigen::Vector3d lag_sin = Eigen::Vector3d::Zero(), lag_cos = Eigen::Vector3d::Zero();
    long lag_samples = 0;
    bool started = false;
  };

  const Scenario& scenario_;
  std::vector<Accumulator> acc_;
  int current_ = 0;
  double fall_time_ = -1;
  Eigen::Vector3d x_last_ = Eigen::Vector3d::Zero();
};

}  // namespace gaitsweep::engine
