#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace gaitsweep::gaits {

/// Bad input to the gait math (an unknown gait, an inconsistent phase matrix, a parameter out of range).
/// Derives from std::invalid_argument, which the CLI maps to exit code 2.
class ConfigError : public std::invalid_argument {
 public:
  explicit ConfigError(const std::string& what) : std::invalid_argument(what) {}
};

/// Throws ConfigError "field = value is out of range; expected lo <= field <= hi [unit]" unless lo <= value
/// <= hi (NaN is out of every range).
void require_in_range(std::string_view field, double value, double lo, double hi, std::string_view unit);

}  // namespace gaitsweep::gaits
