#include "engine/run.hpp"

#include "engine/cpg_control.hpp"
#include "engine/rollout.hpp"

namespace gaitsweep::engine {

RunResult run_scenario(const sim::A1Model& model, const Scenario& s, TraceWriter* trace, WorldCache* cache) {
  Rollout rollout(model, s, make_cpg_control(s), trace, cache);
  rollout.start();
  while (!rollout.finished()) rollout.step();
  return rollout.metrics();
}

}  // namespace gaitsweep::engine
