#include "engine/world_cache.hpp"

namespace gaitsweep::engine {
SettledWorld WorldCache::settled(const sim::A1Model& model, sim::Backend backend,
                                 const sim::WorldConfig& config) {
  for (auto it = entries_.begin(); it != entries_.end(); ++it) {
    if (it->backend != backend || !(it->config == config) || !(it->model == model)) continue;
    entries_.splice(entries_.begin(), entries_, it);  // most recently used first
    Entry& e = entries_.front();
    e.world->restore(*e.settled);
    ++reuses_;
    return {e.world.get(), std::nullopt};
  }
  Entry e{model, backend, config, sim::make_world(backend, model, config), nullptr};
  ++builds_;
  if (std::optional<sim::SimFailure> f = e.world->settle()) {
    failed_ = std::move(e.world);  // not kept for reuse; alive until the next call, for its state
    return {failed_.get(), f};
  }
  e.settled = e.world->snapshot();
  e.world->restore(*e.settled);
  entries_.push_front(std::move(e));
  while (entries_.size() > capacity_) entries_.pop_back();
  return {entries_.front().world.get(), std::nullopt};
}

}  // namespace gaitsweep::engine
