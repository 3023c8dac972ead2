#include "search/point_scores.hpp"

#include <algorithm>

namespace gaitsweep::search {

std::vector<std::uint64_t> best_points(const std::vector<std::uint64_t>& points, const PointScores& s,
                                       engine::ScoreKind kind, std::size_t keep) {
  std::vector<std::pair<double, std::uint64_t>> ranked;
  for (std::uint64_t p : points) ranked.emplace_back(s.stats(p, kind).score, p);
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::vector<std::uint64_t> out;
  for (std::size_t i = 0; i < ranked.size() && i < keep; ++i) out.push_back(ranked[i].second);
  return out;
}

}  // namespace gaitsweep::search
