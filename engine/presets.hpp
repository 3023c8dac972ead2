#pragma once
// The seed's parameter sets for the six gaits (engine/presets/*.json, embedded at build time), by name:
// "trot" (the hand-modified set the seed's tables use), "trot/grid-best", "trot/fast", "trot/slow", ...

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gaits/gait_params.hpp"

namespace gaitsweep::engine {

/// (file stem, JSON text) of every shipped preset file.
[[nodiscard]] std::vector<std::pair<std::string_view, std::string_view>> embedded_preset_files();

/// Every preset name, "gait" and "gait/variant", sorted.
[[nodiscard]] std::vector<std::string> preset_names();

/// The preset `variant` of the gait a preset name starts with ("trot/grid-best", "hand" -> "trot/hand"), when
/// there is one.
[[nodiscard]] std::optional<std::string> gait_variant(std::string_view preset, std::string_view variant);

/// The parameters of a preset. Throws ConfigError listing the known names.
[[nodiscard]] gaits::GaitParams preset_params(std::string_view name);

/// Where the preset comes from in the seed (its "source" text).
[[nodiscard]] std::string preset_source(std::string_view name);

}  // namespace gaitsweep::engine
