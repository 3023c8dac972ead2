#pragma once
// From CPG state to a desired foot position in the leg frame (seed eq. 8-11).

#include <array>
#include <string_view>

#include <Eigen/Core>

namespace gaitsweep::gaits {

enum class Direction { forward, backward, left, right, diagonal };

/// The directions' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 5> enum_names(Direction) {
  return {"forward", "backward", "left", "right", "diagonal"};
}

struct FootMappingParams {
  double d_step = 0.04;  ///< step length [m]
  double h = 0.25;       ///< nominal robot height [m]
  double g_c = 0.05;     ///< maximum ground clearance in swing [m]
  double g_p = 0.01;     ///< maximum ground penetration in stance [m]
  Direction direction = Direction::forward;
  double dir_alpha = 1.0;  ///< eq. 11's alpha in [-1, 1] (diagonal only)
  double dir_beta = 0.0;   ///< eq. 11's beta in [-1, 1] (diagonal only); +1 moves to the robot's left
};

/// The (alpha, beta) of eq. 11 that a direction stands for: forward (1, 0), backward (-1, 0), left (0, 1),
/// right (0, -1), diagonal as given.
[[nodiscard]] Eigen::Vector2d direction_weights(const FootMappingParams& p);

/// Eq. 8-11: desired foot position in the leg frame for amplitude r and phase theta of a leg with side sign
/// s. The lateral offset is s * 0.0838 (the framework's sign; the seed's eq. 8 wording has it the other way).
[[nodiscard]] Eigen::Vector3d foot_position(const FootMappingParams& p, double r, double theta,
                                            double side_sign);

}  // namespace gaitsweep::gaits
