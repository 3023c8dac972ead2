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
  double sigma = 0.0;         ///< Tegotae feedback gain [rad/(N s)]; 0: the seed's open-loop CPG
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

/// The phase as time rather than angle: 2π times the fraction of an open-loop cycle (eq. 1 at its natural
/// frequencies) elapsed since theta = 0, in [0, 2π). theta runs at omega_swing in swing and omega_stance in
/// stance, so theta differences between legs swing within a cycle when the two differ; differences of
/// cycle_phase do not (they are the legs' footfall timing), which is what the gait metrics compare.
[[nodiscard]] double cycle_phase(const HopfParams& p, double theta);

/// Eq. 1: r_dot_i = alpha (mu - r_i^2) r_i;  theta_dot_i = omega_i + sum_j r_j w sin(theta_j - theta_i -
/// phi_ij), plus, with sigma > 0, the Tegotae term - sigma N_i cos(theta_i) of each leg's normal ground
/// reaction N_i [N] (Owaki et al. 2013/2017: d phi_i/dt = omega - sigma N_i cos phi_i). The mapping onto the
/// Hopf network: Owaki's phase phi_i is our theta_i, with the same convention (swing while 0 <= theta < π,
/// where sin theta > 0 lifts the foot; stance while π <= theta < 2π), so a loaded leg is held in stance near
/// lift-off (cos > 0: slower) and hurried into it near touch-down (cos < 0: faster); r is left alone.
[[nodiscard]] HopfRates hopf_rates(const HopfParams& p, const PhaseOffsets& phi, const HopfState& s,
                                   const Eigen::Vector4d& normal_force = Eigen::Vector4d::Zero());

/// One step of length dt (forward Euler as the course framework, or classic RK4); theta wrapped to [0, 2π).
/// The normal forces (Tegotae, sigma > 0) are held over the step.
[[nodiscard]] HopfState hopf_step(const HopfParams& p, const PhaseOffsets& phi, const HopfState& s, double dt,
                                  Integrator integrator = Integrator::euler,
                                  const Eigen::Vector4d& normal_force = Eigen::Vector4d::Zero());

/// Start state: r_i uniform in [r_min, r_max) from `seed`, theta_i = phi(0, i) (the framework's choice).
[[nodiscard]] HopfState initial_hopf_state(const PhaseOffsets& phi, std::uint64_t seed, double r_min = 0.0,
                                           double r_max = 0.1);

}  // namespace gaitsweep::gaits
