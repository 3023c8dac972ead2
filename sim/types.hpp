#pragma once
// Small fixed-size value types shared by the simulation interface.

#include <Eigen/Core>

namespace gaitsweep::sim {

/// 12 joint quantities in the framework's motor order: FR(hip, thigh, calf), FL(...), RR(...), RL(...).
using JointVector = Eigen::Matrix<double, 12, 1>;

/// Number of legs, in the seed's order L0 = FR, L1 = FL, L2 = RR, L3 = RL.
inline constexpr int kNumLegs = 4;

}  // namespace gaitsweep::sim
