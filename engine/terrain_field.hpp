#pragma once
// The course framework's random test terrain (fact sheet §2.8), drawn from a seed.

#include <cstdint>

#include "sim/terrain.hpp"

namespace gaitsweep::engine {

/// 100 boxes with x in [0.5, 20] m, y in [-3, 3] m, sides 0.1..1 m, heights max_height/8..max_height
/// (the framework's 0.005..0.04 m by default), roll and pitch within ±0.01 rad, yaw uniform; resting on the
/// ground. Plus two walls 20 x 1 x 1 m centred at y = ±3.
[[nodiscard]] sim::Terrain random_box_field(std::uint64_t seed, double max_height = 0.04);

}  // namespace gaitsweep::engine
