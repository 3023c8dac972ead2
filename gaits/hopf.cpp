#include "gaits/hopf.hpp"

#include <cmath>
#include <numbers>

#include "gaits/random.hpp"

namespace gaitsweep::gaits {

double natural_frequency(const HopfParams& p, double theta) {
  return theta < std::numbers::pi ? p.omega_swing : p.omega_stance;
}

double cycle_phase(const HopfParams& p, double theta) {
  const double th = wrap_2pi(theta);
  const double t_swing = std::numbers::pi / p.omega_swing, t_stance = std::numbers::pi / p.omega_stance;
  const double elapsed =
      th < std::numbers::pi ? th / p.omega_swing : t_swing + (th - std::numbers::pi) / p.omega_stance;
  return wrap_2pi(2 * std::numbers::pi * elapsed / (t_swing + t_stance));
}

HopfRates hopf_rates(const HopfParams& p, const PhaseOffsets& phi, const HopfState& s,
                     const Eigen::Vector4d& normal_force) {
  HopfRates d;
  for (int i = 0; i < 4; ++i) {
    d.r_dot[i] = p.alpha * (p.mu - s.r[i] * s.r[i]) * s.r[i];
    double coupling = 0.0;
    for (int j = 0; j < 4; ++j)
      if (j != i) coupling += s.r[j] * p.w * std::sin(s.theta[j] - s.theta[i] - phi(i, j));
    d.theta_dot[i] = natural_frequency(p, wrap_2pi(s.theta[i])) + coupling;
    if (p.sigma > 0) d.theta_dot[i] -= p.sigma * normal_force[i] * std::cos(s.theta[i]);  // Tegotae
  }
  return d;
}

HopfState hopf_step(const HopfParams& p, const PhaseOffsets& phi, const HopfState& s, double dt,
                    Integrator integrator, const Eigen::Vector4d& normal_force) {
  HopfState next;
  if (integrator == Integrator::euler) {
    const HopfRates k = hopf_rates(p, phi, s, normal_force);
    next.r = s.r + dt * k.r_dot;
    next.theta = s.theta + dt * k.theta_dot;
  } else {
    auto advance = [&](const HopfRates& k, double h) {
      HopfState x;
      x.r = s.r + h * k.r_dot;
      x.theta = s.theta + h * k.theta_dot;
      return x;
    };
    const HopfRates k1 = hopf_rates(p, phi, s, normal_force);
    const HopfRates k2 = hopf_rates(p, phi, advance(k1, dt / 2), normal_force);
    const HopfRates k3 = hopf_rates(p, phi, advance(k2, dt / 2), normal_force);
    const HopfRates k4 = hopf_rates(p, phi, advance(k3, dt), normal_force);
    next.r = s.r + dt / 6 * (k1.r_dot + 2 * k2.r_dot + 2 * k3.r_dot + k4.r_dot);
    next.theta = s.theta + dt / 6 * (k1.theta_dot + 2 * k2.theta_dot + 2 * k3.theta_dot + k4.theta_dot);
  }
  for (int i = 0; i < 4; ++i) next.theta[i] = wrap_2pi(next.theta[i]);
  return next;
}

HopfState initial_hopf_state(const PhaseOffsets& phi, std::uint64_t seed, double r_min, double r_max) {
  SplitMix64 rng(seed);
  HopfState s;
  for (int i = 0; i < 4; ++i) {
    s.r[i] = rng.uniform(r_min, r_max);
    s.theta[i] = wrap_2pi(phi(0, i));
  }
  return s;
}

}  // namespace gaitsweep::gaits
