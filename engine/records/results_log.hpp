#pragma once
// The results log: one self-contained JSON line per finished run, appended by a single writer and synced to
// disk in batches. A line torn by a crash is detected, ignored on read and cut off before the next append.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <functional>
#include <optional>

#include <nlohmann/json.hpp>

#include "engine/records/run_record.hpp"

namespace gaitsweep::engine {

/// Reads every complete line of a log. A last line without its newline, or one that is not valid JSON, is a
/// torn write: it is skipped and counted in *torn.
[[nodiscard]] std::vector<nlohmann::json> read_results_log(const std::filesystem::path& path,
                                                           int* torn = nullptr);

/// What a pass over a log found besides its records.
struct LogScan {
  int torn = 0;                       ///< lines without their newline or not JSON (a cut write)
  std::vector<std::string> rejected;  ///< "FILE:LINE: why" for JSON lines that are not run records
};

/// Decides whether a record belongs to the folder's search: empty to accept it, else why not.
using RecordFilter = std::function<std::optional<std::string>(const RunRecord&)>;

/// Visits every run record of the log in file order, streaming. Returns what it skipped: with a filter, the
/// lines it refuses are rejected ("FILE:LINE: why") and never visited.
LogScan for_each_record(const std::filesystem::path& path, const std::function<void(const RunRecord&)>& visit,
                        const RecordFilter& filter = {});

/// Visits every run record in index order (stable for equal indices), holding only file offsets in memory.
/// Returns how many it visited; *scan (if given) gets what it skipped.
/// A record whose run_id an earlier line already has is a duplicate and skipped; with a filter, a record it
/// refuses is skipped too; both are named in scan->rejected ("FILE:LINE: why").
std::size_t for_each_record_sorted(const std::filesystem::path& path,
                                   const std::function<void(const RunRecord&)>& visit,
                                   LogScan* scan = nullptr, const RecordFilter& filter = {});

class ResultsLog {
 public:
  /// Opens (creating if needed) for appending; a torn tail left by a crash is truncated first.
  explicit ResultsLog(const std::filesystem::path& path);
  ~ResultsLog();
  ResultsLog(const ResultsLog&) = delete;
  ResultsLog& operator=(const ResultsLog&) = delete;

  /// Appends the lines (each one JSON document, no newline inside) and syncs them to disk.
  void append(const std::vector<std::string>& lines);

 private:
  std::FILE* file_ = nullptr;
  std::filesystem::path path_;
};

}  // namespace gaitsweep::engine
