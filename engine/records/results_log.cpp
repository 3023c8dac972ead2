#include "engine/records/results_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unordered_map>

#include <fcntl.h>
#include <unistd.h>

#include "engine/file_io.hpp"
#include "engine/folder_lock.hpp"
#include "engine/json_input.hpp"

namespace gaitsweep::engine {
namespace {

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::vector<nlohmann::json> read_results_log(const std::filesystem::path& path, int* torn) {
  std::vector<nlohmann::json> out;
  int bad = 0;
  if (std::filesystem::exists(path)) {
    const std::string text = read_all(path);
    std::size_t start = 0;
    while (start < text.size()) {
      const std::size_t end = text.find('\n', start);
      if (end == std::string::npos) {  // no newline: the write was cut short
        ++bad;
        break;
      }
      const std::string line = text.substr(start, end - start);
      start = end + 1;
      if (line.empty()) continue;
      std::optional<nlohmann::json> j = try_parse_json(line);
      if (!j || !j->is_object()) {
        ++bad;
        continue;
      }
      out.push_back(std::move(*j));
    }
  }
  if (torn) *torn = bad;
  return out;
}

namespace {

// Calls line(offset, number, text) for every complete line; counts a last line without its newline as torn.
void for_each_line(const std::filesystem::path& path,
                   const std::function<void(std::streamoff, std::size_t, const std::string&)>& line,
                   int& torn) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;
  std::string text;
  std::streamoff at = 0;
  std::size_t number = 0;
  while (std::getline(in, text)) {
    ++number;
    const bool complete = !in.eof();
    const std::streamoff next = complete ? static_cast<std::streamoff>(in.tellg()) : at;
    if (!complete) {
      if (!text.empty()) ++torn;
      break;
    }
    if (!text.empty()) line(at, number, text);
    at = next;
  }
}

// The record of one line, or empty (with the reason in scan) when it is not one.
std::optional<RunRecord> parse_line(const std::filesystem::path& path, std::size_t number,
                                    const std::string& text, LogScan& scan) {
  const std::optional<nlohmann::json> parsed = try_parse_json(text);
  if (!parsed || !parsed->is_object()) {
    ++scan.torn;
    return std::nullopt;
  }
  const nlohmann::json& j = *parsed;
  const std::string where = path.string() + ":" + std::to_string(number);
  try {
    return run_record_from_json(j, where);
  } catch (const std::invalid_argument& e) {
    scan.rejected.push_back(e.what());
    return std::nullopt;
  }
}

}  // namespace

LogScan for_each_record(const std::filesystem::path& path, const std::function<void(const RunRecord&)>& visit,
                        const RecordFilter& filter) {
  LogScan scan;
  for_each_line(
      path,
      [&](std::streamoff, std::size_t number, const std::string& text) {
        std::optional<RunRecord> r = parse_line(path, number, text, scan);
        if (!r) return;
        if (filter)
          if (const std::optional<std::string> why = filter(*r)) {
            scan.rejected.push_back(path.string() + ":" + std::to_string(number) + ": " + *why);
            return;
          }
        visit(*r);
      },
      scan.torn);
  return scan;
}

std::size_t for_each_record_sorted(const std::filesystem::path& path,
                                   const std::function<void(const RunRecord&)>& visit, LogScan* scan_out,
                                   const RecordFilter& filter) {
  struct Entry {
    std::uint64_t index;
    std::streamoff offset;
    std::size_t number;
  };
  std::vector<Entry> entries;
  LogScan scan;
  std::unordered_map<std::string, std::size_t> seen;  // run_id -> line
  for_each_line(
      path,
      [&](std::streamoff offset, std::size_t number, const std::string& text) {
        std::optional<RunRecord> r = parse_line(path, number, text, scan);
        if (!r) return;
        const std::string where = path.string() + ":" + std::to_string(number) + ": ";
        if (const auto it = seen.find(r->run_id); it != seen.end()) {
          scan.rejected.push_back(where + "run " + r->run_id + " duplicates line " +
                                  std::to_string(it->second));
          return;
        }
        if (filter)
          if (const std::optional<std::string> why = filter(*r)) {
            scan.rejected.push_back(where + *why);
            return;
          }
        seen.emplace(r->run_id, number);
        entries.push_back({r->index, offset, number});
      },
      scan.torn);
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.index < b.index; });
  std::ifstream in(path, std::ios::binary);
  std::string text;
  LogScan again;
  for (const Entry& e : entries) {
    in.seekg(e.offset);
    std::getline(in, text);
    if (std::optional<RunRecord> r = parse_line(path, e.number, text, again)) visit(*r);
  }
  if (scan_out) *scan_out = scan;
  return entries.size();
}

ResultsLog::ResultsLog(const std::filesystem::path& path) : path_(path) {
  refuse_foreign_files(path.parent_path(), {path.filename().string()});
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0)
    throw IoError("cannot open results log '" + path.string() + "' for appending: " + std::strerror(errno));
  file_ = ::fdopen(fd, "ab");
  if (!file_) {
    const int e = errno;
    ::close(fd);
    throw IoError("cannot open results log '" + path.string() + "' for appending: " + std::strerror(e));
  }
  // A torn tail left by a crash is cut off, on the file this log opened (never through a link).
  const std::string text = read_all(path);
  const std::size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (keep != text.size() && ::ftruncate(fd, static_cast<off_t>(keep)) != 0)
    throw IoError("cannot cut the torn last line of results log '" + path.string() +
                  "': " + std::strerror(errno));
}

ResultsLog::~ResultsLog() {
  if (file_) std::fclose(file_);
}

void ResultsLog::append(const std::vector<std::string>& lines) {
  if (lines.empty()) return;
  std::string block;
  for (const std::string& l : lines) {
    block += l;
    block += '\n';
  }
  // A full disk (ENOSPC) is named; the line it tore is cut off when the log is opened again.
  if (std::fwrite(block.data(), 1, block.size(), file_) != block.size() || std::fflush(file_) != 0)
    throw IoError("cannot write results log '" + path_.string() + "': " + std::strerror(errno));
  if (::fsync(::fileno(file_)) != 0 && errno != EINVAL)
    throw IoError("cannot write results log '" + path_.string() + "': " + std::strerror(errno));
}

}  // namespace gaitsweep::engine
