#include "engine/bench/throughput.hpp"

#include <chrono>

#include "engine/cpg_control.hpp"
#include "engine/presets.hpp"
#include "engine/rollout.hpp"
#include "engine/run.hpp"
#include "engine/scheduler.hpp"
#include "gaits/cpg_controller.hpp"
#include "sim/physics_world.hpp"

namespace gaitsweep::engine {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

double standing_steps_per_second(const sim::A1Model& model, const sim::SolverSettings& solver, int steps,
                                 bool merge_fixed_links, sim::Backend backend) {
  sim::WorldConfig c;
  c.solver = solver;
  c.merge_fixed_links = merge_fixed_links;
  const std::unique_ptr<sim::PhysicsWorld> w = sim::make_world(backend, model, c);
  (void)w->settle();
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) (void)w->step(sim::settling_torque({}, c, w->state()));
  return steps / since(t0);
}

TrotTiming trot_run_vs_replay(const sim::A1Model& model, const sim::SolverSettings& solver, double seconds,
                              bool merge_fixed_links, sim::Backend backend, bool prune_self_collision) {
  Scenario s;
  s.params = preset_params("trot");
  s.duration = seconds;
  s.solver_iterations = solver.iterations;
  s.merge_fixed_links = merge_fixed_links;
  s.backend = backend;
  sim::WorldConfig wc = world_config(s);
  wc.solver = solver;
  wc.prune_self_collision = prune_self_collision;
  std::vector<sim::JointVector> torques;
  TrotTiming t;
  {
    Rollout r(model, s, wc, make_cpg_control(s));
    torques.reserve(static_cast<std::size_t>(r.steps_total()));
    r.start();
    const auto t0 = Clock::now();
    while (!r.finished()) {
      r.step();
      torques.push_back(r.state().tau);
    }
    t.run_steps_per_second = r.steps_done() / since(t0);
    t.result = r.metrics();
  }
  const std::unique_ptr<sim::PhysicsWorld> w = sim::make_world(backend, model, wc);
  (void)w->settle();
  const auto t0 = Clock::now();
  for (const sim::JointVector& tau : torques) (void)w->step(tau);
  t.replay_steps_per_second = static_cast<double>(torques.size()) / since(t0);
  return t;
}

double controller_update_ns(int updates) {
  gaits::GaitParams p = preset_params("trot");
  p.heading_control = true;
  p.psi_target = 0.3;
  gaits::CpgController c(p, gaits::initial_hopf_state(p.phi, 1), 0.001);
  gaits::ControllerInput in;
  for (int leg = 0; leg < 4; ++leg) in.q.segment<3>(3 * leg) = Eigen::Vector3d(0.02, 0.8, -1.6);
  in.q_dot.setConstant(0.1);
  in.contact = {true, false, false, true};
  double sink = 0;
  const auto t0 = Clock::now();
  for (int i = 0; i < updates; ++i) sink += c.update(in).tau[i % 12];
  const double ns = since(t0) * 1e9 / updates;
  return sink == 12345.678 ? ns + 1 : ns;  // keep the loop observable
}

double runs_per_second(const sim::A1Model& model, int threads, int runs, double seconds) {
  std::vector<Scenario> batch;
  for (int i = 0; i < runs; ++i) {
    Scenario s;
    s.params = preset_params("trot");
    s.duration = seconds;
    s.seed = static_cast<std::uint64_t>(i);
    batch.push_back(s);
  }
  Scheduler scheduler(threads);
  const auto t0 = Clock::now();
  (void)scheduler.run_batch(model, batch);
  return runs / since(t0);
}

}  // namespace gaitsweep::engine
