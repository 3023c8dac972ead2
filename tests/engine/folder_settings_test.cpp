// A folder's settings file: written when absent, the same settings accepted again, others refused with the
// difference named.

#include "engine/folder_settings.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "engine/config_error.hpp"
#include "test_support.hpp"

namespace gaitsweep::engine {
namespace {
namespace fs = std::filesystem;

TEST(FolderSettings, WrittenOnceThenTheSameAcceptedAndAnotherRefusedByItsDifference) {
  const fs::path dir = testing::scratch_dir("folder_settings");
  const fs::path file = dir / "envelope.json";
  fs::remove(file);
  const nlohmann::json settings = {{"replicates", 8}, {"gaits", {"trot"}}};
  claim_settings_file(file, settings, "envelope");
  EXPECT_EQ(nlohmann::json::parse(testing::slurp(file)), settings);
  EXPECT_EQ(testing::slurp(file).back(), '\n');
  EXPECT_NO_THROW(claim_settings_file(file, settings, "envelope"));

  const nlohmann::json other = {{"replicates", 4}, {"gaits", {"trot"}}};
  try {
    claim_settings_file(file, other, "envelope");
    FAIL() << "other settings accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    // the folder's value first, this call's in brackets
    EXPECT_NE(m.find(file.string() + " holds another envelope (replicates 8 (4))"), std::string::npos) << m;
    EXPECT_NE(m.find("give a new --out"), std::string::npos) << m;
  }
  EXPECT_EQ(nlohmann::json::parse(testing::slurp(file)), settings);  // the refused call changed nothing
}

TEST(FolderSettings, AFileThatIsNoJsonIsNamedNotOverwritten) {
  const fs::path dir = testing::scratch_dir("folder_settings");
  const fs::path file = dir / "atlas-spec.json";
  std::ofstream(file) << "{\"band\": 0.2";
  EXPECT_THROW(claim_settings_file(file, {{"band", 0.2}}, "atlas"), ConfigError);
  EXPECT_EQ(testing::slurp(file), "{\"band\": 0.2");
}

}  // namespace
}  // namespace gaitsweep::engine
