#pragma once
// Leg naming, order and the A1 leg geometry (fact sheet §1.6, §3).

#include <array>

#include <Eigen/Core>

namespace gaitsweep::gaits {

/// Legs in the seed's order: L0 = FR (RF), L1 = FL (LF), L2 = RR (RH), L3 = RL (LH); a leg is its index.
inline constexpr int kNumLegs = 4;

template <typename T>
using PerLeg = std::array<T, kNumLegs>;

using Vector12d = Eigen::Matrix<double, 12, 1>;  ///< motor order FR(hip, thigh, calf), FL, RR, RL

/// Side sign s of each leg: right legs are on -y.
inline constexpr PerLeg<double> kSideSign = {-1.0, +1.0, -1.0, +1.0};

inline constexpr double kHipLength = 0.0838;  ///< l1, hip (abduction) axis to thigh [m]
inline constexpr double kThighLength = 0.2;   ///< l2 [m]
inline constexpr double kCalfLength = 0.2;    ///< l3, knee to foot-sphere centre [m]

/// Knee (calf joint) limits of the model [rad]; the IK always picks the knee-backward branch q2 <= 0.
inline constexpr double kCalfLower = -2.69653369433;
inline constexpr double kCalfUpper = -0.916297857297;

/// Hip (abduction) joint positions in the trunk frame [m].
inline const PerLeg<Eigen::Vector3d>& hip_offsets() {
  static const PerLeg<Eigen::Vector3d> offsets = {
      Eigen::Vector3d(0.183, -0.047, 0), Eigen::Vector3d(0.183, 0.047, 0), Eigen::Vector3d(-0.183, -0.047, 0),
      Eigen::Vector3d(-0.183, 0.047, 0)};
  return offsets;
}

inline constexpr std::array<const char*, kNumLegs> kLegNames = {"FR", "FL", "RR", "RL"};

}  // namespace gaitsweep::gaits
