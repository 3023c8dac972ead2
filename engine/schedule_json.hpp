#pragma once
// A gait schedule as JSON: the "schedule" key of a scenario and `gaitsweep run --schedule FILE|NAME`.
// Two forms, both turned into segments (gaits/gait_schedule.hpp):
//
//   {"blend": 0.5, "segments": [{"t": 0, "preset": "walk"},
//                               {"t": 5, "preset": "trot", "params": {"d_step": 0.05}},
//                               {"t": 9, "params": {"omega_swing": "20pi"}}]}   // continues from trot
//
//   {"blend": 1.0, "speed": [{"t": 0, "v": 0.1}, {"t": 15, "v": 1.0}],          // a speed command
//    "gaits": [{"preset": "walk", "up_to": 0.3}, {"preset": "trot", "up_to": 0.7}, {"preset": "bound"}]}
//
// A segment starts from its preset's parameters, or without one from the segment before (the first from
// the scenario's), then applies its "params". The speed form commands a piecewise-linear speed (held after
// its last point) and starts a segment whenever it enters another gait's band. What a scenario writes is
// the first form with every parameter of every segment.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaits/gait_schedule.hpp"

namespace gaitsweep::engine {

/// Reads either form. `base` is what a first segment without a preset starts from. Throws ConfigError
/// naming `where`, the key and what is accepted. The result is not yet validated (gaits::validate).
[[nodiscard]] gaits::GaitSchedule schedule_from_json(const nlohmann::json& j, const gaits::GaitParams& base,
                                                     std::string_view where);
/// The segments form with every parameter written, which schedule_from_json reads back exactly.
[[nodiscard]] nlohmann::json schedule_to_json(const gaits::GaitSchedule& schedule);

/// The schedules shipped with gaitsweep (engine/schedules/*.json), by file stem.
[[nodiscard]] std::vector<std::string> schedule_names();
/// `--schedule`'s argument: a shipped schedule's name, or else a file's path. Throws ConfigError naming
/// both when it is neither.
[[nodiscard]] nlohmann::json schedule_argument(const std::string& name_or_path);

}  // namespace gaitsweep::engine
