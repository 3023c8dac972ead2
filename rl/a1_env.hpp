#pragma once
// One A1 learning environment over the engine's Rollout: reset() draws an episode (its randomisation, its box
// field, its noise) from a seed and settles the world; step() holds the action's targets for action_repeat
// simulation steps under the PD tracker, then observes and scores. An episode ends terminated (a fall by the
// framework's rule, or a simulation that blew up) or truncated (its length reached).
//
//   A1Env env(model, task_defaults(Task::straight));
//   Eigen::VectorXd obs(env.observation_size());
//   env.reset(seed, obs);
//   while (true) { const EnvStep s = env.step(policy(obs), obs); if (s.terminated || s.truncated) break; }

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "engine/rollout.hpp"
#include "engine/world_cache.hpp"
#include "gaits/random.hpp"
#include "rl/env_config.hpp"
#include "rl/policy_control.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::rl {

struct EnvStep {
  double reward = 0.0;
  /// The reward's terms before their weights: r_b, r_e, r_f (straight) or r_lv, r_adv, r_bs, r_hb, r_f
  /// (rough).
  std::vector<std::pair<std::string_view, double>> terms;
  bool terminated = false;  ///< fell, or the simulation failed (then `failure` says why)
  bool truncated = false;   ///< the episode's length was reached
  std::optional<std::string> failure;
};

class A1Env {
 public:
  /// Validates the config (ConfigError).
  A1Env(const sim::A1Model& model, const EnvConfig& config);
  ~A1Env();
  A1Env(const A1Env&) = delete;
  A1Env& operator=(const A1Env&) = delete;

  [[nodiscard]] int observation_size() const { return observation_size_; }
  [[nodiscard]] const EnvConfig& config() const { return config_; }

  /// Starts the episode of `episode_seed` and writes its first observation. With a trace, every k-th
  /// simulation step of the episode is written to it (as `gaitsweep run --trace`).
  void reset(std::uint64_t episode_seed, Eigen::Ref<Eigen::VectorXd> obs,
             engine::TraceWriter* trace = nullptr);
  /// One policy step; writes the next observation. Throws std::logic_error after the episode ended.
  EnvStep step(const Eigen::Ref<const Eigen::VectorXd>& action, Eigen::Ref<Eigen::VectorXd> obs);

  /// The episode's scenario (its drawn friction, payload, terrain, seed).
  [[nodiscard]] const engine::Scenario& scenario() const;
  /// The episode measured as a run (distance, base velocity, cost of transport, ...).
  [[nodiscard]] engine::RunResult metrics() const;
  [[nodiscard]] const sim::SimState& state() const;
  /// The episode's joint energy as the seed's authors' logger sampled it: sum_i |tau_i q_dot_i| on each
  /// policy step's last simulation step, held over the policy step [J] (metrics().energy integrates every
  /// simulation step).
  [[nodiscard]] double sampled_energy() const { return sampled_energy_; }

 private:
  void observe_noisy(Eigen::Ref<Eigen::VectorXd> obs);

  const sim::A1Model& model_;
  EnvConfig config_;
  int observation_size_;
  engine::WorldCache cache_;
  std::unique_ptr<engine::Rollout> rollout_;
  gaits::SplitMix64 noise_{0};
  PolicyControl* policy_ = nullptr;  ///< the controller of the current episode's rollout
  double sampled_energy_ = 0.0;
  bool ended_ = true;
};

/// The scenario of an episode: the config's world with its randomisation drawn from the episode's seed.
[[nodiscard]] engine::Scenario episode_scenario(const EnvConfig& c, std::uint64_t episode_seed);

/// A standard normal draw (Box-Muller over SplitMix64: the same numbers on every platform).
[[nodiscard]] double standard_normal(gaits::SplitMix64& g);

}  // namespace gaitsweep::rl
