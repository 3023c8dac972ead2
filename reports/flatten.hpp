#pragma once
// Flattening a result's JSON into named scalar columns for tables: nested objects join keys with '.', arrays
// append the element index (tau_peak.0 ... tau_peak.11; legs.FR.stance_time for the per-leg timing).

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace gaitsweep::reports {

using Columns = std::vector<std::pair<std::string, nlohmann::json>>;

[[nodiscard]] Columns flatten(const nlohmann::json& value, const std::string& prefix = "");

/// A scalar as a CSV field: numbers round-trip exactly, null is empty, strings are quoted when needed.
[[nodiscard]] std::string csv_field(const nlohmann::json& scalar);

}  // namespace gaitsweep::reports
