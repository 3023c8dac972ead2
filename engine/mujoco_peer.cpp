#include "engine/mujoco_peer.hpp"

#include <chrono>

#include "engine/presets.hpp"
#include "engine/run.hpp"
#include "engine/scenario.hpp"
#include "engine/sensing.hpp"
#include "gaits/cpg_controller.hpp"
#include "sim/a1_model.hpp"
#include "sim/mujoco/mujoco_world.hpp"

namespace gaitsweep::engine {

PeerFigures mujoco_peer(int steps, double seconds) {
  using Clock = std::chrono::steady_clock;
  PeerFigures f;
  f.version = sim::MujocoWorld::version();
  const sim::WorldConfig wc;
  {
    sim::MujocoWorld w(sim::embedded_a1_urdf(), wc);
    (void)w.settle();
    const auto t0 = Clock::now();
    for (int i = 0; i < steps; ++i) (void)w.step(sim::settling_torque({}, wc, w.state()));
    f.standing_steps_per_s = steps / std::chrono::duration<double>(Clock::now() - t0).count();
  }
  Scenario s;
  s.params = preset_params("trot");
  sim::MujocoWorld w(sim::embedded_a1_urdf(), wc);
  (void)w.settle();
  const Eigen::Vector3d x0 = w.state().p_world_base;
  gaits::CpgController c = scenario_controller(s);
  gaits::ControllerInput in;
  const long n = static_cast<long>(seconds / s.dt + 0.5);
  const auto t0 = Clock::now();
  for (long k = 0; k < n; ++k) {
    sense(w.state(), in);
    (void)w.step(c.update(in).tau);
    f.trot_fell = f.trot_fell || w.state().fallen_framework();
  }
  f.trot_steps_per_s = n / std::chrono::duration<double>(Clock::now() - t0).count();
  f.trot_v_base = (w.state().p_world_base - x0).norm() / seconds;
  return f;
}

}  // namespace gaitsweep::engine
