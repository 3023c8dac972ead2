#include "search/shrinkage.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gaitsweep::search {

std::vector<double> shrunk_means(const std::vector<PointSummary>& points) {
  std::vector<double> mean(points.size(), 0.0);
  double within = 0, dof = 0, sum_means = 0;
  std::size_t with_runs = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PointSummary& p = points[i];
    if (p.runs == 0) continue;
    mean[i] = p.mean;
    within += p.std_dev * p.std_dev * static_cast<double>(p.runs - 1);
    dof += static_cast<double>(p.runs - 1);
    sum_means += p.mean;
    ++with_runs;
  }
  if (with_runs == 0) return mean;
  const double mu = sum_means / static_cast<double>(with_runs);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].runs == 0) mean[i] = mu;
  if (dof == 0 || with_runs < 2) return mean;
  const double sigma2 = within / dof;
  // tau^2: the spread of the sample means less what their own noise explains (method of moments).
  double between = 0, noise = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].runs == 0) continue;
    between += (mean[i] - mu) * (mean[i] - mu);
    noise += sigma2 / static_cast<double>(points[i].runs);
  }
  const double n = static_cast<double>(with_runs);
  const double tau2 = std::max(between / (n - 1) - noise / n, 1e-9 * sigma2 + 1e-300);
  std::vector<double> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto runs = static_cast<double>(points[i].runs);
    out[i] = runs == 0 ? mu : mu + (mean[i] - mu) * tau2 / (tau2 + sigma2 / runs);
  }
  return out;
}

PointSummary summary_of(const PointRuns& p) {
  PointSummary x;
  x.runs = p.objectives.size();
  if (x.runs > 0)
    x.mean = std::accumulate(p.objectives.begin(), p.objectives.end(), 0.0) / static_cast<double>(x.runs);
  double ss = 0;
  for (double v : p.objectives) ss += (v - x.mean) * (v - x.mean);
  x.std_dev = x.runs > 1 ? std::sqrt(ss / static_cast<double>(x.runs - 1)) : 0.0;
  return x;
}

std::vector<double> shrunk_means(const std::vector<PointRuns>& points) {
  std::vector<PointSummary> s;
  for (const PointRuns& p : points) s.push_back(summary_of(p));
  return shrunk_means(s);
}

}  // namespace gaitsweep::search
