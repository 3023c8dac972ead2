#include "gaits/gait.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "gaits/config_error.hpp"

namespace gaitsweep::gaits {
namespace {
constexpr double kPi = std::numbers::pi;

// Every seed gait is consistent, so phi(i, j) = theta_j - theta_i for the phases of the first row.
PhaseOffsets from_row0(double p1, double p2, double p3) {
  const Eigen::Vector4d theta(0.0, p1, p2, p3);
  PhaseOffsets phi;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) phi(i, j) = theta[j] - theta[i];
  return phi;
}
}  // namespace

PhaseOffsets phase_offsets(Gait g) {
  switch (g) {
    case Gait::trot:
      return from_row0(kPi, kPi, 0);  // eq. 2
    case Gait::walk:
      return from_row0(kPi, 3 * kPi / 2, kPi / 2);  // eq. 3
    case Gait::bound:
      return from_row0(0, -kPi, -kPi);  // eq. 4
    case Gait::pace:
      return from_row0(kPi, 0, kPi);  // eq. 5
    case Gait::pronk:
      return from_row0(0, 0, 0);  // eq. 6
    case Gait::gallop:
      return from_row0(-kPi / 5, -6 * kPi / 5, -kPi);  // eq. 7
    case Gait::custom:
      break;
  }
  throw ConfigError("gait = 'custom' has no preset phase offsets; give phi explicitly");
}

double wrap_2pi(double a) {
  double r = std::fmod(a, 2 * kPi);
  if (r < 0) r += 2 * kPi;
  if (r >= 2 * kPi) r = 0;
  return r;
}

double wrap_pi(double a) {
  double r = wrap_2pi(a + kPi) - kPi;
  return r == -kPi ? kPi : r;
}

void validate_phase_offsets(const PhaseOffsets& phi) {
  constexpr double tol = 1e-9;
  auto off = [](double a) { return std::abs(wrap_pi(a)); };
  if (!phi.allFinite()) throw ConfigError("phi: every phase offset must be finite");
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      if (off(phi(i, j) + phi(j, i)) > tol) {
        std::ostringstream s;
        s << "phi(" << i << "," << j << ") = " << phi(i, j) << " and phi(" << j << "," << i
          << ") = " << phi(j, i) << " are not antisymmetric modulo 2π; expected phi_ij = -phi_ji";
        throw ConfigError(s.str());
      }
      for (int k = 0; k < 4; ++k)
        if (off(phi(i, k) - phi(i, j) - phi(j, k)) > tol) {
          std::ostringstream s;
          s << "phi is inconsistent: phi(" << i << "," << k << ") = " << phi(i, k) << " but phi(" << i << ","
            << j << ") + phi(" << j << "," << k << ") = " << phi(i, j) + phi(j, k)
            << " (mod 2π); expected phi_ik = phi_ij + phi_jk";
          throw ConfigError(s.str());
        }
    }
}

std::vector<std::vector<int>> synchronized_groups(Gait g) {
  switch (g) {
    case Gait::trot:
      return {{0, 3}, {1, 2}};
    case Gait::bound:
      return {{0, 1}, {2, 3}};
    case Gait::pace:
      return {{0, 2}, {1, 3}};
    case Gait::pronk:
      return {{0, 1, 2, 3}};
    default:
      return {};
  }
}

}  // namespace gaitsweep::gaits
