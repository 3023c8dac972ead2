#pragma once
// A run trace (gaitsweep run --trace) read back by column name.

#include <filesystem>
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace gaitsweep::reports {

struct Trace {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;
  /// The column, or ConfigError naming it and the file.
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const;
  [[nodiscard]] bool has(const std::string& name) const { return columns.count(name) > 0; }
  [[nodiscard]] std::size_t rows() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
  std::string source;
};

/// Throws ConfigError for a missing file, a ragged row or a non-number.
[[nodiscard]] Trace read_trace(const std::filesystem::path& csv);
/// The same from a stream; `source` names it in messages.
[[nodiscard]] Trace read_trace(std::istream& in, const std::string& source);

}  // namespace gaitsweep::reports
