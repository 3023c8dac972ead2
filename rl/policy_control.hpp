#pragma once
// A learned policy under the rollout: at each policy step the policy sets targets (an action, through the
// action space), and at every simulation step this controller tracks them (eq. 13 or 14). It has no CPG:
// no trace columns of its own, no synchronised legs (w_fb = 0, eq. 17) and no heading target.

#include "engine/controller.hpp"
#include "rl/action_space.hpp"

namespace gaitsweep::rl {

class PolicyControl final : public engine::Controller {
 public:
  PolicyControl(ActionSpace space, const TrackingGains& gains) : space_(space), gains_(gains) {}

  /// The targets the next updates track (until the next policy step).
  void set_targets(const ActionTargets& targets) { targets_ = targets; }

  const gaits::ControllerOutput& update(const gaits::ControllerInput& in) override {
    track(space_, gains_, targets_, in, out_);
    return out_;
  }
  [[nodiscard]] const gaits::ControllerOutput& output() const override { return out_; }
  [[nodiscard]] engine::ControllerTerms terms() const override { return {}; }
  [[nodiscard]] std::vector<std::string> trace_columns() const override { return {}; }
  void append_trace(std::string&) const override {}

 private:
  ActionSpace space_;
  TrackingGains gains_;
  ActionTargets targets_;
  gaits::ControllerOutput out_;
};

}  // namespace gaitsweep::rl
