#pragma once
// N environments stepped together on TBB's threads. Environment i's e-th episode has the seed
// derive_seed(derive_seed(seed, i), e), and each environment steps alone, so what they return does not
// depend on the thread count. A finished episode is reported and its environment reset at once.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <tbb/task_arena.h>
#include <Eigen/Core>

#include "rl/a1_env.hpp"
#include "rl/vector_env.hpp"

namespace gaitsweep::rl {

class A1VectorEnv final : public VectorEnv {
 public:
  /// threads 0: all cores.
  A1VectorEnv(const sim::A1Model& model, const EnvConfig& config, int num_envs, std::uint64_t seed,
              int threads);
  ~A1VectorEnv();

  [[nodiscard]] int size() const override { return static_cast<int>(envs_.size()); }
  [[nodiscard]] int observation_size() const override { return envs_.front()->observation_size(); }
  [[nodiscard]] int action_size() const override { return kActionSize; }

  /// Starts a new episode in every environment (the next of each one's episode counter).
  void reset_all(RowMatrix& obs) override;
  /// Steps every environment with its row of `actions`; `obs` becomes the next observations (a reset
  /// environment's first one).
  void step(const RowMatrix& actions, RowMatrix& obs, VecStep& out) override;

  /// Episodes started per environment (a checkpoint keeps them, so a resumed run draws the same seeds).
  [[nodiscard]] const std::vector<std::uint64_t>& episodes_started() const override { return episodes_; }
  void set_episodes_started(const std::vector<std::uint64_t>& e) override;
  [[nodiscard]] A1Env& env(int i) { return *envs_[static_cast<std::size_t>(i)]; }

 private:
  void reset_one(int i, Eigen::Ref<Eigen::VectorXd> obs);

  std::uint64_t seed_;
  std::vector<std::unique_ptr<A1Env>> envs_;
  std::vector<std::uint64_t> episodes_;
  std::vector<double> returns_;
  std::vector<long> lengths_;
  int threads_;
  tbb::task_arena arena_;  ///< made once: the threads that step the environments
};

}  // namespace gaitsweep::rl
