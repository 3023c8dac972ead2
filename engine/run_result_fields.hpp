#pragma once
// Every metric of a RunResult with its JSON key, declared once: for_each_metric visits them in order, and
// both the JSON writer and the reader (engine/run_result_json.cpp) are visitors. Adding a metric: a member in
// run_result.hpp, a line here, its computation in metrics.cpp.

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/run_result.hpp"

namespace gaitsweep::engine {

/// Calls v(key, member) for every metric but status, failure and legs (written by run_result_json.cpp).
/// R is RunResult or const RunResult.
template <class R, class V>
void for_each_metric(R& r, V&& v) {
  v("t_end", r.t_end);
  v("steps", r.steps);
  v("v_base", r.v_base);
  v("v_forward", r.v_forward);
  v("displacement_x", r.displacement_x);
  v("displacement_y", r.displacement_y);
  v("final_yaw", r.final_yaw);
  v("x0", r.x0);
  v("xf", r.xf);
  v("stance_time", r.stance_time);
  v("swing_time", r.swing_time);
  v("duty_cycle", r.period_T);  // the seed calls the gait period T its "duty cycle"
  v("duty_ratio", r.duty_ratio);
  v("cot", r.cot);
  v("cot_mass", r.cot_mass);
  v("cot_g", r.cot_g);
  v("energy", r.energy);
  v("mean_power", r.mean_power);
  const char* axes[3] = {"dx", "dy", "dz"};
  const char* joints[3] = {"dq0", "dq1", "dq2"};
  for (int a = 0; a < 3; ++a) {
    v(std::string(axes[a]) + "_L0", r.foot_error_L0[a]);
    v(std::string(joints[a]) + "_L0", r.joint_error_L0[a]);
    v(std::string(axes[a]), r.foot_error_mean[a]);
    v(std::string(joints[a]), r.joint_error_mean[a]);
  }
  v("o_bv", r.o_bv);
  v("o_fw", r.o_fw);
  v("o_fb", r.o_fb);
  v("w_fb", r.w_fb);
  v("w_fall", r.w_fall);
  v("objective", r.objective);
  v("fallen", r.fallen);
  v("fall_time", r.fall_time);
  v("fallen_eq18", r.fallen_eq18);
  v("eq18_time", r.eq18_time);
  v("roll_mean", r.roll_mean);
  v("roll_std", r.roll_std);
  v("roll_max_abs", r.roll_max_abs);
  v("pitch_mean", r.pitch_mean);
  v("pitch_std", r.pitch_std);
  v("pitch_max_abs", r.pitch_max_abs);
  v("yaw_error_mean", r.yaw_error_mean);
  v("yaw_error_final", r.yaw_error_final);
  v("heading_settle_time", r.heading_settle_time);
  v("vmc_fraction", r.vmc_fraction);
  v("tau_mean_abs", r.tau_mean_abs);
  v("tau_peak", r.tau_peak);
  v("saturation_time", r.saturation_time);
  v("ik_clamped_steps", r.ik_clamped_steps);
}

/// The number a result's metric `key` holds (for_each_metric's keys; a bool as 0 or 1), or nothing when it is
/// unset, not a number (an array) or no metric of that name.
[[nodiscard]] inline std::optional<double> metric_value(const RunResult& r, std::string_view key) {
  std::optional<double> out;
  for_each_metric(r, [&](const auto& name, const auto& member) {
    using M = std::decay_t<decltype(member)>;
    if (name != key) return;
    if constexpr (std::is_arithmetic_v<M>) {
      out = static_cast<double>(member);
    } else if constexpr (std::is_same_v<M, std::optional<double>>) {
      out = member;
    }
  });
  if (out && !std::isfinite(*out)) out.reset();
  return out;
}

/// The keys metric_value() answers for: every metric that is a number (or may be one).
[[nodiscard]] inline std::vector<std::string> metric_names() {
  std::vector<std::string> names;
  const RunResult r;
  for_each_metric(r, [&](const auto& name, const auto& member) {
    using M = std::decay_t<decltype(member)>;
    if constexpr (std::is_arithmetic_v<M> || std::is_same_v<M, std::optional<double>>)
      names.emplace_back(name);
  });
  return names;
}

/// Calls v(key, member) for every number of a schedule segment's metrics (label and nearest_gait are
/// written by run_result_json.cpp). S is SegmentResult or const SegmentResult.
template <class S, class V>
void for_each_segment_metric(S& s, V&& v) {
  v("t_start", s.t_start);
  v("t_end", s.t_end);
  v("v_command", s.v_command);
  v("v_forward", s.v_forward);
  v("v_base", s.v_base);
  v("energy", s.energy);
  v("cot", s.cot);
  v("fell", s.fell);
  v("fell_in_switch", s.fell_in_switch);
  v("phase_lag", s.phase_lag);
  v("phase_distance", s.phase_distance);
}

}  // namespace gaitsweep::engine
