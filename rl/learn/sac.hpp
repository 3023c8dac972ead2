#pragma once
// Soft Actor-Critic (the seed's second learner, section III.B.3) on LibTorch, over a VectorEnv: a squashed
// Gaussian MLP policy, twin Q networks with Polyak-averaged targets (tau), automatic entropy tuning towards
// -dim(A), a replay buffer, learning_starts, train_freq and gradient_steps (stable-baselines3's SAC).
// Observations are normalised by running statistics when sampled (the buffer keeps them raw). Torch stays
// inside sac.cpp; checkpoints (which hold the replay buffer) and resume: rl/learn/training.hpp.

#include <string>
#include <string_view>
#include <vector>

#include "rl/env_config.hpp"
#include "rl/learn/training.hpp"

namespace gaitsweep::rl {

/// stable-baselines3's defaults.
struct SacConfig {
  double learning_rate = 3e-4;
  int buffer_size = 1000000;
  int learning_starts = 100;  ///< environment steps of uniform random actions before learning
  int batch_size = 256;
  double tau = 0.005;
  double gamma = 0.99;
  int train_freq = 1;      ///< vector steps between updates
  int gradient_steps = 1;  ///< gradient steps per update
  double init_ent_coef = 1.0;
  std::vector<int> hidden = {256, 256};  ///< units per hidden layer (ReLU), policy and critics alike
  int iteration_steps = 1000;            ///< vector steps per iteration (one curves row, the checkpoint unit)
};

void validate(const SacConfig& c);
/// Sets a field by name (gaitsweep train --algo sac --set NAME=VALUE); false when it is no SAC field.
bool set_sac_field(SacConfig& c, std::string_view name, const Setting& value);
[[nodiscard]] std::vector<std::string> sac_field_names();

/// Trains (or resumes) until total_steps. Diagnostics per iteration: actor_loss, critic_loss, ent_coef,
/// entropy (the mean of -log pi of the sampled actions).
IterationStats train_sac(rl::VectorEnv& envs, const SacConfig& config, const TrainRun& run);

}  // namespace gaitsweep::rl
