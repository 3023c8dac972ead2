#pragma once
// JUnit XML of bench checks, for CI systems: one test suite per bench suite, one case per check.

#include <filesystem>
#include <vector>

#include "engine/bench/bench_suite.hpp"

namespace gaitsweep::reports {

[[nodiscard]] std::string junit_xml(const std::vector<engine::BenchCheck>& checks);
/// Throws std::runtime_error naming the path when it cannot be written.
void write_junit(const std::filesystem::path& path, const std::vector<engine::BenchCheck>& checks);

}  // namespace gaitsweep::reports
