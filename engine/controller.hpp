#pragma once
// What drives the robot in a rollout. The rollout senses, asks its controller for an output, applies the
// torques, steps the world and measures; it never names a controller. Each controller owns its state, the
// trace columns only it has and the terms of the metrics only it defines. Two exist: the seed's CPG network
// (engine/cpg_control.hpp) and a learned policy's tracker (rl/policy_control.hpp).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gaits/cpg_controller.hpp"

namespace gaitsweep::engine {

/// What the metrics need that only the controller can say.
struct ControllerTerms {
  /// Groups of legs whose contacts should coincide, counted by eq. 16's o_fb; none: w_fb = 0 (eq. 17).
  std::vector<std::vector<int>> synchronized_groups;
  /// The yaw the controller steers to [rad] (the heading VMC of eq. 24), for the yaw-error metrics.
  std::optional<double> psi_target;
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// One control period: the output for the sensed state. Allocation-free.
  virtual const gaits::ControllerOutput& update(const gaits::ControllerInput& in) = 0;
  /// The output of the last update.
  [[nodiscard]] virtual const gaits::ControllerOutput& output() const = 0;
  [[nodiscard]] virtual ControllerTerms terms() const = 0;
  /// The trace columns only this controller has, in order; a trace row has them right after "t".
  [[nodiscard]] virtual std::vector<std::string> trace_columns() const = 0;
  /// Appends this step's values of trace_columns() to a trace row (engine/trace.hpp's append_csv_value).
  virtual void append_trace(std::string& row) const = 0;
  /// The oscillator phases theta_i [rad], for a controller that has them (the segment metrics of a gait
  /// schedule read their lags); none by default.
  [[nodiscard]] virtual std::optional<Eigen::Vector4d> phases() const { return std::nullopt; }
  /// A copy in the same state, which continues exactly as this one would (a rollout continued from another's
  /// end state, engine/rollout.hpp); null for a controller that cannot be copied (a run then starts at t =
  /// 0).
  [[nodiscard]] virtual std::unique_ptr<Controller> clone() const { return nullptr; }
};

}  // namespace gaitsweep::engine
