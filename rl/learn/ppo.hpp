#pragma once
// Proximal Policy Optimization (the seed's learner, section III.B.2) on LibTorch, over a VectorEnv: a
// Gaussian policy and a value function on one shared tanh trunk (the course framework's) or on two MLPs,
// clipped surrogate, GAE(lambda), clipped value loss, entropy
// bonus, gradient-norm clipping, Adam, minibatches over epochs, running observation normalisation. Torch
// stays inside ppo.cpp (each translation unit that includes it costs 20-40 s to compile).
//
// Training is deterministic for a seed: Torch runs on one intra-op thread, every random draw (initial
// weights aside, which come from torch::manual_seed) is ours, and the environments do not depend on the
// thread count. Checkpoints and resume: rl/learn/training.hpp.

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "rl/env_config.hpp"
#include "rl/learn/training.hpp"

namespace gaitsweep::rl {

/// The actor-critic's layout.
enum class NetArch {
  shared,    ///< one tanh trunk, a linear policy head and a linear value head (SB3 1.x's net_arch=[256, 256],
             ///< the course framework's)
  separate,  ///< a policy MLP and a value MLP of the same hidden widths (SB3's default layout)
};
/// The layouts' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 2> enum_names(NetArch) {
  return {"shared", "separate"};
}

/// The seed's hyper-parameters (section III.B, stable-baselines3's names) and the course framework's
/// network as the defaults.
struct PpoConfig {
  double gamma = 0.99;
  int n_steps = 4096;    ///< samples per update across all environments (each steps n_steps / envs)
  int batch_size = 128;  ///< minibatch size
  double learning_rate = 1e-4;
  int n_epochs = 10;
  double clip_range = 0.2;
  double clip_range_vf = 1.0;  ///< 0: no value clipping
  double gae_lambda = 0.95;
  double vf_coef = 0.5;
  double max_grad_norm = 0.5;
  double ent_coef = 0.0;
  /// Stop an update's epochs at a minibatch whose approximate KL divergence from the collecting policy
  /// exceeds 1.5 target_kl (stable-baselines3's rule); 0: never.
  double target_kl = 0.0;
  std::vector<int> hidden = {256, 256};  ///< units per hidden layer (tanh)
  NetArch net = NetArch::shared;
  double log_std_init = 0.0;
};

/// Throws ConfigError naming the first field out of range.
void validate(const PpoConfig& c);
/// Sets a field by name (gaitsweep train --set NAME=VALUE); false when `name` is no PPO field.
bool set_ppo_field(PpoConfig& c, std::string_view name, const Setting& value);
[[nodiscard]] std::vector<std::string> ppo_field_names();

/// Trains (or resumes) until total_steps; returns the last iteration's stats. One iteration is n_steps
/// samples (n_steps / envs in every environment; ConfigError unless it divides), then the update. A
/// training that diverges (a non-finite loss, gradient or weight) throws TrainingDiverged. Its diagnostics:
/// policy_loss, value_loss, entropy, approx_kl, clip_fraction, std_mean (the actions' mean standard
/// deviation).
IterationStats train_ppo(rl::VectorEnv& envs, const PpoConfig& config, const TrainRun& run);

}  // namespace gaitsweep::rl
