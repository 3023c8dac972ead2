#pragma once

#include <stdexcept>
#include <string>

namespace gaitsweep::sim {

/// Bad input to the simulation: a missing or malformed model, an invalid world setting.
/// Derives from std::invalid_argument, which the CLI maps to exit code 2.
class ModelError : public std::invalid_argument {
 public:
  explicit ModelError(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace gaitsweep::sim
