#include "engine/segment_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/fall_rules.hpp"
#include "gaits/gait.hpp"

namespace gaitsweep::engine {

std::pair<gaits::Gait, double> nearest_gait(const Eigen::Vector3d& lag) {
  gaits::Gait best = gaits::Gait::trot;
  double best_d = INFINITY;
  for (gaits::Gait g : gaits::kSeedGaits) {
    const gaits::PhaseOffsets phi = gaits::phase_offsets(g);
    double d = 0;
    for (int j = 1; j < gaits::kNumLegs; ++j) d += std::abs(gaits::wrap_pi(lag[j - 1] - phi(0, j)));
    if (d < best_d) {
      best_d = d;
      best = g;
    }
  }
  return {best, best_d};
}

SegmentMeter::SegmentMeter(const Scenario& scenario, const sim::SimState& start) : scenario_(scenario) {
  const std::vector<gaits::ScheduleSegment>& segs = scenario.schedule.segments;
  acc_.resize(segs.size());
  for (std::size_t k = 0; k < segs.size(); ++k) {
    Accumulator& a = acc_[k];
    a.t_end = k + 1 < segs.size() ? segs[k + 1].t_start : scenario.duration;
    const double blend_end = segs[k].t_start + (k > 0 ? scenario.schedule.blend : 0.0);
    a.settled_from = blend_end + 0.5 * (a.t_end - blend_end);
  }
  acc_[0].x0 = start.p_world_base;
  acc_[0].started = true;
  x_last_ = start.p_world_base;
}

void SegmentMeter::record(const sim::SimState& s, const std::optional<Eigen::Vector4d>& theta) {
  // The step that ended at s.t ran in the segment commanded half a step before.
  const int k = gaits::segment_at(scenario_.schedule, s.t - 0.5 * scenario_.dt);
  if (k != current_) {
    acc_[static_cast<std::size_t>(k)].x0 = x_last_;
    acc_[static_cast<std::size_t>(k)].started = true;
    current_ = k;
  }
  Accumulator& a = acc_[static_cast<std::size_t>(k)];
  double power = 0;
  for (int i = 0; i < 12; ++i) power += std::abs(s.qd[i] * s.tau[i]);
  a.energy += power * scenario_.dt;
  // The lags as footfall timing: differences of cycle_phase under the segment's frequencies (gaits/hopf.hpp).
  if (theta && s.t >= a.settled_from) {
    const gaits::HopfParams& hopf = scenario_.schedule.segments[static_cast<std::size_t>(k)].params.hopf;
    const double fr = gaits::cycle_phase(hopf, (*theta)[0]);
    for (int j = 1; j < gaits::kNumLegs; ++j) {
      const double lag = gaits::cycle_phase(hopf, (*theta)[j]) - fr;
      a.lag_sin[j - 1] += std::sin(lag);
      a.lag_cos[j - 1] += std::cos(lag);
    }
    ++a.lag_samples;
  }
  if (fall_time_ < 0 && fallen_framework(s)) fall_time_ = s.t;
  x_last_ = s.p_world_base;
}

std::vector<SegmentResult> SegmentMeter::finish(const sim::SimState& last) const {
  const std::vector<gaits::ScheduleSegment>& segs = scenario_.schedule.segments;
  std::vector<SegmentResult> out;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const Accumulator& a = acc_[k];
    if (!a.started) break;  // the run ended before this segment began
    SegmentResult r;
    r.label = segs[k].label;
    r.t_start = segs[k].t_start;
    r.v_command = segs[k].v_command;
    const bool ongoing = static_cast<int>(k) == current_;
    r.t_end = ongoing ? std::min(a.t_end, last.t) : a.t_end;
    const Eigen::Vector3d x1 = ongoing ? last.p_world_base : acc_[k + 1].x0;
    const Eigen::Vector3d d = x1 - a.x0;
    const double T = r.t_end - r.t_start;
    r.v_forward = T > 0 ? d.x() / T : 0.0;
    r.v_base = T > 0 ? d.norm() / T : 0.0;
    r.energy = a.energy;
    const double dist = d.norm();
    if (dist > 1e-6) r.cot = a.energy / (scenario_.cot.mass * scenario_.cot.g * dist);
    r.fell = fall_time_ >= r.t_start && fall_time_ < r.t_end + 0.5 * scenario_.dt;
    r.fell_in_switch = r.fell && k > 0 && fall_time_ < r.t_start + scenario_.schedule.blend + 1.0;
    if (a.lag_samples > 0) {
      for (int j = 0; j < 3; ++j) r.phase_lag[j] = gaits::wrap_2pi(std::atan2(a.lag_sin[j], a.lag_cos[j]));
      const auto [g, dist_g] = nearest_gait(r.phase_lag);
      r.nearest_gait = std::string(enum_names(g)[static_cast<std::size_t>(g)]);
      r.phase_distance = dist_g;
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace gaitsweep::engine
