#include "sim/physics_world.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gaitsweep::sim {

JointVector settling_torque(const Settling& settling, const WorldConfig& config, const SimState& state) {
  JointVector q_target;
  for (int leg = 0; leg < 4; ++leg) q_target.segment<3>(3 * leg) = config.init_leg_q;
  return settling.kp * (q_target - state.q) - settling.kd * state.qd;
}

namespace {

SimFailure failure_at(const std::string& what, double t) {
  std::ostringstream o;
  o << what << " at t = " << t << " s";
  return SimFailure{o.str()};
}

}  // namespace

std::optional<SimFailure> check_state(const SimState& s) {
  if (!s.q.allFinite()) return failure_at("non-finite joint angle", s.t);
  if (!s.qd.allFinite()) return failure_at("non-finite joint velocity", s.t);
  if (!s.p_world_base.allFinite()) return failure_at("non-finite base position", s.t);
  if (!s.v_world.allFinite() || !s.omega_world.allFinite())
    return failure_at("non-finite base velocity", s.t);
  if (s.v_world.norm() > kExplodedSpeed)
    return failure_at("simulation blew up (trunk speed above 50 m/s)", s.t);
  return std::nullopt;
}

std::optional<SimFailure> PhysicsWorld::step(const JointVector& tau) {
  const double lim = config().torque_limit;
  JointVector clipped;
  for (int i = 0; i < 12; ++i) {
    if (!std::isfinite(tau[i]))
      return failure_at("non-finite torque command on motor " + std::to_string(i), state().t);
    clipped[i] = std::clamp(tau[i], -lim, lim);
  }
  advance(clipped);
  return check_state(state());
}

std::optional<SimFailure> PhysicsWorld::settle(const Settling& settling) {
  for (int i = 0; i < settling.steps; ++i)
    if (auto failure = step(settling_torque(settling, config(), state()))) return failure;
  set_time(0.0);
  return std::nullopt;
}

}  // namespace gaitsweep::sim
