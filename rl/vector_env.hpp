#pragma once
// What a learner steps: N environments at once, row i of every matrix being environment i. The A1's is
// A1VectorEnv (rl/a1_vector_env.hpp); a test can write a tiny one (a point mass) to check that a learner
// learns. An environment whose episode ended is reset at once; its episode counters let a checkpoint restore
// where the episodes' seeds stand.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/run_result.hpp"

namespace gaitsweep::rl {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// An episode that ended in the last step.
struct EpisodeEnd {
  int env = 0;
  double reward = 0.0;  ///< undiscounted return
  long length = 0;      ///< policy steps
  bool fell = false;    ///< terminated (rather than truncated at its length)
  std::optional<std::string> failure;
  engine::RunResult metrics;  ///< the episode measured as a run (A1 environments)
};

struct VecStep {
  Eigen::VectorXd reward;
  std::vector<std::uint8_t> terminated, truncated;
  RowMatrix final_obs;  ///< row i: env i's last observation when its episode ended (before its reset)
  std::vector<EpisodeEnd> ended;  ///< in env order
};

class VectorEnv {
 public:
  virtual ~VectorEnv() = default;
  [[nodiscard]] virtual int size() const = 0;
  [[nodiscard]] virtual int observation_size() const = 0;
  [[nodiscard]] virtual int action_size() const = 0;
  /// Starts a new episode in every environment.
  virtual void reset_all(RowMatrix& obs) = 0;
  /// Steps every environment with its row of `actions` (each in [-1, 1]); `obs` becomes the next
  /// observations (a reset environment's first one).
  virtual void step(const RowMatrix& actions, RowMatrix& obs, VecStep& out) = 0;
  /// Episodes started per environment (a checkpoint keeps them).
  [[nodiscard]] virtual const std::vector<std::uint64_t>& episodes_started() const = 0;
  virtual void set_episodes_started(const std::vector<std::uint64_t>& e) = 0;
};

}  // namespace gaitsweep::rl
