#include "search/neighbourhood_shrinkage.hpp"

#include <algorithm>
#include <cmath>

namespace gaitsweep::search {

namespace {

// Point i's neighbours summed: their weight (runs x the kernel; an infinite bandwidth weighs every point
// alike) and their weighted sample means.
struct KernelSums {
  double weight = 0, weighted_mean = 0;
};
KernelSums neighbour_sums(const std::vector<PlacedPoint>& p, std::size_t i, double bandwidth) {
  KernelSums s;
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (j == i || p[j].runs.runs == 0) continue;
    const double w = static_cast<double>(p[j].runs.runs) * kernel_weight(p[i].x, p[j].x, bandwidth);
    s.weight += w;
    s.weighted_mean += w * p[j].runs.mean;
  }
  return s;
}

// mu_p for every point: the weighted mean of the other points' sample means (a point with no neighbour of
// weight: the mean of all points).
std::vector<double> prior_means(const std::vector<PlacedPoint>& p, double bandwidth, double overall) {
  std::vector<double> mu(p.size(), overall);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const KernelSums s = neighbour_sums(p, i, bandwidth);
    if (s.weight > 1e-300) mu[i] = s.weighted_mean / s.weight;
  }
  return mu;
}

}  // namespace

double kernel_weight(const std::vector<double>& a, const std::vector<double>& b, double bandwidth) {
  if (std::isinf(bandwidth)) return 1.0;
  const double inv = 1.0 / (2 * bandwidth * bandwidth);
  double d2 = 0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) d2 += (a[k] - b[k]) * (a[k] - b[k]);
  return std::exp(-d2 * inv);
}

NeighbourhoodMeans neighbourhood_means(const std::vector<PlacedPoint>& points) {
  NeighbourhoodMeans out;
  out.bandwidth = kBandwidths.back();
  double within = 0, dof = 0, sum = 0;
  std::size_t with_runs = 0;
  for (const PlacedPoint& p : points) {
    if (p.runs.runs == 0) continue;
    within += p.runs.std_dev * p.runs.std_dev * static_cast<double>(p.runs.runs - 1);
    dof += static_cast<double>(p.runs.runs - 1);
    sum += p.runs.mean;
    ++with_runs;
  }
  const double overall = with_runs > 0 ? sum / static_cast<double>(with_runs) : 0.0;
  if (with_runs < 3) {  // nothing to pool: the sample means
    for (const PlacedPoint& p : points) out.means.push_back(p.runs.runs > 0 ? p.runs.mean : overall);
    return out;
  }
  // The bandwidth whose leave-one-out prior predicts the sample means best (ties: the wider).
  std::vector<double> mu;
  double best_error = std::numeric_limits<double>::infinity();
  for (const double b : kBandwidths) {
    std::vector<double> m = prior_means(points, b, overall);
    double error = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (points[i].runs.runs > 0) error += (points[i].runs.mean - m[i]) * (points[i].runs.mean - m[i]);
    if (error <= best_error) {
      best_error = error;
      out.bandwidth = b;
      mu = std::move(m);
    }
  }
  if (dof == 0) {
    // No point ran twice, so a run's spread is unknown: the kernel's mean of the point with its neighbours,
    // its own runs weighed like theirs; with no pooling chosen, the sample means.
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (std::isinf(out.bandwidth)) {
        out.means.push_back(points[i].runs.runs > 0 ? points[i].runs.mean : overall);
        continue;
      }
      const double own = static_cast<double>(points[i].runs.runs);
      const double others = neighbour_sums(points, i, out.bandwidth).weight;
      out.means.push_back(own == 0 ? mu[i] : (own * points[i].runs.mean + others * mu[i]) / (own + others));
    }
    return out;
  }
  const double sigma2 = within / dof;
  const double n = static_cast<double>(with_runs);
  double noise = 0;
  for (const PlacedPoint& p : points)
    if (p.runs.runs > 0) noise += sigma2 / static_cast<double>(p.runs.runs);
  // tau^2 as estimated, but at least sigma^2 / (the most runs of a point): where the estimate is near 0 (the
  // neighbourhood predicts the sample means as well as their noise allows), the best-measured points' own
  // runs still weigh as much as their neighbourhood, so a refined point is ranked by what it did, not only by
  // where it lies.
  std::size_t most = 1;
  for (const PlacedPoint& p : points) most = std::max(most, p.runs.runs);
  const double tau2 = std::max(best_error / n - noise / n, sigma2 / static_cast<double>(most));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto runs = static_cast<double>(points[i].runs.runs);
    out.means.push_back(runs == 0 ? mu[i]
                                  : mu[i] + (points[i].runs.mean - mu[i]) * tau2 / (tau2 + sigma2 / runs));
  }
  return out;
}

}  // namespace gaitsweep::search
