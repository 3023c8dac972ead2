#include "search/merge.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/folder_lock.hpp"
#include "engine/json_input.hpp"
#include "engine/records/results_log.hpp"
#include "engine/records/validation.hpp"
#include "search/record_filter.hpp"
#include "search/search_folder.hpp"
#include "search/search_spec.hpp"

namespace gaitsweep::search {

std::uint64_t merge_searches(const std::vector<std::filesystem::path>& dirs,
                             const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  using engine::ConfigError;
  if (dirs.empty()) throw ConfigError("merge: give at least one search folder");
  nlohmann::json spec;
  std::uint64_t total = 0;
  std::map<std::uint64_t, engine::RunRecord> by_index;
  std::set<std::string> ids;
  std::uint64_t searched = 0;  // the search's runs; an unsharded folder also holds its validation's
  std::optional<SearchSpec> parsed;
  engine::RecordFilter filter;
  for (const fs::path& d : dirs) {
    if (!fs::exists(d / "search.json"))
      throw ConfigError("merge: " + d.string() + " has no search.json; is it a search folder?");
    const nlohmann::json record =
        engine::try_parse_json(engine::read_file(d / "search.json", "merge")).value_or(nlohmann::json());
    if (!record.is_object() || !record.contains("spec"))
      throw ConfigError("merge: " + (d / "search.json").string() + " is not a valid search record");
    if (spec.is_null()) {
      spec = record["spec"];
      if (!record.contains("total_runs") || !record["total_runs"].is_number_unsigned())
        throw ConfigError("merge: " + d.string() +
                          " is a search whose size is not known in advance (an adaptive "
                          "sampler); only sharded searches of a fixed space can be merged");
      total = record["total_runs"].get<std::uint64_t>();
    } else if (record["spec"] != spec) {
      throw ConfigError("merge: " + d.string() + " holds a different specification from " +
                        dirs.front().string());
    }
    if (!filter) {
      parsed = parse_search_spec(spec, (d / "search.json").string());
      filter = record_filter(*parsed);
    }
    const engine::LogScan scan =
        engine::for_each_record(d / "results.jsonl", [&](const engine::RunRecord& r) {
          if (const std::optional<std::string> why = filter(r))
            throw ConfigError("merge: " + (d / "results.jsonl").string() + ": run " + r.run_id + ": " + *why);
          if (!ids.insert(r.run_id).second || by_index.count(r.index))
            throw ConfigError("merge: run " + r.run_id + " (index " + std::to_string(r.index) +
                              ") appears twice; found again in " + d.string());
          by_index.emplace(r.index, r);
          searched += engine::is_validation_run(r) ? 0 : 1;
        });
    if (!scan.rejected.empty()) throw ConfigError("merge: " + scan.rejected.front());
  }
  if (searched != total) {
    std::uint64_t first_missing = 0;
    while (by_index.count(first_missing)) ++first_missing;
    throw ConfigError("merge: " + std::to_string(total - std::min<std::uint64_t>(total, searched)) + " of " +
                      std::to_string(total) + " runs are missing (the first is index " +
                      std::to_string(first_missing) + "); run or resume the missing shards first");
  }
  fs::create_directories(out);
  refuse_search_folder_foreign_files(out);
  engine::refuse_other_kind(out, engine::FolderKind::search, "merge");
  const engine::FolderLock lock(out);
  // A folder of another search is not ours to replace; the same search merged again is.
  if (fs::exists(out / "search.json")) {
    const nlohmann::json old = engine::try_parse_json(engine::read_file(out / "search.json", "merge --out"))
                                   .value_or(nlohmann::json());
    if (!old.is_object() || old.value("spec", nlohmann::json()) != spec)
      throw ConfigError("merge: " + out.string() +
                        " holds another search (its search.json is not this specification); choose another "
                        "--out or remove that folder");
  }
  // What the folder holds beyond the shards (the validation stage run after an earlier merge) is kept: a
  // merge never drops a run.
  if (fs::exists(out / "results.jsonl")) {
    (void)engine::for_each_record(out / "results.jsonl", [&](const engine::RunRecord& r) {
      if (filter(r) || ids.count(r.run_id)) return;  // not this search's, or a shard's run again
      if (by_index.count(r.index))
        throw ConfigError("merge: " + (out / "results.jsonl").string() + ": run " + r.run_id + " has index " +
                          std::to_string(r.index) +
                          ", which a shard's run has; remove that folder or choose "
                          "another --out");
      ids.insert(r.run_id);
      by_index.emplace(r.index, r);
    });
  }
  {
    nlohmann::json record = {{"spec", spec}, {"shard", "0/1"}, {"total_runs", total}, {"shard_runs", total}};
    nlohmann::json from = nlohmann::json::array();
    for (const fs::path& d : dirs) from.push_back(d.string());
    record["merged_from"] = from;
    engine::write_file(out / "search.json", record.dump(2) + '\n');
  }
  // Written beside the log and renamed over it: a merge killed at any moment leaves the old log or the new.
  const fs::path temp = engine::temp_path_for(out / "results.jsonl");
  fs::remove(temp);
  {
    engine::ResultsLog log(temp);
    std::vector<std::string> lines;
    for (const auto& [index, record] : by_index) {
      lines.push_back(engine::to_json(record).dump());
      if (lines.size() == 4096) {
        log.append(lines);
        lines.clear();
      }
    }
    log.append(lines);
  }
  engine::commit_file(temp, out / "results.jsonl");
  return total;
}

}  // namespace gaitsweep::search
