#pragma once
// A search's folder, its storage (as Optuna's Storage under a Study): it owns the folder's lock,
// search.json (written once, compared on every resume) and the results log with its replay. What the folder
// knows of each run is keyed by run id: that it ran, and, for an adaptive sampler that must be told it again
// on resume, its record.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/folder_lock.hpp"
#include "engine/records/results_log.hpp"
#include "engine/records/run_record.hpp"
#include "search/search_spec.hpp"
#include "search/shard.hpp"

namespace gaitsweep::search {

/// Throws ConfigError naming the first file a search folder owns (the lock, search.json, the log, the
/// outputs) that is a symbolic link in `dir`.
void refuse_search_folder_foreign_files(const std::filesystem::path& dir);

class SearchFolder {
 public:
  /// Creates the folder and takes its lock (ConfigError naming the process that holds it); writes
  /// search.json or, when it exists, checks that it is this specification and shard (ConfigError otherwise).
  /// `workers` is recorded in search.json. Keeps each logged run's record when `keep_records`.
  SearchFolder(const std::filesystem::path& dir, const SearchSpec& spec, const Shard& shard, int workers,
               bool keep_records);

  /// Reads the log once, streaming: visits the first line of each run id in file order and remembers the id
  /// (and the record when kept). Returns the torn lines, and the lines that are no run records or that the
  /// filter refuses (search::record_filter: lines this search could not have written), which are never
  /// reused. Call it once, before any append.
  engine::LogScan replay(const std::function<void(const engine::RunRecord&)>& visit,
                         const engine::RecordFilter& filter = {});

  /// What the folder knows of a run: nothing (it never ran), or that it ran, with its record when kept.
  struct Logged {
    std::optional<engine::RunRecord> record;
  };
  [[nodiscard]] const Logged* find(const std::string& run_id) const;

  /// Appends the records to the log in their order and syncs it.
  void append(const std::vector<engine::RunRecord>& records);

 private:
  std::filesystem::path dir_;
  engine::FolderLock lock_;
  bool keep_records_;
  std::unordered_map<std::string, Logged> runs_;
  std::optional<engine::ResultsLog> log_;  ///< opened by replay()
};

/// The search.json document of a sweep: the spec and shard (what resume compares), counts, the version and
/// what the runs simulate with (backend, its version, solver settings).
[[nodiscard]] nlohmann::json search_record(const SearchSpec& spec, const Shard& shard, int threads);

/// What a search folder's search.json says that its readers need: the spec, and the shard ("0/1" for an
/// unsharded search).
struct SearchRecord {
  SearchSpec spec;
  std::string shard = "0/1";
};
/// Reads DIR/search.json. Throws ConfigError naming the file when it is unreadable or no search record.
[[nodiscard]] SearchRecord read_search_record(const std::filesystem::path& dir);

/// The runs of `spec` that a shard owns (every run for an unsharded search), when the sampler knows.
[[nodiscard]] std::optional<std::uint64_t> shard_runs(const SearchSpec& spec, const Shard& shard);

}  // namespace gaitsweep::search
