#include "engine/world_cache.hpp"

#include <sstream>

namespace gaitsweep::engine {
namespace {

void put(std::ostringstream& o, const Eigen::Vector3d& v) {
  o << v.x() << ',' << v.y() << ',' << v.z() << ';';
}

}  // namespace

std::string world_key(const sim::A1Model& model, sim::Backend backend, const sim::WorldConfig& c) {
  std::ostringstream o;
  o.precision(17);
  o << &model << ';' << static_cast<int>(model.inertia_mode) << ';' << static_cast<int>(backend) << ';'
    << c.dt << ';' << c.gravity << ';' << c.solver.iterations << ';' << c.solver.erp2 << ';'
    << c.solver.friction_erp << ';' << c.solver.warmstarting_factor << ';' << c.solver.residual_threshold
    << ';' << c.solver.linear_slop << ';' << c.robot_friction << ';' << c.ground_friction << ';'
    << c.self_collision << ';' << c.prune_self_collision << ';' << c.group_joint_limits << ';'
    << c.torque_limit << ';' << c.max_coordinate_velocity << ';' << c.count_solver_iterations << ';'
    << c.merge_fixed_links << ';';
  put(o, c.init_position);
  put(o, c.init_leg_q);
  o << c.payload.mass << ';';
  put(o, c.payload.p_trunk);
  for (const sim::TerrainBox& b : c.terrain.boxes) {
    put(o, b.center);
    put(o, b.half_extents);
    put(o, b.rpy);
  }
  return o.str();
}

SettledWorld WorldCache::settled(const sim::A1Model& model, sim::Backend backend,
                                 const sim::WorldConfig& config) {
  const std::string key = world_key(model, backend, config);
  for (auto it = entries_.begin(); it != entries_.end(); ++it) {
    if (it->key != key) continue;
    entries_.splice(entries_.begin(), entries_, it);  // most recently used first
    Entry& e = entries_.front();
    e.world->restore(*e.settled);
    ++reuses_;
    return {e.world.get(), std::nullopt};
  }
  Entry e{key, sim::make_world(backend, model, config), nullptr};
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
