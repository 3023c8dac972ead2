#include "engine/run.hpp"

#include "engine/metrics.hpp"
#include "engine/sensing.hpp"
#include "gaits/cpg_controller.hpp"
#include "gaits/random.hpp"
#include "sim/world.hpp"

namespace gaitsweep::engine {

gaits::CpgController scenario_controller(const Scenario& s) {
  const gaits::GaitParams& p = s.params;
  return gaits::CpgController(
      p, gaits::initial_hopf_state(p.phi, gaits::derive_seed(s.seed, 0), p.r0_min, p.r0_max), s.dt);
}

RunResult run_scenario(const sim::A1Model& model, const Scenario& s, TraceWriter* trace) {
  validate(s);
  sim::World world(model, world_config(s));
  auto failed = [&](const sim::SimFailure& f) {
    RunResult r;
    r.status = RunStatus::failed;
    r.failure = f.reason;
    r.t_end = world.state().t;
    r.w_fall = 0.0;
    r.objective = 0.0;
    return r;
  };
  if (auto f = world.settle()) return failed(*f);

  gaits::CpgController controller = scenario_controller(s);
  MetricsRecorder metrics(s, world.state(), world.config().torque_limit);

  const long steps = static_cast<long>(s.duration / s.dt + 0.5);
  gaits::ControllerInput in;
  for (long k = 0; k < steps; ++k) {
    sense(world.state(), in);
    const gaits::ControllerOutput& out = controller.update(in);
    if (auto f = world.step(out.tau)) {
      RunResult r = failed(*f);
      r.steps = k + 1;
      return r;
    }
    metrics.record(out, world.state());
    if (trace) trace->record(k, controller, world.state());
    if (s.stop_on_fall && metrics.eq18_fired()) break;
  }
  return metrics.finish(world.state());
}

}  // namespace gaitsweep::engine
