#include "gaits/foot_mapping.hpp"

#include <cmath>
#include <string>

#include "gaits/config_error.hpp"
#include "gaits/legs.hpp"

namespace gaitsweep::gaits {

Eigen::Vector2d direction_weights(const FootMappingParams& p) {
  switch (p.direction) {
    case Direction::forward:
      return {1.0, 0.0};
    case Direction::backward:
      return {-1.0, 0.0};
    case Direction::left:
      return {0.0, 1.0};
    case Direction::right:
      return {0.0, -1.0};
    case Direction::diagonal:
      return {p.dir_alpha, p.dir_beta};
  }
  return {1.0, 0.0};
}

Eigen::Vector3d foot_position(const FootMappingParams& p, double r, double theta, double side_sign) {
  const double x_forward = -p.d_step * r * std::cos(theta);  // eq. 8
  const double s = std::sin(theta);
  const double z = s > 0 ? -p.h + p.g_c * s : -p.h + p.g_p * s;  // eq. 8
  const Eigen::Vector2d ab = direction_weights(p);
  return {ab.x() * x_forward, side_sign * kHipLength + ab.y() * x_forward, z};  // eq. 9-11
}

}  // namespace gaitsweep::gaits
