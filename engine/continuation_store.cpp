#include "engine/continuation_store.hpp"

#include <cmath>
#include <iterator>

#include "engine/cpg_control.hpp"
#include "engine/scenario_json.hpp"

namespace gaitsweep::engine {

std::string end_state_key(const Scenario& s) {
  return to_json(s).dump();
}

bool keeps_end_state(const Scenario& s) {
  return !s.checkpoints.empty() && std::abs(s.checkpoints.back() - s.duration) < 0.5 * s.dt;
}

std::optional<std::string> continued_key(const Scenario& s) {
  if (s.checkpoints.empty()) return std::nullopt;
  Scenario prefix = s;
  while (!prefix.checkpoints.empty() && prefix.checkpoints.back() > s.duration - 0.5 * s.dt)
    prefix.checkpoints.pop_back();
  if (prefix.checkpoints.empty()) return std::nullopt;
  prefix.duration = prefix.checkpoints.back();
  return end_state_key(prefix);
}

void ContinuationStore::put(std::string key, RolloutState state) {
  const std::lock_guard lock(mutex_);
  if (capacity_ == 0) return;
  if (auto it = states_.find(key); it != states_.end()) {
    it->second.state = std::move(state);
    return;
  }
  while (states_.size() >= capacity_) {
    states_.erase(order_.front());
    order_.pop_front();
  }
  order_.push_back(key);
  states_.emplace(std::move(key), Entry{std::move(state), std::prev(order_.end())});
}

std::optional<RolloutState> ContinuationStore::take(const std::string& key) {
  const std::lock_guard lock(mutex_);
  auto it = states_.find(key);
  if (it == states_.end()) return std::nullopt;
  RolloutState state = std::move(it->second.state);
  order_.erase(it->second.order);
  states_.erase(it);
  return state;
}

std::size_t ContinuationStore::size() const {
  const std::lock_guard lock(mutex_);
  return states_.size();
}

RunResult run_continuing(const sim::A1Model& model, const Scenario& s, WorldCache& cache,
                         ContinuationStore& store) {
  Rollout rollout(model, s, make_cpg_control(s), nullptr, &cache);
  std::optional<RolloutState> from;
  if (const std::optional<std::string> key = continued_key(s)) from = store.take(*key);
  const long continued = from ? from->k : 0;
  if (from)
    rollout.resume(std::move(*from));
  else
    rollout.start();
  while (!rollout.finished()) rollout.step();
  if (keeps_end_state(s))
    if (std::optional<RolloutState> end = rollout.suspend()) store.put(end_state_key(s), std::move(*end));
  RunResult r = rollout.metrics();
  r.continued_steps = continued;
  return r;
}

}  // namespace gaitsweep::engine
