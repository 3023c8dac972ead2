#pragma once
// Reading a results log in candidate order without holding it in memory: one pass records where each line
// starts, a second reads them back sorted by "index".

#include <filesystem>
#include <functional>

#include <nlohmann/json.hpp>

namespace gaitsweep::reports {

/// Calls `visit` for every complete, valid line of the log, in increasing "index" order (ties by file
/// position). Returns the number of lines visited.
std::size_t for_each_result_sorted(const std::filesystem::path& log,
                                   const std::function<void(const nlohmann::json&)>& visit);

}  // namespace gaitsweep::reports
