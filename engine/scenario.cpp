#include "engine/scenario.hpp"

#include <cmath>
#include <sstream>

#include "engine/config_error.hpp"
#include "engine/terrain_field.hpp"
#include "gaits/random.hpp"

namespace gaitsweep::engine {
std::string_view to_string(TerrainKind t) {
  return t == TerrainKind::flat ? "flat" : "boxes";
}

TerrainKind terrain_from_string(std::string_view name) {
  if (name == "flat") return TerrainKind::flat;
  if (name == "boxes") return TerrainKind::boxes;
  throw ConfigError("terrain = '" + std::string(name) + "' is unknown; accepted: flat, boxes");
}

void validate(const Scenario& s) {
  gaits::validate(s.params);
  gaits::require_in_range("duration", s.duration, 1e-3, 3600, "s");
  gaits::require_in_range("dt", s.dt, 1e-5, 0.01, "s");
  gaits::require_in_range("payload", s.payload_mass, 0, 8, "kg");
  gaits::require_in_range("friction", s.ground_friction, 0, 10, "-");
  gaits::require_in_range("iterations", s.solver_iterations, 1, 10000, "");
  gaits::require_in_range("objective.w_bv", s.objective.w_bv, -1e6, 1e6, "");
  gaits::require_in_range("objective.w_fw", s.objective.w_fw, -1e6, 1e6, "");
  gaits::require_in_range("objective.w_fb", s.objective.w_fb, -1e6, 1e6, "");
  gaits::require_in_range("cot.mass", s.cot.mass, 1e-3, 1e3, "kg");
  gaits::require_in_range("cot.g", s.cot.g, 1e-3, 100, "m/s^2");
}

sim::WorldConfig world_config(const Scenario& s) {
  sim::WorldConfig c;
  c.dt = s.dt;
  c.solver.iterations = s.solver_iterations;
  c.ground_friction = s.ground_friction;
  c.merge_fixed_links = s.merge_fixed_links;
  gaits::SplitMix64 rng(gaits::derive_seed(s.seed, 1));
  if (s.terrain == TerrainKind::boxes) c.terrain = random_box_field(gaits::derive_seed(s.seed, 2));
  if (s.payload_mass > 0) {
    c.payload.mass = s.payload_mass;
    c.payload.p_trunk =
        Eigen::Vector3d(rng.uniform(-0.15, 0.15), rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05));
  }
  return c;
}

}  // namespace gaitsweep::engine
