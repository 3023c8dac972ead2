#pragma once
// Small helpers shared by the test suites: a per-process scratch folder, cleaned up after a passing run,
// and reading a file whole.

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <system_error>

#include <gtest/gtest.h>

namespace gaitsweep::testing {

/// The scratch folders a test process made. They are removed when the process ends, unless a test
/// failed: then they are kept for a look, and their paths printed.
class ScratchFolders {
 public:
  ScratchFolders() = default;
  ScratchFolders(const ScratchFolders&) = delete;
  ScratchFolders& operator=(const ScratchFolders&) = delete;
  ~ScratchFolders() {
    const bool failed = ::testing::UnitTest::GetInstance()->Failed();
    for (const std::filesystem::path& d : folders_) {
      std::error_code ec;
      if (failed)
        std::fprintf(stderr, "a test failed: its scratch folder %s is kept\n", d.c_str());
      else
        std::filesystem::remove_all(d, ec);
    }
  }
  void add(const std::filesystem::path& d) { folders_.insert(d); }

 private:
  std::set<std::filesystem::path> folders_;
};

/// This process's scratch folders (one list per test program).
inline ScratchFolders& scratch_folders() {
  static ScratchFolders folders;
  return folders;
}

/// A folder under the system temp dir, unique to this test process and suite, created if needed and
/// removed when the process ends with every test passed.
inline std::filesystem::path scratch_dir(const std::string& suite) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("gaitsweep_" + suite + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  scratch_folders().add(d);
  return d;
}

/// An empty folder NAME in this process's scratch folder (removed first if an earlier test left it).
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = scratch_dir("fresh") / name;
  std::filesystem::remove_all(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace gaitsweep::testing
