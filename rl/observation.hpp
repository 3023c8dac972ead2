#pragma once
// What a policy observes (section III.C): the 28-D space of III.C.1a, the 37-D space the seed's authors
// trained the straight task with (their LR_BASE: the 28 and the base's state), and the 73-D space of
// III.C.2a, index by index, with the seed's bounds.
//
//  index    28-D (joints)                  37-D (base) adds                  73-D (full) adds
//  0-11     q, motor order FR(hip, thigh, calf), FL, RR, RL [rad]
//  12-23    q_dot, same order [rad/s]
//  24-27    base orientation, quaternion (x, y, z, w) as PyBullet
//  28-30                                   base position, world [m]
//  31-33                                   base linear velocity, world [m/s]
//  34-36                                   base angular velocity, base frame
//                                          (roll, pitch, yaw rates) [rad/s]
//  37-48                                                                     foot positions, leg frames (FK),
//                                                                            FR FL RR RL [m]
//  49-60                                                                     foot velocities, leg frames
//                                                                            (J q_dot) [m/s]
//  61-72                                                                     foot contact forces, base frame
//                                                                            (the ground's normal and
//                                                                            friction force on each foot; 0
//                                                                            in the air) [N]
//
// 12 + 12 + 4 = 28; 28 + 3 + 3 + 3 = 37; 37 + 12 + 12 + 12 = 73. The seed's text gives 28-D for the straight
// task, but the trainings its authors list in their own evaluation script (those the report used) all say
// LR_BASE. The seed lists the 73-D contents but not their sizes; a contact force per foot (what the pressure
// sensors it names would give) is our reading of its "contact information" that makes the sum 73.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "sim/sim_state.hpp"

namespace gaitsweep::rl {

enum class ObservationSpace { joints28, base37, full73 };
/// The observation spaces' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 3> enum_names(ObservationSpace) {
  return {"joints28", "base37", "full73"};
}

[[nodiscard]] int observation_size(ObservationSpace s);
/// The name of every index ("q_FR_hip", "quat_x", "foot_force_RL_z", ...).
[[nodiscard]] std::vector<std::string> observation_names(ObservationSpace s);

struct ObservationBounds {
  Eigen::VectorXd lo, hi;
};
/// The seed's bounds: joint angles around the defaults (hip 0 +- 0.2, thigh pi/4 +- 0.4, calf -pi/2 +- 0.4
/// rad, the framework's values of its 11.5 and 23 degrees), joint velocities +-21 rad/s, quaternion +-1, base
/// x and y unbounded and z in [0, 1] m, linear velocity +-5 m/s, angular velocity +-2 rad/s roll and pitch
/// and +-1 rad/s yaw; foot positions +-0.5 m (the leg's reach), foot velocities +-20 m/s, contact forces
/// +-1000 N.
[[nodiscard]] ObservationBounds observation_bounds(ObservationSpace s);

/// The observation of a state, unbounded and noise-free. out has observation_size(s) entries.
void observe(const sim::SimState& state, ObservationSpace s, Eigen::Ref<Eigen::VectorXd> out);

}  // namespace gaitsweep::rl
