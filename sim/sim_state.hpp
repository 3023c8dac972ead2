#pragma once
// What the simulation exposes after each step: plain values, no Bullet types.

#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/types.hpp"

namespace gaitsweep::sim {

/// Roll, pitch, yaw of an orientation as x-y-z Euler angles, as PyBullet's getEulerFromQuaternion [rad].
[[nodiscard]] inline Eigen::Vector3d roll_pitch_yaw(const Eigen::Quaterniond& e) {
  const double sinp = 2.0 * (e.w() * e.y() - e.z() * e.x());
  return {std::atan2(2.0 * (e.w() * e.x() + e.y() * e.z()), 1.0 - 2.0 * (e.x() * e.x() + e.y() * e.y())),
          std::asin(sinp < -1.0 ? -1.0 : (sinp > 1.0 ? 1.0 : sinp)),
          std::atan2(2.0 * (e.w() * e.z() + e.x() * e.y()), 1.0 - 2.0 * (e.y() * e.y() + e.z() * e.z()))};
}

struct FootState {
  bool contact = false;       ///< any contact point with the ground or a terrain box
  double normal_force = 0.0;  ///< summed normal force of those points [N]
  /// The ground's whole force on the foot (normal and friction) summed over those points, world frame [N].
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();  ///< foot-sphere centre in the world frame [m]
};

struct SimState {
  double t = 0.0;                         ///< simulated time since the end of settling [s]
  JointVector q = JointVector::Zero();    ///< joint angles [rad]
  JointVector qd = JointVector::Zero();   ///< joint velocities [rad/s]
  JointVector tau = JointVector::Zero();  ///< torques applied in the last step, after clipping [N m]

  Eigen::Vector3d p_world_base = Eigen::Vector3d::Zero();  ///< trunk frame origin in the world [m]
  Eigen::Quaterniond quat_world_base = Eigen::Quaterniond::Identity();
  Eigen::Matrix3d R_world_base = Eigen::Matrix3d::Identity();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();      ///< roll, pitch, yaw (x-y-z Euler, as PyBullet) [rad]
  Eigen::Vector3d v_world = Eigen::Vector3d::Zero();  ///< trunk origin linear velocity, world frame [m/s]
  Eigen::Vector3d omega_world = Eigen::Vector3d::Zero();  ///< angular velocity, world frame [rad/s]
  Eigen::Vector3d v_base = Eigen::Vector3d::Zero();       ///< linear velocity in the base frame [m/s]
  Eigen::Vector3d omega_base = Eigen::Vector3d::Zero();   ///< angular velocity in the base frame [rad/s]

  std::array<FootState, kNumLegs> feet{};  ///< FR, FL, RR, RL
};

}  // namespace gaitsweep::sim
