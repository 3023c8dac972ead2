#include "engine/metrics.hpp"

#include <cmath>

#include "engine/fall_rules.hpp"
#include "gaits/gait.hpp"

namespace gaitsweep::engine {

double objective_eq16(const ObjectiveWeights& w, double w_fb, double o_bv, double o_fw, double o_fb,
                      double w_fall) {
  return (w.w_bv * o_bv + w.w_fw * o_fw + w_fb * o_fb) * w_fall;
}

MetricsRecorder::MetricsRecorder(const Scenario& scenario, const ControllerTerms& terms,
                                 const sim::SimState& start, double torque_limit)
    : scenario_(&scenario),
      dt_(scenario.dt),
      torque_limit_(torque_limit),
      x0_(start.p_world_base),
      groups_(terms.synchronized_groups),
      psi_target_(terms.psi_target) {
  for (int leg = 0; leg < gaits::kNumLegs; ++leg) {
    contact_[leg].state = start.feet[leg].contact;
    foot_err_[leg].setZero();
    joint_err_[leg].setZero();
  }
}

void MetricsRecorder::record(const gaits::ControllerOutput& out, const sim::SimState& s) {
  ++steps_;
  const double t = s.t;
  for (int leg = 0; leg < gaits::kNumLegs; ++leg) {
    ContactRun& c = contact_[leg];
    const bool now = s.feet[leg].contact;
    if (now != c.state) {
      if (c.seen_change) {
        if (c.state) {
          c.stance_sum += c.length;
          ++c.stance_count;
        } else {
          c.swing_sum += c.length;
          ++c.swing_count;
        }
      }
      c.seen_change = true;
      c.state = now;
      c.length = 0;
    }
    ++c.length;
    foot_err_[leg] += (out.p_desired[leg] - out.p_actual[leg]).cwiseAbs();
  }
  for (const std::vector<int>& g : groups_) {
    bool same = true;
    for (int leg : g) same = same && s.feet[leg].contact == s.feet[g[0]].contact;
    synchronous_ += same ? 1 : 0;
  }
  double power = 0;
  bool saturated = false;
  for (int i = 0; i < 12; ++i) {
    const double tau = std::abs(s.tau[i]);
    power += std::abs(s.qd[i] * s.tau[i]);
    tau_abs_sum_[i] += tau;
    tau_peak_[i] = std::max(tau_peak_[i], tau);
    saturated = saturated || tau >= torque_limit_ - 1e-9;
  }
  for (int leg = 0; leg < gaits::kNumLegs; ++leg)
    joint_err_[leg] += (out.q_desired.segment<3>(3 * leg) - s.q.segment<3>(3 * leg)).cwiseAbs();
  power_sum_ += power;
  saturated_steps_ += saturated ? 1 : 0;
  vmc_steps_ += out.vmc_applied ? 1 : 0;
  ik_clamped_steps_ += out.ik_clamped > 0 ? 1 : 0;

  const double roll = s.rpy.x(), pitch = s.rpy.y();
  roll_sum_ += roll;
  roll_sq_ += roll * roll;
  roll_max_ = std::max(roll_max_, std::abs(roll));
  pitch_sum_ += pitch;
  pitch_sq_ += pitch * pitch;
  pitch_max_ = std::max(pitch_max_, std::abs(pitch));
  if (psi_target_) {
    const double e = std::abs(gaits::wrap_pi(*psi_target_ - s.rpy.z()));
    yaw_err_sum_ += e;
    yaw_err_last_ = e;
    if (e >= 0.05) yaw_last_outside_ = t;
  }
  if (fall_time_ < 0 && fallen_framework(s)) fall_time_ = t;
  if (eq18_time_ < 0 && fallen_eq18(s)) eq18_time_ = t;
}

RunResult MetricsRecorder::finish(const sim::SimState& last) const {
  RunResult r;
  const double n = static_cast<double>(std::max(steps_, 1L));
  const double T = steps_ * dt_;
  r.steps = steps_;
  r.t_end = last.t;
  r.x0 = x0_;
  r.xf = last.p_world_base;
  const Eigen::Vector3d d = r.xf - r.x0;
  r.v_base = T > 0 ? d.norm() / T : 0.0;
  r.v_forward = T > 0 ? d.x() / T : 0.0;
  r.displacement_x = d.x();
  r.displacement_y = d.y();
  r.final_yaw = last.rpy.z();

  double stance_sum = 0, swing_sum = 0, ratio_sum = 0;
  int stance_legs = 0, swing_legs = 0, ratio_legs = 0;
  for (int leg = 0; leg < gaits::kNumLegs; ++leg) {
    const ContactRun& c = contact_[leg];
    LegTiming& lt = r.legs[leg];
    lt.stance_count = c.stance_count;
    lt.swing_count = c.swing_count;
    if (c.stance_count > 0) {
      lt.stance = c.stance_sum * dt_ / c.stance_count;
      stance_sum += *lt.stance;
      ++stance_legs;
    }
    if (c.swing_count > 0) {
      lt.swing = c.swing_sum * dt_ / c.swing_count;
      swing_sum += *lt.swing;
      ++swing_legs;
    }
    if (lt.stance && lt.swing) {
      ratio_sum += *lt.stance / *lt.swing;
      ++ratio_legs;
    }
  }
  if (stance_legs == 4) r.stance_time = stance_sum / 4;
  if (swing_legs == 4) r.swing_time = swing_sum / 4;
  if (r.stance_time && r.swing_time) r.period_T = *r.stance_time + *r.swing_time;
  if (ratio_legs == 4) r.duty_ratio = ratio_sum / 4;

  r.cot_mass = scenario_->cot.mass;
  r.cot_g = scenario_->cot.g;
  r.energy = power_sum_ * dt_;
  r.mean_power = steps_ > 0 ? power_sum_ / n : 0.0;
  if (r.v_base > 1e-9) r.cot = r.mean_power / (r.cot_mass * r.cot_g * r.v_base);  // eq. 27

  r.foot_error_L0 = foot_err_[0] / n;
  r.joint_error_L0 = joint_err_[0] / n;
  for (int leg = 0; leg < gaits::kNumLegs; ++leg) {
    r.foot_error_mean += foot_err_[leg] / (4 * n);
    r.joint_error_mean += joint_err_[leg] / (4 * n);
  }

  r.o_bv = r.v_base;
  r.o_fw = r.displacement_x;
  r.o_fb = static_cast<double>(synchronous_);
  r.w_fb = groups_.empty() ? 0.0 : scenario_->objective.w_fb;  // eq. 17
  r.fallen_eq18 = eq18_time_ >= 0;
  if (r.fallen_eq18) r.eq18_time = eq18_time_;
  r.w_fall = r.fallen_eq18 ? 0.0 : 1.0;  // eq. 18
  r.objective =
      r.w_fall == 0.0 ? 0.0 : objective_eq16(scenario_->objective, r.w_fb, r.o_bv, r.o_fw, r.o_fb, r.w_fall);

  r.fallen = fall_time_ >= 0;
  if (r.fallen) r.fall_time = fall_time_;
  r.status = r.fallen ? RunStatus::fallen : RunStatus::finished;

  auto stdev = [n](double sum, double sq) {
    return std::sqrt(std::max(sq / n - (sum / n) * (sum / n), 0.0));
  };
  r.roll_mean = roll_sum_ / n;
  r.roll_std = stdev(roll_sum_, roll_sq_);
  r.roll_max_abs = roll_max_;
  r.pitch_mean = pitch_sum_ / n;
  r.pitch_std = stdev(pitch_sum_, pitch_sq_);
  r.pitch_max_abs = pitch_max_;
  if (psi_target_ && steps_ > 0) {
    r.yaw_error_mean = yaw_err_sum_ / n;
    r.yaw_error_final = yaw_err_last_;
    if (yaw_err_last_ < 0.05) r.heading_settle_time = yaw_last_outside_;
  }
  r.vmc_fraction = vmc_steps_ / n;
  r.tau_mean_abs = tau_abs_sum_ / n;
  r.tau_peak = tau_peak_;
  r.saturation_time = saturated_steps_ * dt_;
  r.ik_clamped_steps = ik_clamped_steps_;
  return r;
}

}  // namespace gaitsweep::engine
