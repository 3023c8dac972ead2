#pragma once
// The two fall rules a run is judged by: the course framework's (a status) and the seed's eq. 18 (the
// objective's w_fall).

#include "sim/sim_state.hpp"

namespace gaitsweep::engine {

/// Framework fall rule: R22 < 0.85 (tilt over 31.8°) or trunk z < 0.18 m.
[[nodiscard]] inline bool fallen_framework(const sim::SimState& s) {
  return s.R_world_base(2, 2) < 0.85 || s.p_world_base.z() < 0.18;
}

/// Eq. 18 fall rule: trunk z < 0.13 m or z > 0.65 m.
[[nodiscard]] inline bool fallen_eq18(const sim::SimState& s) {
  return s.p_world_base.z() < 0.13 || s.p_world_base.z() > 0.65;
}

}  // namespace gaitsweep::engine
