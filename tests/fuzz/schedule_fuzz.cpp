// Fuzz target: a gait schedule as `run --schedule FILE` reads it: JSON text, the nesting limit, either form
// (segments or a speed command with gait bands), the schedule's and the scenario's checks; then, for a
// schedule they accept, what a run does with it (the parameters and segment at every step's time of its
// first seconds, the record written and read back), which must never fail.

#include <cmath>
#include <cstdint>

#include "engine/json_input.hpp"
#include "engine/presets.hpp"
#include "engine/scenario.hpp"
#include "engine/schedule_json.hpp"
#include "fuzz_input.hpp"
#include "gaits/gait_schedule.hpp"

namespace {
using namespace gaitsweep;

void use_accepted(const engine::Scenario& s) {
  const nlohmann::json written = engine::schedule_to_json(s.schedule);
  const gaits::GaitSchedule again = engine::schedule_from_json(written, s.params, "record");
  if (engine::schedule_to_json(again) != written) fuzz::fail("the schedule record does not round-trip");
  // The times a run asks about: every segment's start and blend, and a coarse sweep of the run.
  std::vector<double> times;
  for (const gaits::ScheduleSegment& seg : s.schedule.segments)
    for (double dt : {-s.dt, 0.0, s.dt, 0.5 * s.schedule.blend, s.schedule.blend})
      times.push_back(seg.t_start + dt);
  for (int k = 0; k <= 64; ++k) times.push_back(s.duration * k / 64.0);
  for (double t : times) {
    const int segment = gaits::segment_at(s.schedule, t);
    if (segment < 0 || segment >= static_cast<int>(s.schedule.segments.size()))
      fuzz::fail("segment_at outside the schedule's segments");
    const gaits::GaitParams p = gaits::params_at(s.schedule, t);
    for (const gaits::ParamInfo& f : gaits::param_table())
      if (!std::isfinite(f.get(p))) fuzz::fail("params_at gave a non-finite " + std::string(f.key));
    (void)gaits::blending_at(s.schedule, t);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::optional<engine::Scenario> accepted;
  fuzz::expect_clean_refusal([&] {
    const nlohmann::json j = engine::parse_json_input(fuzz::as_text(data, size), "fuzz.json");
    engine::Scenario s;
    s.params = engine::preset_params("trot");
    s.schedule = engine::schedule_from_json(j, s.params, "--schedule");
    gaits::validate(s.schedule);
    s.params = s.schedule.segments[0].params;
    engine::validate(s);
    accepted = s;
  });
  if (accepted) fuzz::expect_no_exception([&] { use_accepted(*accepted); });
  return 0;
}
