#pragma once
// Bad input anywhere above the gait math is reported with the same type: the CLI maps it (like every
// std::invalid_argument) to exit code 2.

#include "gaits/config_error.hpp"

namespace gaitsweep::engine {
using ConfigError = gaits::ConfigError;
}  // namespace gaitsweep::engine
