#pragma once
// The training loop both learners share (PPO and SAC are its hooks): the progress resumed from the checkpoint
// when it exists, then iterations until the step budget, each counted, checked, reported and, every
// checkpoint_every iterations and at the end, checkpointed, with the episodes restarting there as they do
// when resumed from it. Torch only through the hooks; included by the learners' units alone.

#include <filesystem>
#include <utility>
#include <vector>

#include "gaits/random.hpp"
#include "rl/learn/torch_support.hpp"
#include "rl/learn/training.hpp"
#include "rl/vector_env.hpp"

namespace gaitsweep::rl::detail {

/// What one iteration of a learner measured besides the shared counters.
struct IterationFigures {
  std::vector<std::pair<std::string, double>> diagnostics;
  double collect_seconds = 0, update_seconds = 0;
};

/// `load(ar)` reads the learner's own part of a checkpoint (networks, optimisers, buffers) before the shared
/// progress; `iterate(obs, vs, progress, rng)` runs one iteration from the observations `obs` and returns its
/// figures; `save(progress)` writes the checkpoint.
template <class Load, class Iterate, class Save>
IterationStats train_loop(VectorEnv& envs, const TrainRun& run, Load&& load, Iterate&& iterate, Save&& save) {
  Progress p;
  p.rng_state = gaits::derive_seed(run.seed, 1);
  p.identity = run.identity;
  if (std::filesystem::exists(run.checkpoint)) {
    torch::serialize::InputArchive ar = open_checkpoint(run.checkpoint);
    load(ar);
    p = Progress::load(ar);
    require_identity(p, run);
    p.identity = run.identity;
    load_episodes_started(ar, envs);
  }
  gaits::SplitMix64 rng(p.rng_state);
  RowMatrix obs;
  envs.reset_all(obs);
  VecStep vs;
  IterationStats stats;
  long checkpointed = p.iteration;
  while (p.env_steps < run.total_steps) {
    if (run.stop && run.stop->load()) throw TrainingInterrupted(p.iteration, checkpointed);
    IterationFigures f = iterate(obs, vs, p, rng);
    ++p.iteration;
    p.rng_state = rng.state();
    stats = p.stats();
    stats.diagnostics = std::move(f.diagnostics);
    stats.collect_seconds = f.collect_seconds;
    stats.update_seconds = f.update_seconds;
    require_finite_stats(stats);
    if (run.on_iteration) run.on_iteration(stats);
    if (p.iteration % run.checkpoint_every == 0 || p.env_steps >= run.total_steps) {
      save(p);
      checkpointed = p.iteration;
      envs.reset_all(obs);  // episodes restart at a checkpoint, as they do when resumed from it
    }
  }
  return stats;
}

}  // namespace gaitsweep::rl::detail
