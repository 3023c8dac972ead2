#pragma once
// The six gaits of the seed as phase-offset matrices (eq. 2-7), and the checks a user-supplied matrix must
// pass.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "gaits/legs.hpp"

namespace gaitsweep::gaits {

enum class Gait { trot, walk, bound, pace, pronk, gallop, custom };

/// phi(i, j): desired phase of oscillator j minus phase of oscillator i [rad], legs FR, FL, RR, RL.
using PhaseOffsets = Eigen::Matrix4d;

inline constexpr std::array<Gait, 6> kSeedGaits = {Gait::trot, Gait::walk,  Gait::bound,
                                                   Gait::pace, Gait::pronk, Gait::gallop};

/// The gaits' names, in enumerator order (engine/enum_names.hpp turns names and values into each other).
constexpr std::array<std::string_view, 7> enum_names(Gait) {
  return {"trot", "walk", "bound", "pace", "pronk", "gallop", "custom"};
}

/// Eq. 2-7: the seed's phase-offset matrix of a named gait (not `custom`).
[[nodiscard]] PhaseOffsets phase_offsets(Gait g);

/// Throws ConfigError unless phi is antisymmetric and consistent (phi_ik = phi_ij + phi_jk) modulo 2π, to
/// 1e-9.
void validate_phase_offsets(const PhaseOffsets& phi);

/// Groups of legs whose contacts should coincide (eq. 16's o_fb): trot {FR,RL},{FL,RR}; bound
/// {FR,FL},{RR,RL}; pace {FR,RR},{FL,RL}; pronk all four; none for walk, gallop and custom.
[[nodiscard]] std::vector<std::vector<int>> synchronized_groups(Gait g);

/// Wraps an angle to [0, 2π).
[[nodiscard]] double wrap_2pi(double angle);
/// Wraps an angle to (-π, π].
[[nodiscard]] double wrap_pi(double angle);

}  // namespace gaitsweep::gaits
