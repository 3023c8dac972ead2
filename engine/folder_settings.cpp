#include "engine/folder_settings.hpp"

#include <string>

#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"

namespace gaitsweep::engine {

void claim_settings_file(const std::filesystem::path& file, const nlohmann::json& settings,
                         std::string_view kind) {
  if (!std::filesystem::exists(file)) {
    write_file(file, settings.dump(2) + '\n');
    return;
  }
  const nlohmann::json old = parse_json_input(read_file(file, file.filename().string()), file.string());
  if (old != settings)
    throw ConfigError(file.string() + " holds another " + std::string(kind) + " (" +
                      json_difference(old, settings) +
                      "); resume with the same settings or give a new --out");
}

}  // namespace gaitsweep::engine
