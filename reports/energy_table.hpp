#pragma once
// The seed's Table XI from trained policies: cost of transport and average speed of the straight task's
// policy for each energy weight w_e, over every training folder given (several seeds per weight give a mean
// and a spread), beside the seed's numbers.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gaitsweep::reports {

/// What a `gaitsweep train` folder says about its policy.
struct TrainedPolicy {
  std::string folder;
  std::string algo = "ppo";
  double w_e = 0.008;
  std::uint64_t seed = 0;
  long env_steps = 0;         ///< trained for
  std::optional<double> cot;  ///< eq. 27 (the seed's eq. 32) over the evaluation episode
  double v_base = 0.0;        ///< average speed over it [m/s]
  bool fell = false;  ///< in any of its evaluation episodes
};

/// Reads DIR/train.json, DIR/eval.json and DIR/curves.csv; ConfigError naming the file when one is missing
/// or the training is not of the straight task.
[[nodiscard]] TrainedPolicy read_trained_policy(const std::filesystem::path& dir);

/// Table XI in Markdown: one column per w_e (mean +- sd over its folders), the seed's value beside.
[[nodiscard]] std::string energy_table_markdown(const std::vector<TrainedPolicy>& policies);
/// The same as CSV: one row per folder.
[[nodiscard]] std::string energy_table_csv(const std::vector<TrainedPolicy>& policies);

}  // namespace gaitsweep::reports
