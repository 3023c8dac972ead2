#include "engine/run.hpp"

#include "engine/rollout.hpp"
#include "gaits/random.hpp"

namespace gaitsweep::engine {

gaits::CpgController scenario_controller(const Scenario& s) {
  const gaits::GaitParams& p = s.params;
  const std::uint64_t start = s.replicate == 0
                                  ? gaits::derive_seed(s.seed, 0)
                                  : gaits::derive_seed(gaits::derive_seed(s.seed, 0), s.replicate);
  return gaits::CpgController(p, gaits::initial_hopf_state(p.phi, start, p.r0_min, p.r0_max), s.dt);
}

RunResult run_scenario(const sim::A1Model& model, const Scenario& s, TraceWriter* trace, WorldCache* cache) {
  Rollout rollout(model, s, trace, cache);
  rollout.start();
  while (!rollout.finished()) rollout.step();
  return rollout.finish();
}

}  // namespace gaitsweep::engine
