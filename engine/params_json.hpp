#pragma once
// Gait parameters as JSON: the format of --params files, preset variants and search bases.
//
//   {"gait": "trot", "controller": "cartesian", "omega_swing": "16pi", "h": 0.27,
//    "kp_joint": [320, 160, 160], "kd_cart": [44, 44, 44], "phi": [[...4x4...]], "heading_control": true}
//
// Scalars are any name of gaits::param_table(); a number may be written "16pi" or "pi/8". Unknown keys are
// errors.

#include <string_view>

#include <nlohmann/json.hpp>

#include "gaits/gait_params.hpp"

namespace gaitsweep::engine {

/// Applies the keys of `object` to `params`. Throws ConfigError naming `where`, the key and what is accepted.
void apply_params_json(gaits::GaitParams& params, const nlohmann::json& object, std::string_view where);

/// Every field of `params` as a JSON object that apply_params_json reads back to the same values.
[[nodiscard]] nlohmann::json params_to_json(const gaits::GaitParams& params);

/// A number, or a string "<k>pi", "<k>*pi", "pi/<k>", "pi". Throws ConfigError naming `field`.
[[nodiscard]] double json_number(const nlohmann::json& value, std::string_view field);

}  // namespace gaitsweep::engine
