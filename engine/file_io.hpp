#pragma once
// Files in and out, checked. Inputs and output locations are checked before any run (bad input: ConfigError,
// exit 2). Every write and close is checked (IoError naming the path, exit 1), and a regular file is written
// through a temporary file beside it and renamed over it, so a reader never sees half a file. Devices and "-"
// (stdout) are written directly, still checked.

#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <string_view>

namespace gaitsweep::engine {

/// A write, read or rename that failed at run time (exit 1): "cannot write 'PATH': reason".
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// `what` names the option or field in the message, e.g. "--spec".
void require_input_file(const std::filesystem::path& p, std::string_view what);
/// A file that may be created or replaced: not a folder, in an existing writable folder; or "-", or a device.
void require_output_file(const std::filesystem::path& p, std::string_view what);
/// A folder that exists and is writable, or that can be created inside the nearest existing folder.
void require_output_folder(const std::filesystem::path& p, std::string_view what);

/// The whole file, after require_input_file.
std::string read_file(const std::filesystem::path& p, std::string_view what);

/// A stream buffer over a file descriptor that remembers the first failed write's errno (std::filebuf forgets
/// it), so an error names its cause ("No space left on device").
class CheckedFileBuffer : public std::streambuf {
 public:
  explicit CheckedFileBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
  int error() const { return error_; }
  int fd() const { return fd_; }

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;

 private:
  bool drain();
  bool write_all(const char* s, std::size_t n);
  int fd_;
  int error_ = 0;
  char buffer_[1 << 16];
};

class OutputFile {
 public:
  explicit OutputFile(std::filesystem::path p);
  ~OutputFile();  // not committed: the temporary file is removed, the target untouched
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream();
  /// Flush, check, fsync, close and rename into place; throws IoError.
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path temp_;  // empty when written directly
  int fd_ = -1;
  std::unique_ptr<CheckedFileBuffer> buffer_;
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
