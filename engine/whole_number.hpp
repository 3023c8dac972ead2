#pragma once
// A count written in JSON as a user writes it: 1000, or 1e3 and 1000.0, which are that number exactly. A
// float is exact as a whole number up to 2^53; past that it is refused rather than rounded.

#include <cmath>
#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

namespace gaitsweep::engine {

/// The non-negative whole number v is (an integer, or a float with no fraction up to 2^53); empty otherwise.
[[nodiscard]] inline std::optional<std::uint64_t> exact_count(const nlohmann::json& v) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  if (v.is_number_integer())
    return v.get<std::int64_t>() >= 0 ? std::optional<std::uint64_t>(v.get<std::int64_t>()) : std::nullopt;
  if (!v.is_number_float()) return std::nullopt;
  const double d = v.get<double>();
  if (!std::isfinite(d) || std::trunc(d) != d || d < 0 || d > 0x1p53) return std::nullopt;
  return static_cast<std::uint64_t>(d);
}

}  // namespace gaitsweep::engine
