#pragma once
// A candidate measured over replicates: the spread of its objective and the score a search ranks it by.

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

namespace gaitsweep::engine {

/// How replicates are summarised into one score (higher is better).
enum class ScoreKind {
  mean,    ///< the mean objective
  median,  ///< robust to a few outliers
  cvar,    ///< conditional value at risk: the mean of the worst quarter (at least one run)
  min,     ///< the worst replicate
};
/// The score kinds' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 4> enum_names(ScoreKind) {
  return {"mean", "median", "cvar", "min"};
}

struct ReplicateStats {
  std::size_t runs = 0;
  double mean = 0, std_dev = 0, std_error = 0;  ///< std_dev and std_error are 0 for one run
  double median = 0, cvar = 0, min = 0, max = 0;
  double fall_rate = 0;  ///< fraction of runs that fell (either rule) or failed
  double score = 0;      ///< the statistic ScoreKind names
};

/// The median of `values` (the mean of the middle two for an even count; 0 for none).
[[nodiscard]] double median(std::vector<double> values);

/// The two-sided normal quantile of a confidence (1.96 at 0.95).
[[nodiscard]] double normal_quantile(double confidence);

/// The statistics of `objectives` (a failed run counts as 0, as eq. 18 scores a fall); `fallen[i]` whether
/// run i fell or failed. Empty input gives runs = 0.
[[nodiscard]] ReplicateStats replicate_stats(const std::vector<double>& objectives,
                                             const std::vector<bool>& fallen, ScoreKind kind);

}  // namespace gaitsweep::engine
