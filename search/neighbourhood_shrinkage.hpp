#pragma once
// Ranking noisy points by what their neighbours say too. Where a run's objective spreads by more than the
// differences between neighbouring points (a chaotic gait: one run falls, the next walks), a point's own few
// runs rank it by luck, while its neighbours' runs measure nearly the same thing. Empirical Bayes towards the
// neighbourhood: each point's prior mean mu_p is the kernel-weighted mean of the other points' sample means
// (Nadaraya-Watson, a Gaussian kernel of bandwidth b in the box scaled to [0, 1] per dimension, each point
// weighted by its runs), and
//   m_p = mu_p + (x_p - mu_p) tau^2 / (tau^2 + sigma^2 / n_p),
// with sigma^2 the pooled variance of a point's runs and tau^2 the spread of x_p - mu_p less its noise, but
// at least sigma^2 / max_p n_p (the best-measured points' own runs weigh at least as much as their
// neighbours). The bandwidth is the one of kBandwidths whose mu_p predict the sample means best
// (leave-one-out); the last, infinite, makes mu_p the mean of all other points, which is
// search/shrinkage.hpp's estimate: the data choose between pooling and not.

#include <array>
#include <limits>
#include <vector>

#include "search/shrinkage.hpp"

namespace gaitsweep::search {

/// A point's coordinates scaled to [0, 1] per dimension, and its runs.
struct PlacedPoint {
  std::vector<double> x;
  PointSummary runs;
};

/// The bandwidths tried, as fractions of each dimension's range.
inline constexpr std::array<double, 6> kBandwidths = {0.1, 0.15, 0.2,
                                                      0.3, 0.5,  std::numeric_limits<double>::infinity()};

struct NeighbourhoodMeans {
  std::vector<double> means;  ///< m_p, in the input's order (a point without runs: its mu_p)
  double bandwidth = 0;       ///< the chosen one (infinity: no pooling)
};

[[nodiscard]] NeighbourhoodMeans neighbourhood_means(const std::vector<PlacedPoint>& points);

/// The Gaussian kernel between two scaled points, exp(-|a - b|^2 / (2 b^2)); 1 for an infinite bandwidth.
[[nodiscard]] double kernel_weight(const std::vector<double>& a, const std::vector<double>& b,
                                   double bandwidth);

}  // namespace gaitsweep::search
