#pragma once
// The results log: one self-contained JSON line per finished run, appended by a single writer and synced to
// disk in batches. A line torn by a crash is detected, ignored on read and cut off before the next append.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gaitsweep::engine {

/// Reads every complete line of a log. A last line without its newline, or one that is not valid JSON, is a
/// torn write: it is skipped and counted in *torn.
[[nodiscard]] std::vector<nlohmann::json> read_results_log(const std::filesystem::path& path,
                                                           int* torn = nullptr);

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
