#pragma once
// Settle once, reuse the world: every run starts from its world's settled snapshot (sim::WorldSnapshot),
// whether the world was just built and settled or is one this thread built for an earlier run with the same
// world. The post-settle state depends only on the world (model, backend, terrain, payload, friction,
// solver), never on the gait, so a search's runs share it. Both paths restore the same snapshot, so their
// physics is bit-identical (tests/engine/world_cache_test.cpp).

#include <cstddef>
#include <list>
#include <memory>
#include <optional>

#include "sim/a1_model.hpp"
#include "sim/physics_world.hpp"
#include "sim/world_config.hpp"
#include "sim/world_factory.hpp"

namespace gaitsweep::engine {

/// A world at t = 0, settled, restored from its settled snapshot; or the settling's failure.
struct SettledWorld {
  sim::PhysicsWorld* world = nullptr;
  std::optional<sim::SimFailure> failure;
};

/// A few settled worlds of one thread, most recently used first. Not thread-safe: one per thread.
class WorldCache {
 public:
  explicit WorldCache(std::size_t capacity = 4) : capacity_(capacity) {}
  /// The world for (model, backend, config), settled and restored. The pointer stays valid until the next
  /// call. Throws ModelError like sim::make_world.
  SettledWorld settled(const sim::A1Model& model, sim::Backend backend, const sim::WorldConfig& config);
  [[nodiscard]] std::size_t builds() const { return builds_; }  ///< worlds built so far
  [[nodiscard]] std::size_t reuses() const { return reuses_; }  ///< runs that reused a world

 private:
  /// A world is known by what it was built from, by contents (another model at a reused address, or one
  /// edited in place, is another world): the model, the backend and the config, each compared with ==.
  struct Entry {
    sim::A1Model model;
    sim::Backend backend;
    sim::WorldConfig config;
    std::unique_ptr<sim::PhysicsWorld> world;
    std::unique_ptr<sim::WorldSnapshot> settled;
  };
  std::size_t capacity_;
  std::list<Entry> entries_;
  std::unique_ptr<sim::PhysicsWorld> failed_;  // the last world that failed to settle, kept for its state
  std::size_t builds_ = 0, reuses_ = 0;
};

}  // namespace gaitsweep::engine
