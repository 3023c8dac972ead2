#pragma once
// The MuJoCo peer, side by side: the standing robot and the trot preset in MuJoCo, timed like ours.
// Available when built with Debian's libmujoco-dev (GAITSWEEP_HAVE_MUJOCO).

#include <string>

namespace gaitsweep::engine {

struct PeerFigures {
  std::string version;
  double standing_steps_per_s = 0;  ///< joint PD at the start pose, after settling
  double trot_steps_per_s = 0;      ///< the trot preset's full loop (sense, control, step)
  double trot_v_base = 0;           ///< [m/s], a sanity check that the peer walks
  bool trot_fell = false;           ///< framework rule
};

/// Runs `steps` standing steps and a trot of `seconds` in MuJoCo.
[[nodiscard]] PeerFigures mujoco_peer(int steps, double seconds);

}  // namespace gaitsweep::engine
