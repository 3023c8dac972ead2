#pragma once
// The seed's controller under the rollout: four coupled Hopf oscillators (eq. 1) of the scenario's gait
// (eq. 2-7), mapped to foot targets (eq. 8-11) and tracked by joint and/or Cartesian PD with VMC (eq. 13-26).
// Its trace columns are the CPG states of the seed's Fig. 15; its metric terms, the gait's synchronised legs
// (eq. 16-17) and the heading target. With a gait schedule (gaits/gait_schedule.hpp) it follows the schedule,
// and its trace adds the segment and each leg's lag behind FR in its cycle (gaits::cycle_phase).

#include <memory>

#include "engine/controller.hpp"
#include "engine/scenario.hpp"
#include "gaits/cpg_controller.hpp"

namespace gaitsweep::engine {

/// The scenario's CPG at t = 0: amplitudes drawn from derive_seed(seed, 0) (another stream per replicate)
/// within [r0_min, r0_max), phases on row 0 of phi. Every loop that drives a scenario starts here.
[[nodiscard]] gaits::CpgController start_cpg(const Scenario& scenario);

class CpgControl final : public Controller {
 public:
  /// Validates the scenario (ConfigError), then starts its CPG (start_cpg).
  explicit CpgControl(const Scenario& scenario);

  /// With a schedule, first moves the CPG's parameters to the schedule's at this step's time.
  const gaits::ControllerOutput& update(const gaits::ControllerInput& in) override;
  [[nodiscard]] const gaits::ControllerOutput& output() const override { return cpg_.output(); }
  [[nodiscard]] ControllerTerms terms() const override;
  [[nodiscard]] std::vector<std::string> trace_columns() const override;
  void append_trace(std::string& row) const override;
  [[nodiscard]] std::optional<Eigen::Vector4d> phases() const override { return cpg_.cpg_state().theta; }
  [[nodiscard]] std::unique_ptr<Controller> clone() const override {
    return std::make_unique<CpgControl>(*this);
  }

  [[nodiscard]] const gaits::CpgController& cpg() const { return cpg_; }

 private:
  gaits::CpgController cpg_;
  gaits::GaitSchedule schedule_;  ///< empty: the scenario's parameters throughout
  double dt_;
  long k_ = 0;  ///< updates so far: this update is at t = k_ dt
  int segment_ = 0;
  bool blending_ = false;
};

/// The scenario's own controller: its CPG.
[[nodiscard]] std::unique_ptr<Controller> make_cpg_control(const Scenario& scenario);

}  // namespace gaitsweep::engine
