#pragma once
// The CPG: four coupled Hopf oscillators in polar form (seed eq. 1).

#include <array>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>

#include "gaits/gait.hpp"

namespace gaitsweep::gaits {

struct HopfParams {
  double mu = 1.0;            ///< squared target amplitude [-]; r converges to sqrt(mu)
  double alpha = 50.0;        ///< convergence rate to the limit cycle [1/s]
  double w = 1.0;             ///< coupling weight, the same for every pair [1/s]
  double omega_swing = 0.0;   ///< natural frequency while 0 <= theta < π [rad/s]
  double omega_stance = 0.0;  ///< natural frequency while π <= theta < 2π [rad/s]
};

struct HopfState {
  Eigen::Vector4d r = Eigen::Vector4d::Zero();      ///< amplitudes [-]
  Eigen::Vector4d theta = Eigen::Vector4d::Zero();  ///< phases [rad], kept in [0, 2π)
};

struct HopfRates {
  Eigen::Vector4d r_dot = Eigen::Vector4d::Zero();      ///< [1/s]
  Eigen::Vector4d theta_dot = Eigen::Vector4d::Zero();  ///< [rad/s]
};

enum class Integrator { euler, rk4 };
/// The integrators' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 2> enum_names(Integrator) {
  return {"euler", "rk4"};
}

/// omega_i of eq. 1: omega_swing in swing (0 <= theta < π), omega_stance otherwise.
[[nodiscard]] double natural_frequency(const HopfParams& p, double theta);

/// Eq. 1: r_dot_i = alpha (mu - r_i^2) r_i;  theta_dot_i = omega_i + sum_j r_j w sin(theta_j - theta_i -
/// phi_ij).
[[nodiscard]] HopfRates hopf_rates(const HopfParams& p, const PhaseOffsets& phi, const HopfState& s);

/// One step of length dt (forward Euler as the course framework, or classic RK4); theta wrapped to [0, 2π).
[[nodiscard]] HopfState hopf_step(const HopfParams& p, const PhaseOffsets& phi, const HopfState& s, double dt,
                                  Integrator integrator = Integrator::euler);

/// Start state: r_i uniform in [r_min, r_max) from `seed`, theta_i = phi(0, i) (the framework's choice).
[[nodiscard]] HopfState initial_hopf_state(const PhaseOffsets& phi, std::uint64_t seed, double r_min = 0.0,
                                           double r_max = 0.1);

}  // namespace gaitsweep::gaits
