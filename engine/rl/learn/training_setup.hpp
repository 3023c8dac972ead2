#pragma once
// What gaitsweep train and gaitsweep eval share: a training's make-up from its options (or its train.json),
// and the evaluation of its policy.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/rl/env_config.hpp"
#include "engine/rl/learn/ppo.hpp"
#include "engine/rl/learn/sac.hpp"

namespace gaitsweep::engine::rl {

/// The learners (gaitsweep train --algo).
enum class Algorithm { ppo, sac };
constexpr std::array<std::string_view, 2> enum_names(Algorithm) {
  return {"ppo", "sac"};
}

/// The environment and the learner's settings of a training.
struct TrainingSetup {
  engine::rl::EnvConfig env;
  engine::rl::PpoConfig ppo;
  engine::rl::SacConfig sac_config;
  bool sac = false;  ///< the learner: SAC, else PPO
};

/// "NAME=NUMBER" pairs of --set, each name once; ConfigError otherwise.
[[nodiscard]] std::map<std::string, double> parse_settings(const std::vector<std::string>& set);

/// From the options: each --set goes to the environment's field of that name or else the learner's;
/// ConfigError naming what is unknown or out of range.
[[nodiscard]] TrainingSetup make_training_setup(const std::string& task, const std::string& algo,
                                                const std::string& observation, const std::string& action,
                                                const std::map<std::string, double>& settings);

/// The policy in DIR/checkpoint.pt played for `episodes` episodes (their seeds from the training's seed), as
/// JSON: means (reward and each term, length, v_base, CoT of eq. 32), falls, and every episode with its run's
/// metrics. With trace_path, the first episode's simulation steps go there (as gaitsweep run --trace).
[[nodiscard]] nlohmann::json evaluate_policy(const TrainingSetup& u, const std::filesystem::path& dir,
                                             std::uint64_t seed, int episodes, const std::string& trace_path,
                                             int trace_every);

/// "N episode(s): mean reward ... over ... steps, k fell, v_base ... m/s, CoT ..." on stdout.
void print_evaluation(const nlohmann::json& evaluation);

}  // namespace gaitsweep::engine::rl
