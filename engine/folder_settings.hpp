#pragma once
// A folder's settings file (an atlas's atlas-spec.json, an envelope's envelope.json): what the folder was
// started with, written once, so that a later invocation resumes only the same work.

#include <filesystem>
#include <string_view>

#include <nlohmann/json.hpp>

namespace gaitsweep::engine {

/// Writes `settings` to `file` when it is absent; otherwise compares them with what it holds and throws
/// ConfigError naming the file, the difference and `kind` ("FILE holds another atlas (replicates 4 (8));
/// resume with the same settings or give a new --out").
void claim_settings_file(const std::filesystem::path& file, const nlohmann::json& settings,
                         std::string_view kind);

}  // namespace gaitsweep::engine
