// Google Benchmark micro-benchmarks of the per-step pieces: one controller update, its parts, one physics
// step. Build target gaitsweep_micro_bench; not run by ctest (speed is measured, never asserted).

#include <benchmark/benchmark.h>

#include "engine/presets.hpp"
#include "gaits/cpg_controller.hpp"
#include "gaits/hopf.hpp"
#include "gaits/leg_kinematics.hpp"
#include "sim/bullet_world.hpp"

namespace {
using namespace gaitsweep;

gaits::ControllerInput input() {
  gaits::ControllerInput in;
  for (int leg = 0; leg < 4; ++leg) in.q.segment<3>(3 * leg) = Eigen::Vector3d(0.02, 0.8, -1.6);
  in.q_dot.setConstant(0.1);
  in.contact = {true, false, false, true};
  return in;
}

void BM_ControllerUpdate(benchmark::State& state) {
  gaits::GaitParams p = engine::preset_params("trot");
  p.controller = static_cast<gaits::ControllerKind>(state.range(0));
  gaits::CpgController c(p, gaits::initial_hopf_state(p.phi, 1), 0.001);
  const gaits::ControllerInput in = input();
  for (auto _ : state) benchmark::DoNotOptimize(c.update(in).tau);
}
BENCHMARK(BM_ControllerUpdate)->Arg(0)->Arg(1)->Arg(2)->ArgName("joint0_cart1_both2");

void BM_HopfStep(benchmark::State& state) {
  const gaits::HopfParams p{.mu = 1, .alpha = 70, .w = 1.2, .omega_swing = 50, .omega_stance = 25};
  const gaits::PhaseOffsets phi = gaits::phase_offsets(gaits::Gait::trot);
  gaits::HopfState s = gaits::initial_hopf_state(phi, 1);
  for (auto _ : state) {
    s = gaits::hopf_step(p, phi, s, 0.001);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_HopfStep);

void BM_LegIk(benchmark::State& state) {
  Eigen::Vector3d p(0.01, 0.0838, -0.27);
  for (auto _ : state) {
    benchmark::DoNotOptimize(gaits::leg_ik(p, 1.0));
    p.x() = -p.x();
  }
}
BENCHMARK(BM_LegIk);

void BM_PhysicsStepStanding(benchmark::State& state) {
  const sim::A1Model model = sim::default_a1_model();
  sim::WorldConfig c;
  c.solver.iterations = static_cast<int>(state.range(0));
  sim::BulletWorld w(model, c);
  (void)w.settle();
  for (auto _ : state) benchmark::DoNotOptimize(w.step(sim::settling_torque({}, c, w.state())));
}
BENCHMARK(BM_PhysicsStepStanding)->Arg(300)->Arg(50)->ArgName("iterations");

}  // namespace

BENCHMARK_MAIN();
