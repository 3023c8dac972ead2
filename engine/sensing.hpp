#pragma once
// What the controller senses of the simulated robot each step: joint angles and rates, base orientation and
// yaw, foot contacts and their normal forces. The one place that maps sim::SimState to
// gaits::ControllerInput.

#include "gaits/cpg_controller.hpp"
#include "sim/sim_state.hpp"

namespace gaitsweep::engine {

inline void sense(const sim::SimState& s, gaits::ControllerInput& in) {
  in.q = s.q;
  in.q_dot = s.qd;
  in.R_world_base = s.R_world_base;
  in.yaw = s.rpy.z();
  in.omega_base = s.omega_base;
  for (int leg = 0; leg < gaits::kNumLegs; ++leg) {
    in.contact[leg] = s.feet[leg].contact;
    in.normal_force[leg] = s.feet[leg].normal_force;
  }
}

}  // namespace gaitsweep::engine
