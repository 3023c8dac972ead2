#pragma once
// Small helpers shared by the test suites: a per-process scratch folder and reading a file whole.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gaitsweep::testing {

/// A folder under the system temp dir, unique to this test process and suite, created if needed.
inline std::filesystem::path scratch_dir(const std::string& suite) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("gaitsweep_" + suite + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace gaitsweep::testing
