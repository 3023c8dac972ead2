#pragma once
// The gait-quality suite: every preset run once on flat ground, each figure checked against the band in an
// expectations file (engine/gait_expectations.json is what our engine achieves today, with sensible bands).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/a1_model.hpp"

namespace gaitsweep::engine {

struct GaitCheck {
  std::string name;    ///< e.g. "trot.v_base"
  double value = 0.0;  ///< measured (NaN-free: a missing value fails the check with a message)
  double lo = 0.0, hi = 0.0;
  bool passed = false;
  std::string message;  ///< why it failed, or empty
};

/// The shipped expectations (engine/gait_expectations.json).
[[nodiscard]] nlohmann::json default_gait_expectations();

/// Runs every preset of `expectations` on `threads` threads and checks each figure. Bands are widened by
/// `tolerance` (a fraction: 0.1 widens [lo, hi] to [lo (1 - 0.1), hi (1 + 0.1)]). Throws ConfigError for a
/// malformed expectations document.
[[nodiscard]] std::vector<GaitCheck> run_gait_checks(const sim::A1Model& model,
                                                     const nlohmann::json& expectations, int threads,
                                                     double tolerance);

}  // namespace gaitsweep::engine
