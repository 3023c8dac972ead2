#pragma once
// Settings of one simulated world, defaulting to the course framework's PyBullet set-up (fact sheet §2).

#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "sim/a1_model.hpp"
#include "sim/terrain.hpp"
#include "sim/types.hpp"

namespace gaitsweep::sim {

struct SolverSettings {
  int iterations = 300;  ///< PGS iterations (framework: 300 for the CPG scripts)
  double erp2 = 0.08;    ///< contact ERP
  double friction_erp = 0.2;
  double warmstarting_factor = 0.1;
  double residual_threshold = 1e-7;  ///< least-squares residual early exit; 0 disables it
  double linear_slop = 1e-5;         ///< [m]
  bool operator==(const SolverSettings&) const = default;
};

struct WorldConfig {
  double dt = 0.001;      ///< [s], one solver step per call, no sub-steps
  double gravity = -9.8;  ///< [m/s^2] along world z
  SolverSettings solver;
  double robot_friction = 1.0;   ///< lateral friction of every robot link
  double ground_friction = 1.0;  ///< of the ground and the terrain boxes (product rule)
  bool self_collision = true;    ///< all pairs except parent-child
  /// Skip the self-collision pairs that provably never come within contact distance (sim/self_collision.hpp):
  /// the same contacts, less work. Off tests every pair, as PyBullet does.
  bool prune_self_collision = true;
  /// Enter the robot's joint limits in the Bullet world as one constraint that makes their rows in the order
  /// the world would sort them in: the same physics bit for bit, less per-step work. Off enters each limit on
  /// its own, as PyBullet does (for tests and measurements).
  bool group_joint_limits = true;
  double torque_limit = 33.5;                      ///< |tau| clip per motor [N m]
  double max_coordinate_velocity = 100.0;          ///< btMultiBody default [rad/s, m/s]
  Eigen::Vector3d init_position{0.0, 0.0, 0.305};  ///< trunk origin at the start [m]
  Eigen::Vector3d init_leg_q{0.0, std::numbers::pi / 4, -std::numbers::pi / 2};  ///< (hip, thigh, calf) [rad]
  Terrain terrain;
  Payload payload;
  bool count_solver_iterations = false;  ///< record the iterations each step used (slower)
  bool merge_fixed_links = false;  ///< simulate merge_fixed_links(model): faster, not PyBullet's link layout
  /// Every setting, exactly: one field list (the members), so a field added here is compared too.
  bool operator==(const WorldConfig&) const = default;
};

/// Throws ModelError naming the first invalid field.
void validate(const WorldConfig& config);

}  // namespace gaitsweep::sim
