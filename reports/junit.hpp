#pragma once
// JUnit XML of bench checks, for CI systems: one test suite per bench suite, one case per check.

#include <filesystem>
#include <string>
#include <vector>

namespace gaitsweep::reports {

/// One pass/fail check as a test case (a bench check: `suite` the bench suite, `message` why it failed).
struct JunitCase {
  std::string suite, name, message;
  bool passed = true;
};

[[nodiscard]] std::string junit_xml(const std::vector<JunitCase>& checks);
/// Throws std::runtime_error naming the path when it cannot be written.
void write_junit(const std::filesystem::path& path, const std::vector<JunitCase>& checks);

}  // namespace gaitsweep::reports
