#include "engine/records/envelope_cell.hpp"

#include <algorithm>
#include <cmath>

namespace gaitsweep::engine {

std::pair<double, double> wilson_interval(int k, int n) {
  if (n <= 0) return {0.0, 1.0};
  const double z = 1.959963984540054, p = static_cast<double>(k) / n, nn = n;
  const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double misjudged_probability(int n, double p) {
  // sum of the binomial terms on the wrong side, in logs so that large n does not overflow
  double wrong = 0;
  for (int k = 0; k <= n; ++k) {
    const bool judged_falls = 2 * k >= n;
    if (judged_falls == (p >= 0.5)) continue;
    const double log_term = std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
                            (k > 0 ? k * std::log(p) : 0.0) + (n - k > 0 ? (n - k) * std::log1p(-p) : 0.0);
    wrong += std::exp(log_term);
  }
  return wrong;
}

std::optional<double> EnvelopeCell::threshold() const {
  if (!bracket) return std::nullopt;
  return 0.5 * (bracket->first + bracket->second);
}

std::optional<std::pair<double, double>> EnvelopeCell::fifty_percent_band() const {
  std::optional<std::pair<double, double>> band;
  for (const LevelResult& l : levels) {
    const auto [lo, hi] = wilson_interval(l.falls, l.runs);
    if (lo > 0.5 || hi < 0.5) continue;
    if (!band) band = std::make_pair(l.level, l.level);
    band->first = std::min(band->first, l.level);
    band->second = std::max(band->second, l.level);
  }
  return band;
}

std::vector<LevelResult> EnvelopeCell::curve() const {
  std::vector<LevelResult> c = levels;
  const bool rising = range.hard > range.easy;
  std::sort(c.begin(), c.end(), [&](const LevelResult& a, const LevelResult& b) {
    return rising ? a.level < b.level : a.level > b.level;
  });
  return c;
}

}  // namespace gaitsweep::engine
