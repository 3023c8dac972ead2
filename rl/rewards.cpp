#include "rl/rewards.hpp"

#include <algorithm>
#include <cmath>

namespace gaitsweep::rl {
namespace {

Eigen::Vector2d unit_or_zero(const Eigen::Vector2d& v) {
  const double n = v.norm();
  return n > 0.0 ? Eigen::Vector2d(v / n) : Eigen::Vector2d::Zero();
}

}  // namespace

double progress_reward(double x_before, double x_after, double d_max) {
  return std::min(x_after - x_before, d_max);
}

double energy_reward(double energy) {
  return -energy;
}

double fall_reward(bool fallen) {
  return fallen ? -1.0 : 0.0;
}

double straight_reward(const StraightWeights& w, double r_b, double r_e, double r_f) {
  return w.w_b * r_b + w.w_e * r_e + w.w_f * r_f;
}

double projected_direction(const Eigen::Vector2d& v_real, const Eigen::Vector2d& v_cmd) {
  return unit_or_zero(v_real).dot(unit_or_zero(v_cmd));
}

double direction_reward(double v_pr) {
  return v_pr == 0.0 ? 0.0 : std::exp(-2.0 * (v_pr - 1.0) * (v_pr - 1.0));
}

double advancement_reward(double d_real, double d_cmd, bool command_is_zero) {
  if (command_is_zero || d_cmd <= 0.0) return std::exp(-1.5 * d_real * d_real);
  const double ratio = d_real / d_cmd;
  return ratio <= 1.0 ? ratio : 2.0 - ratio;
}

double roll_pitch_reward(double roll, double pitch) {
  return std::exp(-1.5 * (roll * roll + pitch * pitch));
}

double stabilisation_reward(const Eigen::Vector2d& v_real, const Eigen::Vector2d& v_cmd, double r_pr) {
  const double v_pr = projected_direction(v_real, v_cmd);
  const double v_0 = (unit_or_zero(v_real) - v_pr * unit_or_zero(v_cmd)).norm();
  return std::exp(-1.5 * v_0 * v_0) + r_pr;
}

double height_reward(double z_base) {
  return std::exp(1.5 * z_base);
}

double rough_reward(const RoughWeights& w, double r_lv, double r_adv, double r_bs, double r_hb, double r_f) {
  return w.w_lv * r_lv + w.w_adv * r_adv + w.w_bs * r_bs + w.w_hb * r_hb + w.w_f * r_f;
}

}  // namespace gaitsweep::rl
