#pragma once
// A specified, portable random stream: SplitMix64 with our own uniform mapping, so the same seed gives the
// same numbers on every platform and standard library (std distributions are not specified).

#include <cstdint>

namespace gaitsweep::gaits {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// The stream's position: SplitMix64(state()) continues it exactly (a checkpoint keeps it).
  [[nodiscard]] std::uint64_t state() const { return state_; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

 private:
  std::uint64_t state_;
};

/// A seed for stream `index` of a parent seed (decorrelated by one SplitMix64 round).
inline std::uint64_t derive_seed(std::uint64_t parent, std::uint64_t index) {
  SplitMix64 g(parent ^ (0xD1B54A32D192ED03ull * (index + 1)));
  return g.next();
}

}  // namespace gaitsweep::gaits
