#include "engine/scenario.hpp"

#include <cmath>
#include <sstream>

#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/scenario_fields.hpp"
#include "engine/terrain_field.hpp"
#include "gaits/random.hpp"

namespace gaitsweep::engine {
namespace {

// A time as a person reads it: 6 significant digits ("7200", "1e+300"), not std::to_string's fixed digits.
std::string short_number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

void validate(const Scenario& s) {
  gaits::validate(s.params);
  if (!s.schedule.empty()) {
    gaits::validate(s.schedule);
    // Every segment holds at least one step of its own: a shorter one gets no step, and its metrics (and
    // every later segment's) would be computed from the wrong positions.
    const std::vector<gaits::ScheduleSegment>& seg = s.schedule.segments;
    for (std::size_t k = 1; k <= seg.size(); ++k) {
      const double end = k < seg.size() ? seg[k].t_start : s.duration;
      if (end - seg[k - 1].t_start < s.dt && (k < seg.size() || seg[k - 1].t_start < s.duration)) {
        std::ostringstream o;
        o << gaits::segment_name(s.schedule, k - 1);
        if (!gaits::from_speed_command(s.schedule)) o << " (t = " << seg[k - 1].t_start << " s)";
        o << " lasts " << end - seg[k - 1].t_start << " s, less than one step (dt = " << s.dt
          << " s); accepted: segments at least one step long";
        throw ConfigError(o.str());
      }
    }
    const gaits::ScheduleSegment& last = s.schedule.segments.back();
    if (last.t_start >= s.duration)
      throw ConfigError(gaits::from_speed_command(s.schedule)
                            ? gaits::segment_name(s.schedule, s.schedule.segments.size() - 1) +
                                  " is not before the run's end (duration = " + short_number(s.duration) +
                                  " s); give the run a longer duration or end the speed command's ramp sooner"
                            : "schedule.segments[" + std::to_string(s.schedule.segments.size() - 1) +
                                  "].t = " + short_number(last.t_start) +
                                  " s is not before the run's end (duration = " + short_number(s.duration) +
                                  " s); give the run a longer duration");
  }
  for (std::size_t i = 0; i < s.checkpoints.size(); ++i) {
    const double t = s.checkpoints[i];
    if (!(t > (i == 0 ? 0.0 : s.checkpoints[i - 1])) || t > s.duration + 0.5 * s.dt)
      throw ConfigError(
          "checkpoints[" + std::to_string(i) + "] = " + short_number(t) +
          " s is invalid; expected increasing times in (0, duration = " + short_number(s.duration) + " s]");
  }
  for (const ScenarioField& f : scenario_fields())
    if (f.kind == FieldKind::real || f.kind == FieldKind::whole)
      gaits::require_in_range(f.key, f.get(s).get<double>(), f.min, f.max, f.unit);
  if (!sim::backend_available(s.backend))
    throw ConfigError(
        "backend = '" + std::string(engine::name_of(s.backend)) +
        "' is not built into this gaitsweep (install libmujoco-dev and rebuild); accepted here: bullet");
}

void require_push_within_run(const Scenario& s) {
  if (s.push.impulse == 0 || s.push.time + s.push.duration < s.duration) return;
  std::ostringstream o;
  o << "push.time = " << s.push.time << " s with push.duration = " << s.push.duration << " s ends at "
    << s.push.time + s.push.duration << " s, not before the run's end (duration = " << s.duration
    << " s); accepted: a push that ends before the run does";
  throw ConfigError(o.str());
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
