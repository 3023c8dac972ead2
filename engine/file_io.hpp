#pragma once
// Files in and out, checked. Inputs and output locations are checked before any run (bad input: ConfigError,
// exit 2). Every write and close is checked (IoError naming the path, exit 1), and a regular file is written
// through a temporary file beside it and renamed over it, so a reader never sees half a file. Devices and "-"
// (stdout) are written directly, still checked.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gaitsweep::engine {

/// A write, read or rename that failed at run time (exit 1): "cannot write 'PATH': reason".
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The largest file read whole (specs, parameter files, schedules, baselines, records): 64 MiB, a thousand
/// times the largest any command writes. A policy checkpoint may be larger (kMaxModelBytes).
inline constexpr std::uintmax_t kMaxInputBytes = 64ull << 20;
inline constexpr std::uintmax_t kMaxModelBytes = 1ull << 30;

/// `what` names the option or field in the message, e.g. "--spec". A regular file (links followed) that can
/// be read and holds at most `max_bytes`: a FIFO, a device or a socket is refused without opening it (a read
/// could block or never end).
void require_input_file(const std::filesystem::path& p, std::string_view what,
                        std::uintmax_t max_bytes = kMaxInputBytes);
/// A file that may be created or replaced: not a folder, in an existing writable folder; or "-", or a device.
void require_output_file(const std::filesystem::path& p, std::string_view what);
/// A folder that exists and is writable, or that can be created inside the nearest existing folder.
void require_output_folder(const std::filesystem::path& p, std::string_view what);

/// The whole file, after require_input_file (at most kMaxInputBytes, also if it grows while read).
std::string read_file(const std::filesystem::path& p, std::string_view what);

class CheckedFileBuffer;

class OutputFile {
 public:
  explicit OutputFile(std::filesystem::path p);
  ~OutputFile();  // not committed: the temporary file is removed, the target untouched
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream();
  /// Flush, check, close, then fsync and rename into place (commit_file); throws IoError.
  void commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path temp_;  // empty when written directly
  int fd_ = -1;
  std::unique_ptr<CheckedFileBuffer> buffer_;  // remembers the first failed write's errno
  std::unique_ptr<std::ostream> stream_;
  bool to_stdout_ = false;
  bool committed_ = false;
};

/// OutputFile in one call.
void write_file(const std::filesystem::path& p, std::string_view content);

/// Renames `from` over `to` after fsyncing it (for files written by a library, e.g. a plot); throws IoError.
void commit_file(const std::filesystem::path& from, const std::filesystem::path& to);

/// A temporary name beside p, unique to this process.
std::filesystem::path temp_path_for(const std::filesystem::path& p);

}  // namespace gaitsweep::engine
