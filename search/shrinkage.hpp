#pragma once
// Ranking points that ran different numbers of replicates: a one-run point's lucky score must not outrank a
// thirty-run mean. The empirical-Bayes estimate of each point's true mean shrinks its sample mean towards
// the mean of all points, the more the fewer runs it has (James-Stein / the normal-normal model):
//   m_p = mu + (x_p - mu) tau^2 / (tau^2 + sigma^2 / n_p),
// with sigma^2 the pooled variance of a point's runs and tau^2 the variance of the true means between points.

#include <cstddef>
#include <vector>

namespace gaitsweep::search {

/// The runs of one point.
struct PointRuns {
  std::vector<double> objectives;
};

/// A point's runs summarised: how many, their mean and standard deviation.
struct PointSummary {
  std::size_t runs = 0;
  double mean = 0, std_dev = 0;
};

/// The runs' count, mean and standard deviation.
[[nodiscard]] PointSummary summary_of(const PointRuns& p);

/// Each point's shrunk mean, in the input's order. With no point of two runs or more, sigma^2 is unknown and
/// the sample means are returned (they rank alike when every point has the same runs). Points without runs
/// get the mean of all points.
[[nodiscard]] std::vector<double> shrunk_means(const std::vector<PointRuns>& points);
[[nodiscard]] std::vector<double> shrunk_means(const std::vector<PointSummary>& points);

}  // namespace gaitsweep::search
