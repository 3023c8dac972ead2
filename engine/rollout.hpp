#pragma once
// The one closed loop of the engine: a scenario's world and a controller stepped dt by dt and measured.
// run_scenario, the benchmarks, the backend comparison, the learning environment and the tests all drive a
// Rollout; a pruner reads the metrics so far at any step. The controller is any engine::Controller (the
// CPG of engine/cpg_control.hpp, a policy's tracker of rl/policy_control.hpp).
//
//   Rollout r(model, scenario, make_cpg_control(scenario));
//   r.start();                      // build -> settle 1 s -> t = 0
//   while (!r.finished()) r.step();  // sense -> controller -> clip -> step -> measure
//   RunResult result = r.metrics();
//
// At each of the scenario's checkpoints the world is restored from its own snapshot, so from there the run
// depends on its state alone; a rollout that ends at a checkpoint can hand that state (RolloutState) to one
// of the same scenario with a longer duration, which resumes there instead of simulating the start again
// and runs bit for bit as it would have from t = 0.

#include <memory>
#include <optional>
#include <vector>

#include "engine/controller.hpp"
#include "engine/metrics.hpp"
#include "engine/run_result.hpp"
#include "engine/scenario.hpp"
#include "engine/segment_metrics.hpp"
#include "engine/trace.hpp"
#include "engine/world_cache.hpp"
#include "sim/a1_model.hpp"
#include "sim/physics_world.hpp"

namespace gaitsweep::engine {

/// A rollout's state at the end of a run that stops at one of its checkpoints (or that eq. 18 stopped
/// before it): everything a longer rollout of the same scenario needs to go on from there.
struct RolloutState {
  std::unique_ptr<sim::WorldSnapshot> world;
  std::unique_ptr<Controller> controller;
  MetricsRecorder metrics;
  gaits::ControllerInput in;
  long k = 0;  ///< control steps done
};

class Rollout {
 public:
  /// Validates the scenario (ConfigError). start() takes its world from `cache` (this thread's settled
  /// worlds, engine/world_cache.hpp) or, without one, builds its own; either way the run starts from the
  /// world's settled snapshot, so the physics is the same. With a trace, every k-th step is written to it.
  Rollout(const sim::A1Model& model, const Scenario& scenario, std::unique_ptr<Controller> controller,
          TraceWriter* trace = nullptr, WorldCache* cache = nullptr);
  /// The same in a world the caller configured (tests: a single box under one foot).
  Rollout(const sim::A1Model& model, const Scenario& scenario, const sim::WorldConfig& world,
          std::unique_ptr<Controller> controller, TraceWriter* trace = nullptr, WorldCache* cache = nullptr);
  ~Rollout();
  Rollout(const Rollout&) = delete;
  Rollout& operator=(const Rollout&) = delete;

  /// Gets the settled world (1 s of the framework's joint PD; ModelError when the backend cannot honour the
  /// world), then starts the clock, the controller and the metrics at t = 0. A settling that blows up
  /// finishes the rollout as failed.
  void start();
  /// Instead of start(): goes on from another rollout's end state (suspend()) of this scenario with a
  /// shorter duration, restoring its world at the checkpoint it stopped at. The caller matches the
  /// scenarios (engine/continuation_store.hpp). Throws std::logic_error with a trace, or after start().
  void resume(RolloutState state);
  /// The end state for a longer rollout of this scenario, when this one finished at a checkpoint (or eq. 18
  /// stopped it first, with stop_on_fall) and its controller can be copied; none for a failed run, a
  /// schedule's or a traced one. Call once finished; the rollout keeps its metrics.
  [[nodiscard]] std::optional<RolloutState> suspend() const;

  /// One control step: sense -> controller update -> clip -> step -> measure.
  void step();
  /// One control step with an output computed elsewhere instead of the controller's (tests: a broken
  /// torque): its torques are applied, its desired feet and joints are what the tracking metrics compare
  /// with.
  void step(const gaits::ControllerOutput& out);

  /// The duration is reached, the simulation failed, or eq. 18 fired with stop_on_fall.
  [[nodiscard]] bool finished() const;
  /// Every metric as of now: the objective of eq. 16 so far for a pruner, the run's result once finished;
  /// a failed simulation is status failed with its reason.
  [[nodiscard]] RunResult metrics() const;
  /// Why the simulation failed (it blew up, or a torque was not finite), when it did; cheap, unlike
  /// metrics().
  [[nodiscard]] std::optional<std::string> failure() const {
    if (!failure_) return std::nullopt;
    return failure_->failure;
  }

  [[nodiscard]] long steps_done() const { return k_; }
  [[nodiscard]] long steps_total() const { return total_; }
  /// What the controller sensed before the last step.
  [[nodiscard]] const gaits::ControllerInput& sensed() const { return in_; }
  [[nodiscard]] const sim::SimState& state() const { return world_->state(); }
  [[nodiscard]] const sim::PhysicsWorld& world() const { return *world_; }
  [[nodiscard]] const Controller& controller() const { return *controller_; }
  [[nodiscard]] const Scenario& scenario() const { return scenario_; }

 private:
  void require_running() const;
  /// Starts or ends the scenario's push before the step that begins or ends it.
  void apply_push();
  void apply_push_force();
  /// At a checkpoint: the world restored from its own snapshot (its contact cache dropped), the push force
  /// set again if one acts now.
  void restore_at_checkpoint(const sim::WorldSnapshot& snapshot);
  void before_step();
  void after_step(const gaits::ControllerOutput& out, std::optional<sim::SimFailure> failure);

  Scenario scenario_;
  const sim::A1Model& model_;
  sim::WorldConfig world_config_;
  std::unique_ptr<WorldCache> own_cache_;
  WorldCache* cache_;
  sim::PhysicsWorld* world_ = nullptr;
  std::unique_ptr<Controller> controller_;
  std::optional<MetricsRecorder> metrics_;
  std::optional<SegmentMeter> segments_;  ///< with a gait schedule
  TraceWriter* trace_;
  gaits::ControllerInput in_;
  long k_ = 0;
  long total_ = 0;
  long push_begin_ = -1, push_end_ = -1;  ///< the steps the push acts in: [begin, end)
  std::vector<long> checkpoints_;         ///< the steps the scenario's checkpoints fall on
  std::size_t next_checkpoint_ = 0;       ///< the first of them not passed yet
  std::optional<RunResult> failure_;
};

}  // namespace gaitsweep::engine
