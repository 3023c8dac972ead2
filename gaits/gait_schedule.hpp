#pragma once
// Gait transitions on command: a schedule of gait parameter sets in time, and the blend that carries the CPG
// from one set to the next without a jump (our extension past the seed, issue 28).
//
// What stays continuous through a switch: the oscillator state (r, theta) is never reset, only the
// parameters of eq. 1 and eq. 8-15 move, so the foot targets, the phases and the torques are continuous.
// Every real parameter moves from the old value to the new one along a smoothstep over `blend` seconds
// (its rate is continuous too); the phase offsets move leg by leg along the shorter arc, so phi stays a
// consistent matrix at every instant (gaits/gait.hpp). Discrete choices (the gait's label, the direction,
// heading control, the integrator) take the new value at the blend's midpoint; the tracker must be the
// same in every segment.

#include <optional>
#include <string>
#include <vector>

#include "gaits/gait_params.hpp"

namespace gaitsweep::gaits {

struct ScheduleSegment {
  double t_start = 0.0;             ///< when this segment is commanded [s]; the first starts at 0
  std::string label;                ///< what the segment runs, for reports ("walk", "trot/fast", ...)
  GaitParams params;                ///< what the CPG runs once the blend into it has ended
  std::optional<double> v_command;  ///< the commanded speed that chose this segment [m/s], if any
};

struct GaitSchedule {
  double blend = 0.5;  ///< how long a switch takes [s]; 0 switches in one step
  std::vector<ScheduleSegment> segments;
  [[nodiscard]] bool empty() const { return segments.empty(); }
};

/// The parameters a fraction s in [0, 1] of the way from a to b (s = 0: a, s = 1: b), as the header says.
[[nodiscard]] GaitParams blend_params(const GaitParams& a, const GaitParams& b, double s);

/// The smoothstep 3u^2 - 2u^3 of u clamped to [0, 1]: the blend's progress at a fraction u of its time.
[[nodiscard]] double smoothstep(double u);

/// The index of the segment commanded at time t: the last one with t_start <= t.
[[nodiscard]] int segment_at(const GaitSchedule& schedule, double t);

/// Whether the parameters at time t are a blend (t within `blend` of a segment's start, that segment not
/// the first).
[[nodiscard]] bool blending_at(const GaitSchedule& schedule, double t);

/// The parameters in effect at time t: segment k's, reached from segment k-1's over [t_k, t_k + blend].
[[nodiscard]] GaitParams params_at(const GaitSchedule& schedule, double t);

/// Whether a speed command made the segments (engine/schedule_json.hpp's speed form): each has a v_command.
[[nodiscard]] bool from_speed_command(const GaitSchedule& schedule);
/// Segment k as errors name it: "schedule.segments[k]" where the user wrote the segments; where a speed
/// command made them, the switch a user can find in what they wrote: "the speed command's switch to trot at
/// t = 4.28571 s (v = 0.6 m/s)", for k = 0 "the speed command's first gait, walk (v = 0.3 m/s)".
[[nodiscard]] std::string segment_name(const GaitSchedule& schedule, std::size_t k);

/// Throws ConfigError naming the first bad field: no segments, a first segment not at t = 0, segments not
/// at least `blend` apart, a negative blend, a segment whose parameters are invalid, or a tracker that is
/// not the first segment's.
void validate(const GaitSchedule& schedule);

}  // namespace gaitsweep::gaits
