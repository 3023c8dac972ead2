#include "search/fall_split.hpp"

#include <cmath>
#include <limits>

namespace gaitsweep::search {

namespace {

// Point i's neighbours' falls and runs, each weighted by the kernel (point i itself left out).
struct RateSums {
  double falls = 0, runs = 0;
};
RateSums rate_sums(const std::vector<PlacedSplit>& p, std::size_t i, double bandwidth) {
  RateSums s;
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (j == i) continue;
    const double w = kernel_weight(p[i].x, p[j].x, bandwidth);
    s.falls += w * static_cast<double>(p[j].runs.ended);
    s.runs += w * static_cast<double>(p[j].runs.ended + p[j].runs.walked.runs);
  }
  return s;
}

}  // namespace

FallSplitMeans fall_split_means(const std::vector<PlacedSplit>& points) {
  FallSplitMeans out;
  std::vector<PlacedPoint> walked;
  double ended = 0, ended_sum = 0;
  for (const PlacedSplit& p : points) {
    walked.push_back({.x = p.x, .runs = p.runs.walked});
    ended += static_cast<double>(p.runs.ended);
    ended_sum += p.runs.ended_sum;
  }
  if (ended == 0) {  // nothing to tell apart: the neighbourhood means of all runs
    const NeighbourhoodMeans m = neighbourhood_means(walked);
    out.means = m.means;
    out.walked_bandwidth = out.rate_bandwidth = m.bandwidth;
    return out;
  }
  // The rates' bandwidth: the one whose leave-one-out rates predict the points' own best (ties: the wider).
  double best_error = std::numeric_limits<double>::infinity();
  for (const double b : kBandwidths) {
    double error = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double n = static_cast<double>(points[i].runs.ended + points[i].runs.walked.runs);
      if (n == 0) continue;
      const RateSums s = rate_sums(points, i, b);
      const double r = (s.falls + 1) / (s.runs + 2);
      const double own = static_cast<double>(points[i].runs.ended) / n;
      error += n * (own - r) * (own - r);
    }
    if (error <= best_error) {
      best_error = error;
      out.rate_bandwidth = b;
    }
  }
  const NeighbourhoodMeans w = neighbourhood_means(walked);
  out.walked_bandwidth = w.bandwidth;
  const double f = ended_sum / ended;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const RateSums s = rate_sums(points, i, out.rate_bandwidth);
    const double k = static_cast<double>(points[i].runs.ended);
    const double n = k + static_cast<double>(points[i].runs.walked.runs);
    const double r = (k + s.falls + 1) / (n + s.runs + 2);
    out.rates.push_back(r);
    out.means.push_back((1 - r) * w.means[i] + r * f);
  }
  return out;
}

}  // namespace gaitsweep::search
