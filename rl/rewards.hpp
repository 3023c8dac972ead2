#pragma once
// The seed's two reward designs (section III.C), as pure functions of plain numbers: going straight with the
// least energy (eq. 28-31) and crossing rough terrain at a commanded velocity (eq. 33-39). Every weight is a
// parameter; the defaults are the seed's.

#include <array>
#include <string_view>

#include <Eigen/Core>

namespace gaitsweep::rl {

/// How eq. 29's energy E of a policy step is measured.
enum class EnergyReward {
  sampled,   ///< dt x sum_i |tau_i q_dot_i| on the policy step's last simulation step, as the seed's
             ///< authors computed it (their FWD_ENERGY_FALL reward)
  integral,  ///< sum over the policy step's simulation steps of sum_i |tau_i q_dot_i| dt (~ action_repeat
             ///< times larger)
};
/// The energy measures' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 2> enum_names(EnergyReward) {
  return {"sampled", "integral"};
}

/// Eq. 31's weights and eq. 28's speed cap.
struct StraightWeights {
  double w_b = 2.0;                             ///< forward progress
  double w_e = 0.008;                           ///< energy (Table XI also trains with 0 and 0.032)
  double w_f = 10.0;                            ///< fall
  double v_max = 5.0;                           ///< eq. 28's cap on the base speed [m/s]
  EnergyReward energy = EnergyReward::sampled;  ///< eq. 29's E
};

/// Eq. 39's weights and the commanded velocity of eq. 34-35.
struct RoughWeights {
  double w_f = 2.0;     ///< fall
  double w_lv = 0.08;   ///< commanded direction
  double w_bs = 0.04;   ///< base stabilisation
  double w_adv = 0.03;  ///< advancement ratio
  double w_hb = 0.02;   ///< base height
  Eigen::Vector2d v_cmd =
      Eigen::Vector2d(1.0, 0.0);  ///< commanded base velocity in the world x-y plane [m/s]
};

/// Eq. 28: r_b = min(x_{t+1} - x_t, d_max), with d_max = v_max times the policy step [m].
[[nodiscard]] double progress_reward(double x_before, double x_after, double d_max);
/// Eq. 29: r_e = -E, E the joint energy of the policy step [J] as StraightWeights::energy measures it.
[[nodiscard]] double energy_reward(double energy);
/// Eq. 30 and 33: -1 when the robot fell, else 0.
[[nodiscard]] double fall_reward(bool fallen);
/// Eq. 31: R = w_b r_b + w_e r_e + w_f r_f.
[[nodiscard]] double straight_reward(const StraightWeights& w, double r_b, double r_e, double r_f);

/// Eq. 34's projection v_pr = v_real/|v_real| . v_cmd/|v_cmd| (0 when either is zero).
[[nodiscard]] double projected_direction(const Eigen::Vector2d& v_real, const Eigen::Vector2d& v_cmd);
/// Eq. 34: r_lv = 0 if v_pr = 0, else exp(-2 (v_pr - 1)^2).
[[nodiscard]] double direction_reward(double v_pr);
/// Eq. 35: the advancement d_real (along the command) over d_cmd (the command's advancement in the same
/// time): the ratio up to 1, 2 - ratio above; with a zero command exp(-1.5 d_real^2), d_real then the
/// distance moved.
[[nodiscard]] double advancement_reward(double d_real, double d_cmd, bool command_is_zero);
/// Eq. 36: r_pr = exp(-1.5 |(roll, pitch)|^2).
[[nodiscard]] double roll_pitch_reward(double roll, double pitch);
/// Eq. 37: r_bs = exp(-1.5 v_0^2) + r_pr, with v_0 = |v_real/|v_real| - v_pr v_cmd/|v_cmd||, the drift away
/// from the commanded direction.
[[nodiscard]] double stabilisation_reward(const Eigen::Vector2d& v_real, const Eigen::Vector2d& v_cmd,
                                          double r_pr);
/// Eq. 38: r_hb = exp(1.5 z_base).
[[nodiscard]] double height_reward(double z_base);
/// Eq. 39: R = w_lv r_lv + w_adv r_adv + w_bs r_bs + w_hb r_hb + w_f r_f (the seed writes r_f unweighted
/// in eq. 39 and gives it w_f = 2 in the text; the weight is kept, 1 reproduces the equation).
[[nodiscard]] double rough_reward(const RoughWeights& w, double r_lv, double r_adv, double r_bs, double r_hb,
                                  double r_f);

}  // namespace gaitsweep::rl
