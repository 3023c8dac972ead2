#pragma once

#include <stdexcept>
#include <string>

namespace gaitsweep::gaits {

/// Bad input to the gait math (an unknown gait, an inconsistent phase matrix, a parameter out of range).
/// Derives from std::invalid_argument, which the CLI maps to exit code 2.
class ConfigError : public std::invalid_argument {
 public:
  explicit ConfigError(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace gaitsweep::gaits
