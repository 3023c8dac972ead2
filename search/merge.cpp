#include "search/merge.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "engine/config_error.hpp"
#include "engine/results_log.hpp"

namespace gaitsweep::search {

std::uint64_t merge_searches(const std::vector<std::filesystem::path>& dirs,
                             const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  using engine::ConfigError;
  if (dirs.empty()) throw ConfigError("merge: give at least one search folder");
  nlohmann::json spec;
  std::uint64_t total = 0;
  std::map<std::uint64_t, nlohmann::json> by_index;
  std::set<std::string> ids;
  for (const fs::path& d : dirs) {
    std::ifstream in(d / "search.json");
    if (!in) throw ConfigError("merge: " + d.string() + " has no search.json; is it a search folder?");
    const nlohmann::json record = nlohmann::json::parse(in, nullptr, false);
    if (record.is_discarded() || !record.contains("spec"))
      throw ConfigError("merge: " + (d / "search.json").string() + " is not a valid search record");
    if (spec.is_null()) {
      spec = record["spec"];
      total = record.value("total_runs", std::uint64_t{0});
    } else if (record["spec"] != spec) {
      throw ConfigError("merge: " + d.string() + " holds a different specification from " +
                        dirs.front().string());
    }
    for (nlohmann::json& line : engine::read_results_log(d / "results.jsonl")) {
      const std::string id = line.value("run_id", "");
      const std::uint64_t index = line.value("index", std::uint64_t{0});
      if (!ids.insert(id).second || by_index.count(index))
        throw ConfigError("merge: run " + id + " (index " + std::to_string(index) +
                          ") appears twice; found again in " + d.string());
      by_index.emplace(index, std::move(line));
    }
  }
  if (by_index.size() != total) {
    std::uint64_t first_missing = 0;
    while (by_index.count(first_missing)) ++first_missing;
    throw ConfigError("merge: " + std::to_string(total - std::min<std::uint64_t>(total, by_index.size())) +
                      " of " + std::to_string(total) + " runs are missing (the first is index " +
                      std::to_string(first_missing) + "); run or resume the missing shards first");
  }
  fs::create_directories(out);
  if (fs::exists(out / "results.jsonl")) fs::remove(out / "results.jsonl");
  {
    nlohmann::json record = {{"spec", spec}, {"shard", "0/1"}, {"total_runs", total}, {"shard_runs", total}};
    nlohmann::json from = nlohmann::json::array();
    for (const fs::path& d : dirs) from.push_back(d.string());
    record["merged_from"] = from;
    std::ofstream o(out / "search.json");
    o << record.dump(2) << '\n';
  }
  engine::ResultsLog log(out / "results.jsonl");
  std::vector<std::string> lines;
  for (const auto& [index, line] : by_index) {
    lines.push_back(line.dump());
    if (lines.size() == 4096) {
      log.append(lines);
      lines.clear();
    }
  }
  log.append(lines);
  return total;
}

}  // namespace gaitsweep::search
