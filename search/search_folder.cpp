#include "search/search_folder.hpp"

#include <set>
#include <stdexcept>

#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "sim/world_factory.hpp"

#ifndef GAITSWEEP_VERSION
#define GAITSWEEP_VERSION "unknown"
#endif

namespace gaitsweep::search {
namespace {

namespace fs = std::filesystem;

// What each backend the search uses simulates with: the settings of a world built for gait 0's base.
nlohmann::json physics_record(const SearchSpec& spec) {
  std::set<std::string> backends;
  for (std::size_t g = 0; g < spec.gaits.size(); ++g)
    backends.insert(std::string(engine::name_of(base_scenario(spec, g).backend)));
  for (const Dimension& d : spec.dimensions)
    if (d.name == "backend")
      for (const nlohmann::json& l : d.labels) backends.insert(l.get<std::string>());
  nlohmann::json out = nlohmann::json::array();
  const sim::A1Model model = sim::default_a1_model();
  for (const std::string& b : backends) {
    engine::Scenario s = base_scenario(spec, 0);
    s.backend = engine::parse_enum<sim::Backend>("backend", b);
    if (!sim::backend_available(s.backend)) {
      out.push_back({{"backend", b}, {"available", false}});
      continue;
    }
    const sim::PhysicsInfo info = sim::make_world(s.backend, model, engine::world_config(s))->info();
    nlohmann::json settings = nlohmann::json::object();
    for (const auto& [k, v] : info.settings) settings[k] = v;
    out.push_back({{"backend", info.backend},
                   {"engine", info.engine},
                   {"version", info.version},
                   {"settings", settings}});
  }
  return out;
}

// The folder, created, with none of its own files a symbolic link, before its lock is taken.
const fs::path& created(const fs::path& dir) {
  fs::create_directories(dir);
  engine::refuse_other_kind(dir, engine::FolderKind::search, "search");
  refuse_search_folder_foreign_files(dir);
  return dir;
}

}  // namespace

void refuse_search_folder_foreign_files(const fs::path& dir) {
  engine::refuse_foreign_files(dir, {".gaitsweep.lock", "search.json", "results.jsonl", "results.csv",
                                     "candidates.csv", "summary.json", "report.md", "report.html"});
}

SearchFolder::SearchFolder(const fs::path& dir, const SearchSpec& spec, const Shard& shard, int workers,
                           bool keep_records)
    : dir_(dir), lock_(created(dir)), keep_records_(keep_records) {
  const fs::path record_path = dir_ / "search.json";
  if (fs::exists(record_path)) {
    const std::optional<nlohmann::json> old_record =
        engine::try_parse_json(engine::read_file(record_path, "search record"));
    const nlohmann::json old = old_record.value_or(nlohmann::json());
    if (!old.is_object() || old.value("spec", nlohmann::json()) != to_json(spec) ||
        old.value("shard", "") != shard.to_string())
      throw engine::ConfigError(
          dir_.string() +
          " holds a different search (its search.json does not match this specification "
          "and shard); choose another --out or remove that folder");
  } else {
    engine::write_file(record_path, search_record(spec, shard, workers).dump(2) + '\n');
  }
}

engine::LogScan SearchFolder::replay(const std::function<void(const engine::RunRecord&)>& visit,
                                     const engine::RecordFilter& filter) {
  if (log_) throw std::logic_error("SearchFolder::replay called twice");
  const fs::path log_path = dir_ / "results.jsonl";
  // A line the filter refuses is named and never reused: its run is run again.
  const engine::LogScan scan = engine::for_each_record(
      log_path,
      [&](const engine::RunRecord& r) {
        if (runs_.count(r.run_id)) return;
        runs_.emplace(r.run_id, Logged{keep_records_ ? std::optional<engine::RunRecord>(r) : std::nullopt});
        visit(r);
      },
      filter);
  log_.emplace(log_path);  // cuts a torn tail before the first append
  return scan;
}

const SearchFolder::Logged* SearchFolder::find(const std::string& run_id) const {
  const auto it = runs_.find(run_id);
  return it == runs_.end() ? nullptr : &it->second;
}

void SearchFolder::append(const std::vector<engine::RunRecord>& records) {
  if (!log_) throw std::logic_error("SearchFolder::append before replay");
  std::vector<std::string> lines;
  lines.reserve(records.size());
  for (const engine::RunRecord& r : records) {
    lines.push_back(engine::to_json(r).dump());
    runs_.emplace(r.run_id, Logged{keep_records_ ? std::optional<engine::RunRecord>(r) : std::nullopt});
  }
  log_->append(lines);
}

SearchRecord read_search_record(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "search.json";
  const nlohmann::json j = engine::parse_json_input(engine::read_file(file, "search.json"), file.string());
  if (!j.is_object() || !j.contains("spec"))
    throw engine::ConfigError(file.string() + " is not a valid search record (no \"spec\")");
  SearchRecord r{.spec = parse_search_spec(j.at("spec"), file.string()), .shard = "0/1"};
  if (j.contains("shard")) {
    if (!j.at("shard").is_string())
      throw engine::ConfigError(file.string() + ": shard = " + j.at("shard").dump() +
                                " is not a text like \"0/1\"");
    r.shard = j.at("shard").get<std::string>();
  }
  return r;
}

nlohmann::json search_record(const SearchSpec& spec, const Shard& shard, int threads) {
  const std::optional<std::uint64_t> total = spec.total_runs(), mine = shard_runs(spec, shard);
  return {{"spec", to_json(spec)},
          {"shard", shard.to_string()},
          {"total_runs", total ? nlohmann::json(*total) : nlohmann::json(nullptr)},
          {"shard_runs", mine ? nlohmann::json(*mine) : nlohmann::json(nullptr)},
          {"engine_version", GAITSWEEP_VERSION},
          {"physics", physics_record(spec)},
          {"threads", threads}};
}

std::optional<std::uint64_t> shard_runs(const SearchSpec& spec, const Shard& shard) {
  const std::optional<std::uint64_t> total = spec.total_runs();
  if (!total) return std::nullopt;
  const std::uint64_t n = *total;
  return n / shard.count + (shard.index < n % shard.count ? 1 : 0);
}

}  // namespace gaitsweep::search
