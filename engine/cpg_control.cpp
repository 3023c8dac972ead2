#include "engine/cpg_control.hpp"

#include "engine/trace.hpp"
#include "gaits/gait.hpp"
#include "gaits/legs.hpp"
#include "gaits/random.hpp"

namespace gaitsweep::engine {
gaits::CpgController scenario_controller(const Scenario& s) {
  const gaits::GaitParams& p = s.params;
  const std::uint64_t start = s.replicate == 0
                                  ? gaits::derive_seed(s.seed, 0)
                                  : gaits::derive_seed(gaits::derive_seed(s.seed, 0), s.replicate);
  return gaits::CpgController(p, gaits::initial_hopf_state(p.phi, start, p.r0_min, p.r0_max), s.dt);
}

CpgControl::CpgControl(const Scenario& scenario) : cpg_(scenario_controller(validated(scenario))) {}

ControllerTerms CpgControl::terms() const {
  const gaits::GaitParams& p = cpg_.params();
  ControllerTerms t;
  t.synchronized_groups = gaits::synchronized_groups(p.gait);
  if (p.heading_control) t.psi_target = p.psi_target;
  return t;
}

std::vector<std::string> CpgControl::trace_columns() const {
  std::vector<std::string> c;
  for (const char* leg : gaits::kLegNames)
    for (const char* q : {"r", "theta", "r_dot", "theta_dot"}) c.push_back(std::string(q) + "_" + leg);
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
}

std::unique_ptr<Controller> scenario_control(const Scenario& scenario) {
  return std::make_unique<CpgControl>(scenario);
}

}  // namespace gaitsweep::engine
