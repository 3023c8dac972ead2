#pragma once
// The learners' loss pieces on tensors (LibTorch: include only from the learners and their test).

#include <torch/torch.h>

#include <cmath>
#include <numbers>

namespace gaitsweep::rl {

/// A diagonal Gaussian's log-density of each row of `a`, summed over the action's dimensions.
inline torch::Tensor gaussian_log_prob(const torch::Tensor& a, const torch::Tensor& mean,
                                       const torch::Tensor& log_std) {
  const torch::Tensor z = (a - mean) * torch::exp(-log_std);
  return (-0.5 * z * z - log_std - 0.5 * std::log(2.0 * std::numbers::pi)).sum(-1);
}

/// PPO's clipped surrogate, as a loss: -mean(min(rho A, clip(rho, 1 - eps, 1 + eps) A)).
inline torch::Tensor ppo_policy_loss(const torch::Tensor& ratio, const torch::Tensor& advantage,
                                     double clip) {
  return -torch::min(ratio * advantage, torch::clamp(ratio, 1.0 - clip, 1.0 + clip) * advantage).mean();
}

/// PPO's value loss, the prediction clipped to within clip_vf of the old value (0: unclipped), as
/// stable-baselines3: mean((returns - (v_old + clamp(v - v_old, -c, c)))^2).
inline torch::Tensor ppo_value_loss(const torch::Tensor& v, const torch::Tensor& v_old,
                                    const torch::Tensor& returns, double clip_vf) {
  const torch::Tensor pred = clip_vf > 0 ? v_old + torch::clamp(v - v_old, -clip_vf, clip_vf) : v;
  return torch::mse_loss(pred, returns);
}

/// SAC's soft Bellman target: r + gamma (1 - terminated) (min(Q1', Q2') - alpha log pi(a'|s')).
inline torch::Tensor sac_soft_target(const torch::Tensor& reward, const torch::Tensor& terminated,
                                     double gamma, const torch::Tensor& q1_next, const torch::Tensor& q2_next,
                                     const torch::Tensor& alpha, const torch::Tensor& logp_next) {
  return reward + (1.0 - terminated) * gamma * (torch::min(q1_next, q2_next) - alpha * logp_next);
}

}  // namespace gaitsweep::rl
