#include "engine/scenario.hpp"

#include <cmath>
#include <sstream>

#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/scenario_fields.hpp"
#include "engine/terrain_field.hpp"
#include "gaits/random.hpp"

namespace gaitsweep::engine {
void validate(const Scenario& s) {
  gaits::validate(s.params);
  if (!s.schedule.empty()) {
    gaits::validate(s.schedule);
    const gaits::ScheduleSegment& last = s.schedule.segments.back();
    if (last.t_start >= s.duration)
      throw ConfigError("schedule.segments[" + std::to_string(s.schedule.segments.size() - 1) +
                        "].t = " + std::to_string(last.t_start) +
                        " s is not before the run's end (duration = " + std::to_string(s.duration) +
                        " s); give the run a longer duration");
  }
  for (std::size_t i = 0; i < s.checkpoints.size(); ++i) {
    const double t = s.checkpoints[i];
    if (!(t > (i == 0 ? 0.0 : s.checkpoints[i - 1])) || t > s.duration + 0.5 * s.dt)
      throw ConfigError(
          "checkpoints[" + std::to_string(i) + "] = " + std::to_string(t) +
          " s is invalid; expected increasing times in (0, duration = " + std::to_string(s.duration) + " s]");
  }
  for (const ScenarioField& f : scenario_fields())
    if (f.kind == FieldKind::real || f.kind == FieldKind::whole)
      gaits::require_in_range(f.key, f.get(s).get<double>(), f.min, f.max, f.unit);
  if (!sim::backend_available(s.backend))
    throw ConfigError(
        "backend = '" + std::string(engine::name_of(s.backend)) +
        "' is not built into this gaitsweep (install libmujoco-dev and rebuild); accepted here: bullet");
}

sim::WorldConfig world_config(const Scenario& s) {
  sim::WorldConfig c;
  c.dt = s.dt;
  c.solver.iterations = s.solver_iterations;
  c.ground_friction = s.ground_friction;
  c.merge_fixed_links = s.merge_fixed_links;
  gaits::SplitMix64 rng(gaits::derive_seed(s.seed, 1));
  if (s.terrain == TerrainKind::boxes)
    c.terrain = random_box_field(gaits::derive_seed(s.seed, 2), s.box_height);
  if (s.payload_mass > 0) {
    c.payload.mass = s.payload_mass;
    c.payload.p_trunk =
        Eigen::Vector3d(rng.uniform(-0.15, 0.15), rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05));
  }
  return c;
}

}  // namespace gaitsweep::engine
