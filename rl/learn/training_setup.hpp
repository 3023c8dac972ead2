#pragma once
// What gaitsweep train and gaitsweep eval share: a training's make-up from its options (or its train.json),
// and the evaluation of its policy.

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "rl/env_config.hpp"
#include "rl/learn/policy.hpp"
#include "rl/learn/ppo.hpp"
#include "rl/learn/sac.hpp"

namespace gaitsweep::rl {

/// The learners (gaitsweep train --algo).
enum class Algorithm { ppo, sac };
constexpr std::array<std::string_view, 2> enum_names(Algorithm) {
  return {"ppo", "sac"};
}

/// The environment and the learner's settings of a training.
struct TrainingSetup {
  rl::EnvConfig env;
  rl::PpoConfig ppo;
  rl::SacConfig sac_config;
  bool sac = false;  ///< the learner: SAC, else PPO
};

/// What train.json's "format" says of the folders this gaitsweep trains and reads.
inline constexpr std::string_view kTrainFormat = "gaitsweep-train/2";

/// "NAME=NUMBER" or "NAME=WORD" pairs of --set, each name once; ConfigError otherwise.
[[nodiscard]] std::map<std::string, Setting> parse_settings(const std::vector<std::string>& set);
/// A setting as train.json records it (a number, or the name).
[[nodiscard]] nlohmann::json setting_json(const Setting& v);

/// From the options: each --set goes to the environment's field of that name or else the learner's;
/// ConfigError naming what is unknown or out of range.
[[nodiscard]] TrainingSetup make_training_setup(const std::string& task, const std::string& algo,
                                                const std::string& observation, const std::string& action,
                                                const std::map<std::string, Setting>& settings);

/// ConfigError unless PPO's n_steps (samples per update across all environments) divides among `envs`.
void require_envs_fit(const TrainingSetup& u, int envs);

/// What a training will hold in memory, roughly, before it allocates any of it.
struct TrainingMemory {
  double environments = 0;  ///< [bytes] every environment's world and settled snapshot
  double buffer = 0;        ///< [bytes] PPO's rollout of n_steps samples, or SAC's replay buffer
  [[nodiscard]] double total() const { return environments + buffer; }
};
/// One A1 environment's share, measured: A1VectorEnv(64) of the straight task grew the resident set by 476 MB
/// (python/gaitsweep/bench.py's way of reading VmRSS; 7.4 MB each). The rough task's box field adds little.
inline constexpr double kEnvironmentBytes = 7.5e6;
[[nodiscard]] TrainingMemory training_memory(const TrainingSetup& u, int envs, long steps);

/// A training folder as gaitsweep eval reads it: the make-up and seed its train.json records.
struct TrainingFolder {
  TrainingSetup setup;
  std::uint64_t seed = 0;
};
/// ConfigError naming DIR/train.json when it is missing or is no gaitsweep train.json.
[[nodiscard]] TrainingFolder read_training_folder(const std::filesystem::path& dir);

/// The deterministic policy in DIR/checkpoint.pt of a training of this make-up; ConfigError when it is
/// missing or does not fit the environment's sizes.
[[nodiscard]] Policy load_folder_policy(const TrainingSetup& u, const std::filesystem::path& dir,
                                        std::optional<std::uint64_t> noise_seed = std::nullopt);

/// The stream of an episode's seed that a stochastic evaluation draws its actions from.
inline constexpr std::uint64_t kActionNoiseStream = 103;

/// The policy in DIR/checkpoint.pt played for `episodes` episodes (their seeds from the training's seed), as
/// JSON: means (reward and each term, length, v_base, CoT of eq. 32 over every simulation step and
/// cot_sampled with the energy sampled once per policy step, as the seed's authors logged it), falls, and
/// every episode with its run's metrics; the same episodes with stochastic actions under "stochastic" (the
/// seed's authors played theirs so). With trace_path, the first deterministic episode's simulation steps go
/// there (as gaitsweep run --trace). Every episode of both modes plays the checkpoint as it was when the
/// evaluation began (a private copy: a training running beside may replace it), whose iteration is
/// "checkpoint_iteration".
[[nodiscard]] nlohmann::json evaluate_policy(const TrainingSetup& u, const std::filesystem::path& dir,
                                             std::uint64_t seed, int episodes, const std::string& trace_path,
                                             int trace_every);

/// "the policy of iteration N", then "N episode(s): mean reward ... over ... steps, k fell, v_base ... m/s,
/// CoT ..." on `out`.
void print_evaluation(const nlohmann::json& evaluation, std::FILE* out = stdout);

}  // namespace gaitsweep::rl
