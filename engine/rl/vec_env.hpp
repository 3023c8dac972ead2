#pragma once
// N environments stepped together on TBB's threads. Environment i's e-th episode has the seed
// derive_seed(derive_seed(seed, i), e), and each environment steps alone, so what they return does not
// depend on the thread count. A finished episode is reported and its environment reset at once.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/rl/a1_env.hpp"

namespace gaitsweep::engine::rl {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// An episode that ended in the last step.
struct EpisodeEnd {
  int env = 0;
  double reward = 0.0;  ///< undiscounted return
  long length = 0;      ///< policy steps
  bool fell = false;
  std::optional<std::string> failure;
  RunResult metrics;  ///< the episode measured as a run
};

struct VecStep {
  Eigen::VectorXd reward;
  std::vector<std::uint8_t> terminated, truncated;
  RowMatrix final_obs;  ///< row i: env i's last observation when its episode ended (before its reset)
  std::vector<EpisodeEnd> ended;  ///< in env order
};

class VecEnv {
 public:
  /// threads 0: all cores.
  VecEnv(const sim::A1Model& model, const EnvConfig& config, int num_envs, std::uint64_t seed, int threads);
  ~VecEnv();

  [[nodiscard]] int size() const { return static_cast<int>(envs_.size()); }
  [[nodiscard]] int observation_size() const { return envs_.front()->observation_size(); }

  /// Starts a new episode in every environment (the next of each one's episode counter).
  void reset_all(RowMatrix& obs);
  /// Steps every environment with its row of `actions`; `obs` becomes the next observations (a reset
  /// environment's first one).
  void step(const RowMatrix& actions, RowMatrix& obs, VecStep& out);

  /// Episodes started per environment (a checkpoint keeps them, so a resumed run draws the same seeds).
  [[nodiscard]] const std::vector<std::uint64_t>& episodes_started() const { return episodes_; }
  void set_episodes_started(const std::vector<std::uint64_t>& e);
  [[nodiscard]] A1Env& env(int i) { return *envs_[static_cast<std::size_t>(i)]; }

 private:
  void reset_one(int i, Eigen::Ref<Eigen::VectorXd> obs);

  std::uint64_t seed_;
  std::vector<std::unique_ptr<A1Env>> envs_;
  std::vector<std::uint64_t> episodes_;
  std::vector<double> returns_;
  std::vector<long> lengths_;
  int threads_;
};

}  // namespace gaitsweep::engine::rl
