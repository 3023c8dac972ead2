#pragma once
// A training's curves (gaitsweep train): DIR/curves.csv, one row per iteration, and the seed's training
// figures from it (Fig. 29-31, 33-35: mean episode reward and length against environment steps).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "reports/figure.hpp"

namespace gaitsweep::reports {

struct CurvesRow {
  long iteration = 0;
  long env_steps = 0;
  long episodes = 0;
  std::optional<double> reward_mean, length_mean;  ///< over the last 100 episodes; empty before the first
  std::vector<double> diagnostics;                 ///< the learner's, in the order of the header's names
};

struct Curves {
  std::vector<std::string> diagnostic_names;  ///< the learner's columns after length_mean
  std::vector<CurvesRow> rows;
};

/// "iteration,env_steps,episodes,reward_mean,length_mean,<names>\n".
[[nodiscard]] std::string curves_header(const std::vector<std::string>& diagnostic_names);
/// One CSV line (with its newline); numbers in their shortest exact form, an empty mean as an empty cell.
[[nodiscard]] std::string curves_line(const CurvesRow& r);
/// The rows of a curves.csv; a torn last line (a killed writer) is dropped. Throws ConfigError naming the
/// file and line for anything else that is not a row.
[[nodiscard]] Curves read_curves(const std::filesystem::path& p);

/// How far the reward had come at `fraction` of the training: the mean episode reward (over the last 100
/// episodes) of the first row at or past that share of the last row's environment steps, divided by the last
/// row's. At 2/3 of the seed's 1.5 M steps, this is how near the curve is to its end at 1 M. Empty without
/// two such rows or when the last reward is not positive (a share of it would mean nothing).
[[nodiscard]] std::optional<double> reward_share_at(const std::vector<CurvesRow>& rows, double fraction);

/// Mean episode reward and mean episode length against environment steps.
[[nodiscard]] Figure training_figure(const std::vector<CurvesRow>& rows, const std::string& title);

}  // namespace gaitsweep::reports
