#pragma once
// A trained policy as the rest of gaitsweep sees it: a function from an observation to the action (the
// deterministic one: the Gaussian's mean for PPO, tanh of it for SAC; or a stochastic draw), loaded from a
// learner's checkpoint; and one episode of an A1 environment played with it.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "engine/trace.hpp"
#include "rl/a1_env.hpp"
#include "rl/vector_env.hpp"

namespace gaitsweep::rl {

using Policy = std::function<Eigen::VectorXd(const Eigen::VectorXd& observation)>;

/// From a train_ppo / train_sac checkpoint; ConfigError when it cannot be read or does not fit the sizes.
/// Deterministic by default; with a noise seed, stochastic as in training (PPO: the Gaussian's draw
/// clipped to [-1, 1]; SAC: tanh of its draw), the draws from that seed.
[[nodiscard]] Policy load_ppo_policy(const std::filesystem::path& checkpoint, int observation_size,
                                     int action_size, std::optional<std::uint64_t> noise_seed = std::nullopt);
[[nodiscard]] Policy load_sac_policy(const std::filesystem::path& checkpoint, int observation_size,
                                     int action_size, std::optional<std::uint64_t> noise_seed = std::nullopt);

struct PlayedEpisode {
  rl::EpisodeEnd end;
  std::vector<std::pair<std::string, double>> terms;  ///< each reward term summed over the episode
};

/// One episode of `env` from `episode_seed` under the policy; with a trace, its simulation steps.
PlayedEpisode play_episode(const Policy& policy, rl::A1Env& env, std::uint64_t episode_seed,
                           engine::TraceWriter* trace = nullptr);

}  // namespace gaitsweep::rl
