#include "search/pareto.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace gaitsweep::search {

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool better = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] > b[k]) return false;
    better = better || a[k] < b[k];
  }
  return better;
}

bool constrained_dominates(const Evaluation& a, const Evaluation& b) {
  if (a.violation > 0 || b.violation > 0) return a.violation < b.violation;
  return dominates(a.f, b.f);
}

std::vector<std::vector<std::size_t>> non_dominated_fronts(const std::vector<Evaluation>& points) {
  const std::size_t n = points.size();
  std::vector<std::vector<std::size_t>> beats(n);
  std::vector<std::size_t> beaten_by(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j && constrained_dominates(points[i], points[j])) {
        beats[i].push_back(j);
        ++beaten_by[j];
      }
  std::vector<std::vector<std::size_t>> fronts;
  std::vector<std::size_t> current;
  for (std::size_t i = 0; i < n; ++i)
    if (beaten_by[i] == 0) current.push_back(i);
  while (!current.empty()) {
    std::vector<std::size_t> next;
    for (std::size_t i : current)
      for (std::size_t j : beats[i])
        if (--beaten_by[j] == 0) next.push_back(j);
    std::sort(next.begin(), next.end());
    fronts.push_back(std::move(current));
    current = std::move(next);
  }
  return fronts;
}

std::vector<double> crowding_distances(const std::vector<Evaluation>& points,
                                       const std::vector<std::size_t>& front) {
  const std::size_t n = front.size();
  std::vector<double> d(n, 0.0);
  if (n == 0) return d;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < points[front[0]].f.size(); ++k) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    // Ties keep the lower index first, so the distances do not depend on the sort's implementation.
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return points[front[a]].f[k] < points[front[b]].f[k];
    });
    const double lo = points[front[order.front()]].f[k], hi = points[front[order.back()]].f[k];
    d[order.front()] = d[order.back()] = inf;
    if (!(hi > lo)) continue;
    for (std::size_t r = 1; r + 1 < n; ++r)
      d[order[r]] += (points[front[order[r + 1]]].f[k] - points[front[order[r - 1]]].f[k]) / (hi - lo);
  }
  return d;
}

double hypervolume(std::vector<std::vector<double>> points, const std::vector<double>& reference) {
  const std::size_t m = reference.size();
  std::erase_if(points, [&](const std::vector<double>& p) {
    for (std::size_t k = 0; k < m; ++k)
      if (!(p[k] < reference[k])) return true;
    return false;
  });
  if (points.empty() || m == 0) return 0.0;
  if (m == 1) {
    double best = reference[0];
    for (const auto& p : points) best = std::min(best, p[0]);
    return reference[0] - best;
  }
  // Slice along the last objective: between consecutive levels, the (m-1)-dimensional volume of the points
  // at or below the level.
  std::sort(points.begin(), points.end(),
            [&](const std::vector<double>& a, const std::vector<double>& b) { return a[m - 1] < b[m - 1]; });
  const std::vector<double> sub_reference(reference.begin(), reference.end() - 1);
  double volume = 0.0;
  std::vector<std::vector<double>> below;
  for (std::size_t i = 0; i < points.size(); ++i) {
    below.emplace_back(points[i].begin(), points[i].end() - 1);
    const double top = i + 1 < points.size() ? points[i + 1][m - 1] : reference[m - 1];
    if (top > points[i][m - 1]) volume += hypervolume(below, sub_reference) * (top - points[i][m - 1]);
  }
  return volume;
}

}  // namespace gaitsweep::search
