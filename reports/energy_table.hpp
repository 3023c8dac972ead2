#pragma once
// The seed's Table XI from trained policies: speed, cost of transport and falls of the straight task's
// policy for each energy weight w_e, over the training folders given (several training seeds per weight
// give a mean and a spread over seeds), each policy played on held-out episodes deterministically and
// stochastically (as the seed's authors played theirs), beside the seed's numbers; and the learning curves
// of the weights (mean and range over seeds), like the seed's Fig. 33-34.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "reports/figure.hpp"
#include "reports/training_curves.hpp"

namespace gaitsweep::reports {

/// One way of playing a policy over its evaluation episodes.
struct PolicyEvaluation {
  int episodes = 0;
  int falls = 0;
  double v_base = 0.0;                ///< mean over the episodes [m/s]
  std::optional<double> cot;          ///< eq. 32 over every simulation step, mean over the episodes
  std::optional<double> cot_sampled;  ///< eq. 32 with the power sampled once per policy step
};

/// What a `gaitsweep train` folder says about its policy.
struct TrainedPolicy {
  std::string folder;
  std::filesystem::path canonical;  ///< the folder's canonical path (the same folder given twice is refused)
  std::string algo = "ppo";
  std::string observation;
  double w_e = 0.008;
  double episode_length = 10.0;  ///< [s]
  std::uint64_t seed = 0;
  long env_steps = 0;  ///< trained for
  PolicyEvaluation deterministic, stochastic;
  std::vector<CurvesRow> curves;
};

/// Reads DIR/train.json, DIR/eval.json and DIR/curves.csv; ConfigError naming the file when one is missing,
/// the training is not of the straight task, or eval.json has fewer than `min_episodes` episodes of either
/// kind (it says how to evaluate again).
[[nodiscard]] TrainedPolicy read_trained_policy(const std::filesystem::path& dir, int min_episodes = 1);

/// ConfigError when the same folder is given twice, or when the folders of one weight differ in algorithm,
/// observation, episode length or training length (they would not be replicates of one cell).
void check_energy_cells(const std::vector<TrainedPolicy>& policies);

/// Table XI in Markdown: one column per w_e (mean +- sd over its policies), the seed's value beside.
[[nodiscard]] std::string energy_table_markdown(const std::vector<TrainedPolicy>& policies);
/// The same as CSV: one row per folder.
[[nodiscard]] std::string energy_table_csv(const std::vector<TrainedPolicy>& policies);
/// Mean episode reward and length against environment steps, per weight: the mean over its policies, and
/// a band from their lowest to their highest when there are several.
[[nodiscard]] Figure energy_curves_figure(const std::vector<TrainedPolicy>& policies);

}  // namespace gaitsweep::reports
