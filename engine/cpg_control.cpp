#include "engine/cpg_control.hpp"

#include "engine/trace.hpp"
#include "gaits/gait.hpp"
#include "gaits/legs.hpp"
#include "gaits/random.hpp"

namespace gaitsweep::engine {
gaits::CpgController start_cpg(const Scenario& s) {
  const gaits::GaitParams& p = s.params;
  const std::uint64_t start = s.replicate == 0
                                  ? gaits::derive_seed(s.seed, 0)
                                  : gaits::derive_seed(gaits::derive_seed(s.seed, 0), s.replicate);
  return gaits::CpgController(p, gaits::initial_hopf_state(p.phi, start, p.r0_min, p.r0_max), s.dt);
}

CpgControl::CpgControl(const Scenario& scenario)
    : cpg_(start_cpg(validated(scenario))), schedule_(scenario.schedule), dt_(scenario.dt) {
  if (!schedule_.empty()) cpg_.set_params(schedule_.segments[0].params);
}

const gaits::ControllerOutput& CpgControl::update(const gaits::ControllerInput& in) {
  if (!schedule_.empty()) {
    const double t = static_cast<double>(k_++) * dt_;
    const int segment = gaits::segment_at(schedule_, t);
    const bool blending = gaits::blending_at(schedule_, t);
    if (blending || blending_ || segment != segment_) cpg_.set_params(gaits::params_at(schedule_, t));
    segment_ = segment;
    blending_ = blending;
  }
  return cpg_.update(in);
}

ControllerTerms CpgControl::terms() const {
  const gaits::GaitParams& p = cpg_.params();
  ControllerTerms t;
  // A schedule runs several gaits: no one gait's synchrony groups score it (w_fb = 0, as for walk).
  if (schedule_.empty()) t.synchronized_groups = gaits::synchronized_groups(p.gait);
  if (p.heading_control) t.psi_target = p.psi_target;
  return t;
}

std::vector<std::string> CpgControl::trace_columns() const {
  std::vector<std::string> c;
  for (const char* leg : gaits::kLegNames)
    for (const char* q : {"r", "theta", "r_dot", "theta_dot"}) c.push_back(std::string(q) + "_" + leg);
  if (!schedule_.empty()) {
    c.emplace_back("segment");
    for (int leg = 1; leg < gaits::kNumLegs; ++leg) c.push_back(std::string("lag_") + gaits::kLegNames[leg]);
  }
  return c;
}

void CpgControl::append_trace(std::string& row) const {
  const gaits::HopfState& h = cpg_.cpg_state();
  const gaits::HopfRates d = cpg_.cpg_rates();
  for (int leg = 0; leg < gaits::kNumLegs; ++leg) {
    append_csv_value(row, h.r[leg]);
    append_csv_value(row, h.theta[leg]);
    append_csv_value(row, d.r_dot[leg]);
    append_csv_value(row, d.theta_dot[leg]);
  }
  if (!schedule_.empty()) {
    append_csv_value(row, segment_);
    const gaits::HopfParams& hopf = cpg_.params().hopf;
    const double fr = gaits::cycle_phase(hopf, h.theta[0]);
    for (int leg = 1; leg < gaits::kNumLegs; ++leg)
      append_csv_value(row, gaits::wrap_2pi(gaits::cycle_phase(hopf, h.theta[leg]) - fr));
  }
}

std::unique_ptr<Controller> make_cpg_control(const Scenario& scenario) {
  return std::make_unique<CpgControl>(scenario);
}

}  // namespace gaitsweep::engine
