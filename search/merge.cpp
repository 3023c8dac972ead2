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

namespace {

namespace fs = std::filesystem;
using engine::ConfigError;

// The shards' runs, by index, and the search they belong to.
struct Shards {
  nlohmann::json spec;
  std::uint64_t total = 0;  ///< the search's runs, from its search.json
  std::map<std::uint64_t, engine::RunRecord> by_index;
  std::set<std::string> ids;
  std::uint64_t searched = 0;  ///< the search's runs found; an unsharded folder also holds its validation's
  engine::RecordFilter filter;
};

// A shard's search.json: its specification, checked against the others'.
void read_shard_record(const fs::path& d, const fs::path& first, Shards& shards) {
  if (!fs::exists(d / "search.json"))
    throw ConfigError("merge: " + d.string() + " has no search.json; is it a search folder?");
  const nlohmann::json record =
      engine::try_parse_json(engine::read_file(d / "search.json", "merge")).value_or(nlohmann::json());
  if (!record.is_object() || !record.contains("spec"))
    throw ConfigError("merge: " + (d / "search.json").string() + " is not a valid search record");
  if (shards.spec.is_null()) {
    shards.spec = record["spec"];
    if (!record.contains("total_runs") || !record["total_runs"].is_number_unsigned())
      throw ConfigError("merge: " + d.string() +
                        " is a search whose size is not known in advance (an adaptive "
                        "sampler); only sharded searches of a fixed space can be merged");
    shards.total = record["total_runs"].get<std::uint64_t>();
  } else if (record["spec"] != shards.spec) {
    throw ConfigError("merge: " + d.string() + " holds a different specification from " + first.string());
  }
  if (!shards.filter)
    shards.filter = record_filter(parse_search_spec(shards.spec, (d / "search.json").string()));
}

// Every shard's runs, each checked against the search's filter and found once; all the search's runs there.
Shards read_shards(const std::vector<fs::path>& dirs) {
  Shards shards;
  for (const fs::path& d : dirs) {
    read_shard_record(d, dirs.front(), shards);
    const engine::LogScan scan =
        engine::for_each_record(d / "results.jsonl", [&](const engine::RunRecord& r) {
          if (const std::optional<std::string> why = shards.filter(r))
            throw ConfigError("merge: " + (d / "results.jsonl").string() + ": run " + r.run_id + ": " + *why);
          if (!shards.ids.insert(r.run_id).second || shards.by_index.count(r.index))
            throw ConfigError("merge: run " + r.run_id + " (index " + std::to_string(r.index) +
                              ") appears twice; found again in " + d.string());
          shards.by_index.emplace(r.index, r);
          shards.searched += engine::is_validation_run(r) ? 0 : 1;
        });
    if (!scan.rejected.empty()) throw ConfigError("merge: " + scan.rejected.front());
  }
  if (shards.searched != shards.total) {
    std::uint64_t first_missing = 0;
    while (shards.by_index.count(first_missing)) ++first_missing;
    throw ConfigError("merge: " + std::to_string(shards.total - std::min(shards.total, shards.searched)) +
                      " of " + std::to_string(shards.total) + " runs are missing (the first is index " +
                      std::to_string(first_missing) + "); run or resume the missing shards first");
  }
  return shards;
}

// The output folder: another search's is not ours to replace; the same search merged again is, and what it
// holds beyond the shards (the validation stage run after an earlier merge) is kept: a merge never drops a
// run.
void keep_earlier_merge(const fs::path& out, Shards& shards) {
  if (fs::exists(out / "search.json")) {
    const nlohmann::json old = engine::try_parse_json(engine::read_file(out / "search.json", "merge --out"))
                                   .value_or(nlohmann::json());
    if (!old.is_object() || old.value("spec", nlohmann::json()) != shards.spec)
      throw ConfigError("merge: " + out.string() +
                        " holds another search (its search.json is not this specification); choose another "
                        "--out or remove that folder");
  }
  if (!fs::exists(out / "results.jsonl")) return;
  (void)engine::for_each_record(out / "results.jsonl", [&](const engine::RunRecord& r) {
    if (shards.filter(r) || shards.ids.count(r.run_id)) return;  // not this search's, or a shard's run again
    if (shards.by_index.count(r.index))
      throw ConfigError("merge: " + (out / "results.jsonl").string() + ": run " + r.run_id + " has index " +
                        std::to_string(r.index) +
                        ", which a shard's run has; remove that folder or choose "
                        "another --out");
    shards.ids.insert(r.run_id);
    shards.by_index.emplace(r.index, r);
  });
}

// The merged log, written beside the old one and renamed over it: a merge killed at any moment leaves the
// old log or the new.
void write_merged_log(const fs::path& out, const Shards& shards) {
  const fs::path temp = engine::temp_path_for(out / "results.jsonl");
  fs::remove(temp);
  {
    engine::ResultsLog log(temp);
    std::vector<std::string> lines;
    for (const auto& [index, record] : shards.by_index) {
      lines.push_back(engine::to_json(record).dump());
      if (lines.size() == 4096) {
        log.append(lines);
        lines.clear();
      }
    }
    log.append(lines);
  }
  engine::commit_file(temp, out / "results.jsonl");
}

}  // namespace

std::uint64_t merge_searches(const std::vector<std::filesystem::path>& dirs,
                             const std::filesystem::path& out) {
  if (dirs.empty()) throw ConfigError("merge: give at least one search folder");
  Shards shards = read_shards(dirs);
  fs::create_directories(out);
  refuse_search_folder_foreign_files(out);
  engine::refuse_other_kind(out, engine::FolderKind::search, "merge");
  const engine::FolderLock lock(out);
  keep_earlier_merge(out, shards);
  nlohmann::json record = {
      {"spec", shards.spec}, {"shard", "0/1"}, {"total_runs", shards.total}, {"shard_runs", shards.total}};
  nlohmann::json from = nlohmann::json::array();
  for (const fs::path& d : dirs) from.push_back(d.string());
  record["merged_from"] = from;
  engine::write_file(out / "search.json", record.dump(2) + '\n');
  write_merged_log(out, shards);
  return shards.total;
}

}  // namespace gaitsweep::search
