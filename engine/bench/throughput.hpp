#pragma once
// Throughput measurements: physics steps per second, the cost of control and metrics on top of physics, the
// cost of one controller update, runs per second over threads, each on any backend. Wall-clock figures:
// quote them as ratios from one process.

#include <string>
#include <vector>

#include "engine/run_result.hpp"
#include "sim/a1_model.hpp"
#include "sim/world_config.hpp"
#include "sim/world_factory.hpp"

namespace gaitsweep::engine {

/// Steps per second of the standing robot (joint PD at the start pose) on one thread, after settling.
[[nodiscard]] double standing_steps_per_second(const sim::A1Model& model, const sim::SolverSettings& solver,
                                               int steps, bool merge_fixed_links = false,
                                               sim::Backend backend = sim::Backend::bullet);

struct TrotTiming {
  double run_steps_per_second = 0;     ///< full run loop: sense, control, clip, step, metrics
  double replay_steps_per_second = 0;  ///< the same torques replayed open-loop on a fresh world: bare physics
  RunResult result;                    ///< what the timed run measured
  [[nodiscard]] double overhead() const { return replay_steps_per_second / run_steps_per_second - 1.0; }
};

/// Times the trot preset for `seconds` of simulated time through a Rollout, then replays its exact torque
/// sequence on a fresh world. The replay is bit-identical physics, so the difference is the cost of control
/// and metrics. `prune_self_collision` false tests every self-collision pair (sim::WorldConfig).
[[nodiscard]] TrotTiming trot_run_vs_replay(const sim::A1Model& model, const sim::SolverSettings& solver,
                                            double seconds, bool merge_fixed_links = false,
                                            sim::Backend backend = sim::Backend::bullet,
                                            bool prune_self_collision = true);

/// Nanoseconds per CpgController::update (trot preset, Cartesian PD with heading VMC).
[[nodiscard]] double controller_update_ns(int updates);

/// Runs per second of `runs` trot runs of `seconds` each on `threads` threads.
[[nodiscard]] double runs_per_second(const sim::A1Model& model, int threads, int runs, double seconds);

}  // namespace gaitsweep::engine
