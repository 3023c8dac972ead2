#include "engine/presets.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/params_json.hpp"

namespace gaitsweep::engine {
namespace {

struct Located {
  nlohmann::json file;
  std::string variant;
};

Located locate(std::string_view name) {
  const std::size_t slash = name.find('/');
  const std::string_view stem = name.substr(0, slash);
  for (const auto& [file_stem, text] : embedded_preset_files()) {
    if (file_stem != stem) continue;
    nlohmann::json file = nlohmann::json::parse(text);
    std::string variant = slash == std::string_view::npos ? file["default"].get<std::string>()
                                                          : std::string(name.substr(slash + 1));
    if (!file["variants"].contains(variant)) break;
    return {std::move(file), std::move(variant)};
  }
  std::string known;
  for (const std::string& n : preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError("preset '" + std::string(name) + "' is unknown; accepted: " + known);
}

void apply_variant(gaits::GaitParams& p, const nlohmann::json& variants, const std::string& name, int depth) {
  if (depth > 8) throw ConfigError("preset variant '" + name + "' extends itself");
  nlohmann::json v = variants.at(name);
  if (v.contains("extends")) apply_variant(p, variants, v["extends"].get<std::string>(), depth + 1);
  v.erase("extends");
  v.erase("source");
  apply_params_json(p, v, "preset " + name);
}

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& [stem, text] : embedded_preset_files()) {
    const nlohmann::json file = nlohmann::json::parse(text);
    names.emplace_back(stem);
    for (const auto& [variant, body] : file["variants"].items())
      names.push_back(std::string(stem) + "/" + variant);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::optional<std::string> gait_variant(std::string_view preset, std::string_view variant) {
  const std::string own = std::string(preset.substr(0, preset.find('/'))) + "/" + std::string(variant);
  const std::vector<std::string> names = preset_names();
  if (std::find(names.begin(), names.end(), own) == names.end()) return std::nullopt;
  return own;
}

gaits::GaitParams preset_params(std::string_view name) {
  const Located at = locate(name);
  gaits::GaitParams p;
  p.gait = engine::parse_enum<gaits::Gait>("gait", at.file["gait"].get<std::string>());
  p.phi = gaits::phase_offsets(p.gait);
  apply_variant(p, at.file["variants"], at.variant, 0);
  return p;
}

std::string preset_source(std::string_view name) {
  const Located at = locate(name);
  return at.file["variants"][at.variant].value("source", "");
}

}  // namespace gaitsweep::engine
