#pragma once
// What every learner shares with its caller: the stats of one iteration, and a training's budget, seed,
// checkpoint and hooks. A learner checkpoints every K iterations into one file (written aside, then renamed)
// and restarts the environments' episodes there, so a training resumed from a checkpoint continues exactly
// as the uninterrupted one did.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rl/vector_env.hpp"

namespace gaitsweep::rl {

struct IterationStats {
  long iteration = 0;                              ///< 1-based
  long env_steps = 0;                              ///< policy steps over all environments so far
  long episodes = 0;                               ///< finished so far
  std::optional<double> reward_mean, length_mean;  ///< over the last 100 finished episodes (none yet: empty)
  /// The learner's own figures of the iteration (losses, entropy, ...), named, in a fixed order.
  std::vector<std::pair<std::string, double>> diagnostics;
  /// Wall-clock seconds of the iteration's environment steps (with the policy's forward passes) and of its
  /// learning; machine-dependent, so never part of curves.csv (the benchmark reads them).
  double collect_seconds = 0, update_seconds = 0;
};

struct TrainRun {
  long total_steps = 0;              ///< stop after the iteration that reaches it
  std::uint64_t seed = 0;            ///< weights, action noise, minibatches (the environments have their own)
  int checkpoint_every = 10;         ///< iterations
  std::filesystem::path checkpoint;  ///< resumed from when present, rewritten every checkpoint_every
  std::string identity;              ///< written into the checkpoint; a resumed one must carry the same
  std::function<void(const IterationStats&)> on_iteration;
  std::function<void(const rl::EpisodeEnd&)> on_episode;
  /// When set (by a signal handler), the training stops after the iteration running (TrainingInterrupted);
  /// the last checkpoint is kept as it was, so the resumed training is still the uninterrupted one.
  const std::atomic<bool>* stop = nullptr;
};

/// A training stopped by TrainRun::stop after `iteration`, with the checkpoint holding `checkpointed` (0:
/// none yet): resuming runs the iterations between again.
struct TrainingInterrupted : std::runtime_error {
  TrainingInterrupted(long iteration_, long checkpointed_)
      : std::runtime_error("training interrupted"), iteration(iteration_), checkpointed(checkpointed_) {}
  long iteration = 0, checkpointed = 0;
};

/// A training whose update stopped being numbers (a loss, a gradient norm, a weight or the policy's action
/// not finite); the message names the iteration and the quantity. The command line ends with exit 1.
struct TrainingDiverged : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The iteration a checkpoint of either learner holds (0 when there is none), without loading its networks.
[[nodiscard]] long checkpoint_iteration(const std::filesystem::path& checkpoint);
/// The identity a checkpoint was written with (TrainRun::identity), empty for older checkpoints.
[[nodiscard]] std::string checkpoint_identity(const std::filesystem::path& checkpoint);

/// The last `kEpisodeWindow` finished episodes, whose means the stats report.
inline constexpr std::size_t kEpisodeWindow = 100;

}  // namespace gaitsweep::rl
