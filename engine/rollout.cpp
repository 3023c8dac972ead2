#include "engine/rollout.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/sensing.hpp"
#include "sim/world_factory.hpp"

namespace gaitsweep::engine {
Rollout::Rollout(const sim::A1Model& model, const Scenario& scenario, std::unique_ptr<Controller> controller,
                 TraceWriter* trace, WorldCache* cache)
    : Rollout(model, scenario, world_config(scenario), std::move(controller), trace, cache) {}

Rollout::Rollout(const sim::A1Model& model, const Scenario& scenario, const sim::WorldConfig& world,
                 std::unique_ptr<Controller> controller, TraceWriter* trace, WorldCache* cache)
    : scenario_(validated(scenario)),
      model_(model),
      world_config_(world),
      own_cache_(cache ? nullptr : std::make_unique<WorldCache>(1)),
      cache_(cache ? cache : own_cache_.get()),
      controller_(std::move(controller)),
      trace_(trace),
      total_(static_cast<long>(scenario_.duration / scenario_.dt + 0.5)) {
  if (scenario_.push.impulse != 0) {
    push_begin_ = static_cast<long>(scenario_.push.time / scenario_.dt + 0.5);
    push_end_ = push_begin_ + std::max(1L, static_cast<long>(scenario_.push.duration / scenario_.dt + 0.5));
  }
  for (double t : scenario_.checkpoints) checkpoints_.push_back(static_cast<long>(t / scenario_.dt + 0.5));
}

Rollout::~Rollout() = default;

void Rollout::start() {
  if (metrics_ || failure_) throw std::logic_error("Rollout::start called twice");
  if (trace_) trace_->begin(*controller_);
  const SettledWorld settled = cache_->settled(model_, scenario_.backend, world_config_);
  world_ = settled.world;
  if (settled.failure) {
    failure_ = failed_run(settled.failure->reason, world_->state().t, 0);
    return;
  }
  metrics_.emplace(scenario_, controller_->terms(), world_->state(), world_->config().torque_limit);
  if (!scenario_.schedule.empty()) segments_.emplace(scenario_, world_->state());
}

void Rollout::resume(RolloutState state) {
  if (metrics_ || failure_) throw std::logic_error("Rollout::resume after start");
  if (trace_) throw std::logic_error("Rollout::resume with a trace (its first rows are another run's)");
  if (state.k > total_) throw std::logic_error("Rollout::resume from a state past this run's end");
  const SettledWorld settled = cache_->settled(model_, scenario_.backend, world_config_);
  world_ = settled.world;
  if (settled.failure) {
    failure_ = failed_run(settled.failure->reason, world_->state().t, 0);
    return;
  }
  k_ = state.k;
  while (next_checkpoint_ < checkpoints_.size() && checkpoints_[next_checkpoint_] <= k_) ++next_checkpoint_;
  restore_at_checkpoint(*state.world);
  controller_ = std::move(state.controller);
  metrics_.emplace(std::move(state.metrics));
  metrics_->rebind(scenario_);
  in_ = state.in;
}

std::optional<RolloutState> Rollout::suspend() const {
  if (!metrics_ || failure_ || segments_ || trace_ || !finished()) return std::nullopt;
  const bool at_checkpoint = !checkpoints_.empty() && checkpoints_.back() == k_;
  if (!at_checkpoint && !(scenario_.stop_on_fall && metrics_->eq18_fired())) return std::nullopt;
  std::unique_ptr<Controller> controller = controller_->clone();
  if (!controller) return std::nullopt;
  return RolloutState{world_->snapshot(), std::move(controller), *metrics_, in_, k_};
}

void Rollout::restore_at_checkpoint(const sim::WorldSnapshot& snapshot) {
  world_->restore(snapshot);
  if (k_ > push_begin_ && k_ < push_end_) apply_push_force();
}

void Rollout::before_step() {
  if (next_checkpoint_ < checkpoints_.size() && checkpoints_[next_checkpoint_] == k_) {
    ++next_checkpoint_;
    restore_at_checkpoint(*world_->snapshot());
  }
}

void Rollout::require_running() const {
  if (!metrics_ || finished()) throw std::logic_error("Rollout::step outside start() .. finished()");
}

void Rollout::step() {
  require_running();
  before_step();
  sense(world_->state(), in_);
  const gaits::ControllerOutput& out = controller_->update(in_);
  apply_push();
  after_step(out, world_->step(out.tau));
}

void Rollout::step(const gaits::ControllerOutput& out) {
  require_running();
  before_step();
  sense(world_->state(), in_);
  apply_push();
  after_step(out, world_->step(out.tau));
}

void Rollout::apply_push() {
  if (k_ == push_begin_)
    apply_push_force();
  else if (k_ == push_end_)
    world_->set_base_force(Eigen::Vector3d::Zero());
}

void Rollout::apply_push_force() {
  // The impulse spread evenly over the steps it acts in (eq.: J = F n dt).
  const double force = scenario_.push.impulse / (static_cast<double>(push_end_ - push_begin_) * scenario_.dt);
  world_->set_base_force(Eigen::Vector3d(0, force, 0));
}

void Rollout::after_step(const gaits::ControllerOutput& out, std::optional<sim::SimFailure> failure) {
  const long k = k_++;
  if (failure) {
    failure_ = failed_run(failure->reason, world_->state().t, k + 1);
    return;
  }
  metrics_->record(out, world_->state());
  if (segments_) segments_->record(world_->state(), controller_->phases());
  if (trace_) trace_->record(k, *controller_, out, world_->state());
}

bool Rollout::finished() const {
  return failure_ || k_ >= total_ || (scenario_.stop_on_fall && metrics_ && metrics_->eq18_fired());
}

RunResult Rollout::metrics() const {
  if (failure_) return *failure_;
  if (!metrics_) return RunResult{};
  RunResult r = metrics_->finish(world_->state());
  if (segments_) r.segments = segments_->finish(world_->state());
  return r;
}

}  // namespace gaitsweep::engine
