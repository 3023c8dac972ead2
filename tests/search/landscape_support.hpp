#pragma once
// What the ranking tests' made-up landscapes share: a deterministic draw per index, and how far an estimate
// lies from the truth.

#include <cmath>
#include <cstdint>
#include <vector>

namespace gaitsweep::testing {

/// A deterministic draw in [0, 1) from an index (a 64-bit mix).
inline double unit_draw(std::uint64_t i) {
  std::uint64_t z = i * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) / 9007199254740992.0;
}

/// The root mean square of estimate - truth.
inline double rms_error(const std::vector<double>& estimate, const std::vector<double>& truth) {
  double s = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) s += (estimate[i] - truth[i]) * (estimate[i] - truth[i]);
  return std::sqrt(s / static_cast<double>(truth.size()));
}

}  // namespace gaitsweep::testing
