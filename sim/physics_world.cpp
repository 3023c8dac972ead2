#include "sim/physics_world.hpp"

namespace gaitsweep::sim {

JointVector settling_torque(const Settling& settling, const WorldConfig& config, const SimState& state) {
  JointVector q_target;
  for (int leg = 0; leg < 4; ++leg) q_target.segment<3>(3 * leg) = config.init_leg_q;
  return settling.kp * (q_target - state.q) - settling.kd * state.qd;
}

std::optional<SimFailure> PhysicsWorld::settle(const Settling& settling) {
  for (int i = 0; i < settling.steps; ++i)
    if (auto failure = step(settling_torque(settling, config(), state()))) return failure;
  set_time(0.0);
  return std::nullopt;
}

}  // namespace gaitsweep::sim
