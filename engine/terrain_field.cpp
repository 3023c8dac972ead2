#include "engine/terrain_field.hpp"

#include <numbers>

#include "gaits/random.hpp"

namespace gaitsweep::engine {

sim::Terrain random_box_field(std::uint64_t seed, double max_height) {
  gaits::SplitMix64 rng(seed);
  sim::Terrain t;
  for (int i = 0; i < 100; ++i) {
    sim::TerrainBox b;
    const double height = rng.uniform(max_height / 8, max_height);
    b.half_extents = Eigen::Vector3d(rng.uniform(0.1, 1.0) / 2, rng.uniform(0.1, 1.0) / 2, height / 2);
    b.center = Eigen::Vector3d(rng.uniform(0.5, 20.0), rng.uniform(-3.0, 3.0), height / 2);
    b.rpy = Eigen::Vector3d(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01),
                            rng.uniform(-std::numbers::pi, std::numbers::pi));
    t.boxes.push_back(b);
  }
  for (double y : {-3.0, 3.0})
    t.boxes.push_back(
        sim::TerrainBox{Eigen::Vector3d(10, y, 0.5), Eigen::Vector3d(10, 0.5, 0.5), Eigen::Vector3d::Zero()});
  return t;
}

}  // namespace gaitsweep::engine
