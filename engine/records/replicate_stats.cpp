#include "engine/records/replicate_stats.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <boost/math/distributions/normal.hpp>

#include "engine/config_error.hpp"

namespace gaitsweep::engine {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

ReplicateStats replicate_stats(const std::vector<double>& objectives, const std::vector<bool>& fallen,
                               ScoreKind kind) {
  ReplicateStats s;
  s.runs = objectives.size();
  if (s.runs == 0) return s;
  const double n = static_cast<double>(s.runs);
  double sum = 0;
  for (double v : objectives) sum += v;
  s.mean = sum / n;
  double sq = 0;
  for (double v : objectives) sq += (v - s.mean) * (v - s.mean);
  s.std_dev = s.runs > 1 ? std::sqrt(sq / (n - 1)) : 0.0;
  s.std_error = s.std_dev / std::sqrt(n);
  std::vector<double> sorted = objectives;
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  s.median = median(sorted);
  const std::size_t tail = std::max<std::size_t>(1, s.runs / 4);
  double worst = 0;
  for (std::size_t i = 0; i < tail; ++i) worst += sorted[i];
  s.cvar = worst / static_cast<double>(tail);
  std::size_t falls = 0;
  for (bool f : fallen) falls += f ? 1 : 0;
  s.fall_rate = static_cast<double>(falls) / n;
  switch (kind) {
    case ScoreKind::mean:
      s.score = s.mean;
      break;
    case ScoreKind::median:
      s.score = s.median;
      break;
    case ScoreKind::cvar:
      s.score = s.cvar;
      break;
    case ScoreKind::min:
      s.score = s.min;
      break;
  }
  return s;
}

double normal_quantile(double confidence) {
  return boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * confidence);
}

}  // namespace gaitsweep::engine
