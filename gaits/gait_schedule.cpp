#include "gaits/gait_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "gaits/config_error.hpp"
#include "gaits/gait.hpp"

namespace gaitsweep::gaits {
namespace {

double lerp(double a, double b, double s) {
  return a + (b - a) * s;
}
Eigen::Vector3d lerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double s) {
  return a + (b - a) * s;
}

}  // namespace

bool from_speed_command(const GaitSchedule& schedule) {
  return !schedule.segments.empty() && schedule.segments.front().v_command.has_value();
}

std::string segment_name(const GaitSchedule& schedule, std::size_t k) {
  if (!from_speed_command(schedule) || k >= schedule.segments.size())
    return "schedule.segments[" + std::to_string(k) + "]";
  const ScheduleSegment& seg = schedule.segments[k];
  std::ostringstream o;
  o.precision(6);
  if (k == 0)
    o << "the speed command's first gait, " << seg.label << " (v = " << *seg.v_command << " m/s)";
  else
    o << "the speed command's switch to " << seg.label << " at t = " << seg.t_start
      << " s (v = " << seg.v_command.value_or(0.0) << " m/s)";
  return o.str();
}

double smoothstep(double u) {
  const double x = std::clamp(u, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

GaitParams blend_params(const GaitParams& a, const GaitParams& b, double s) {
  if (s <= 0.0) return a;
  if (s >= 1.0) return b;
  GaitParams p = s < 0.5 ? a : b;  // the discrete choices switch at the midpoint
  p.hopf.mu = lerp(a.hopf.mu, b.hopf.mu, s);
  p.hopf.alpha = lerp(a.hopf.alpha, b.hopf.alpha, s);
  p.hopf.w = lerp(a.hopf.w, b.hopf.w, s);
  p.hopf.omega_swing = lerp(a.hopf.omega_swing, b.hopf.omega_swing, s);
  p.hopf.omega_stance = lerp(a.hopf.omega_stance, b.hopf.omega_stance, s);
  p.hopf.sigma = lerp(a.hopf.sigma, b.hopf.sigma, s);
  // Each leg's phase relative to FR, along the shorter arc; phi(i, j) = psi_j - psi_i stays consistent.
  Eigen::Vector4d psi;
  for (int j = 0; j < kNumLegs; ++j) psi[j] = a.phi(0, j) + s * wrap_pi(b.phi(0, j) - a.phi(0, j));
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = 0; j < kNumLegs; ++j) p.phi(i, j) = wrap_pi(psi[j] - psi[i]);
  p.foot.d_step = lerp(a.foot.d_step, b.foot.d_step, s);
  p.foot.h = lerp(a.foot.h, b.foot.h, s);
  p.foot.g_c = lerp(a.foot.g_c, b.foot.g_c, s);
  p.foot.g_p = lerp(a.foot.g_p, b.foot.g_p, s);
  // The direction as eq. 11's (alpha, beta), so forward -> left turns through the diagonal.
  const Eigen::Vector2d ab = direction_weights(a.foot), bb = direction_weights(b.foot);
  if (ab != bb) {
    p.foot.direction = Direction::diagonal;
    p.foot.dir_alpha = lerp(ab.x(), bb.x(), s);
    p.foot.dir_beta = lerp(ab.y(), bb.y(), s);
  }
  p.joint_gains.kp = lerp(a.joint_gains.kp, b.joint_gains.kp, s);
  p.joint_gains.kd = lerp(a.joint_gains.kd, b.joint_gains.kd, s);
  p.cartesian_gains.kp = lerp(a.cartesian_gains.kp, b.cartesian_gains.kp, s);
  p.cartesian_gains.kd = lerp(a.cartesian_gains.kd, b.cartesian_gains.kd, s);
  p.k_att = lerp(a.k_att, b.k_att, s);
  p.d_att = lerp(a.d_att, b.d_att, s);
  p.psi_target = lerp(a.psi_target, b.psi_target, s);
  p.k_heading = lerp(a.k_heading, b.k_heading, s);
  return p;
}

int segment_at(const GaitSchedule& schedule, double t) {
  int k = 0;
  for (std::size_t i = 1; i < schedule.segments.size(); ++i)
    if (schedule.segments[i].t_start <= t) k = static_cast<int>(i);
  return k;
}

bool blending_at(const GaitSchedule& schedule, double t) {
  const int k = segment_at(schedule, t);
  return k > 0 && t < schedule.segments[static_cast<std::size_t>(k)].t_start + schedule.blend;
}

GaitParams params_at(const GaitSchedule& schedule, double t) {
  const auto k = static_cast<std::size_t>(segment_at(schedule, t));
  const ScheduleSegment& to = schedule.segments[k];
  if (!blending_at(schedule, t)) return to.params;
  return blend_params(schedule.segments[k - 1].params, to.params,
                      smoothstep((t - to.t_start) / schedule.blend));
}

namespace {

// Segment k's name with its label, which the speed command's names hold already.
std::string labelled(const GaitSchedule& schedule, std::size_t k) {
  return from_speed_command(schedule) ? segment_name(schedule, k)
                                      : segment_name(schedule, k) + " (" + schedule.segments[k].label + ")";
}

}  // namespace

void validate(const GaitSchedule& schedule) {
  require_in_range("schedule.blend", schedule.blend, 0.0, 60.0, "s");
  if (schedule.segments.empty())
    throw ConfigError("schedule.segments is empty; a schedule needs at least one segment (t = 0)");
  if (schedule.segments[0].t_start != 0.0)
    throw ConfigError(segment_name(schedule, 0) + ".t = " + std::to_string(schedule.segments[0].t_start) +
                      " must be 0: the first segment is what the run starts with");
  const GaitParams& first = schedule.segments[0].params;
  for (std::size_t k = 0; k < schedule.segments.size(); ++k) {
    const ScheduleSegment& seg = schedule.segments[k];
    if (k > 0) {
      const double gap = seg.t_start - schedule.segments[k - 1].t_start;
      if (!(gap >= schedule.blend) || gap <= 0) {
        std::ostringstream o;
        if (from_speed_command(schedule))
          o << segment_name(schedule, k) << " comes " << gap << " s after the switch before; expected at "
            << "least the blend, " << schedule.blend << " s: the command crosses a gait's band faster than "
            << "a switch takes (a slower speed ramp, a wider band or a shorter blend)";
        else
          o << segment_name(schedule, k) << ".t = " << seg.t_start << " s is " << gap
            << " s after the segment before; expected at least the blend, " << schedule.blend
            << " s, and more than 0";
        throw ConfigError(o.str());
      }
    }
    try {
      validate(seg.params);
    } catch (const ConfigError& e) {
      throw ConfigError(labelled(schedule, k) + ": " + e.what());
    }
    if (seg.params.controller != first.controller)
      throw ConfigError(labelled(schedule, k) + " uses another tracker than segment 0; " +
                        "a schedule keeps one tracker (controller) throughout");
  }
}

}  // namespace gaitsweep::gaits
