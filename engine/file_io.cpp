#include "engine/file_io.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <streambuf>

#include <fcntl.h>
#include <unistd.h>

#include "engine/config_error.hpp"

namespace gaitsweep::engine {
namespace fs = std::filesystem;
namespace {

std::string quoted(const fs::path& p) {
  std::string q = "'";
  return q.append(p.string()).append("'");
}

// "cannot write 'PATH': why" (built by appending: GCC 12 warns falsely on some chains of operator+).
[[noreturn]] void cannot(const char* verb, const fs::path& p, std::string_view why) {
  std::string m = "cannot ";
  m.append(verb).append(" '").append(p.string()).append("': ").append(why);
  throw IoError(m);
}

std::string reason() {
  return errno != 0 ? std::string(std::strerror(errno)) : std::string("unknown error");
}

[[noreturn]] void bad(std::string_view what, const fs::path& p, const std::string& why) {
  throw ConfigError(std::string(what) + " = " + quoted(p) + ": " + why);
}

bool writable(const fs::path& p) {
  return ::access(p.c_str(), W_OK | X_OK) == 0;
}

fs::path parent_of(const fs::path& p) {
  const fs::path parent = p.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

void sync_file(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) cannot("write", p, reason());
  const int rc = ::fsync(fd);
  const std::string why = rc != 0 ? reason() : std::string();
  ::close(fd);
  if (rc != 0) cannot("write", p, why);
}

}  // namespace

/// A stream buffer over a file descriptor that remembers the first failed write's errno (std::filebuf forgets
/// it), so an error names its cause ("No space left on device").
class CheckedFileBuffer : public std::streambuf {
 public:
  explicit CheckedFileBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
  [[nodiscard]] int error() const { return error_; }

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

void require_input_file(const fs::path& p, std::string_view what, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (!fs::exists(st)) bad(what, p, "no such file");
  if (fs::is_directory(st)) bad(what, p, "is a folder; a file is expected");
  if (!fs::is_regular_file(st))
    bad(what, p,
        std::string("is ") +
            (fs::is_fifo(st)                                      ? "a FIFO"
             : fs::is_socket(st)                                  ? "a socket"
             : fs::is_block_file(st) || fs::is_character_file(st) ? "a device"
                                                                  : "not a regular file") +
            "; a regular file is expected");
  if (::access(p.c_str(), R_OK) != 0) bad(what, p, "cannot be read (" + reason() + ")");
  const std::uintmax_t size = fs::file_size(p, ec);
  if (!ec && size > max_bytes)
    bad(what, p,
        "holds " + std::to_string(size) + " bytes; accepted: at most " + std::to_string(max_bytes) +
            " bytes");
}

void require_output_file(const fs::path& p, std::string_view what) {
  if (p == "-") return;
  if (p.empty()) bad(what, p, "an empty path; a file name is expected");
  std::error_code ec;
  // Never a folder's own file (a training's checkpoint, a search's log), links followed.
  fs::path link = p;  // a dangling link's target too (weakly_canonical keeps such a link as it is)
  for (int hop = 0; hop < 40 && fs::is_symlink(link, ec); ++hop) {
    const fs::path t = fs::read_symlink(link, ec);
    link = t.is_absolute() ? t : parent_of(link) / t;
  }
  const fs::path target = fs::weakly_canonical(link, ec);
  if (!ec) {
    static constexpr const char* kOwnFiles[] = {
        ".gaitsweep.lock", "search.json",    "results.jsonl", "results.csv",  "candidates.csv",
        "summary.json",    "report.md",      "report.html",   "train.json",   "checkpoint.pt",
        "curves.csv",      "curves.png",     "envelope.json", "levels.jsonl", "envelope.md",
        "envelope.csv",    "expansion.json", "expansion.md"};
    static constexpr const char* kMarkers[] = {".gaitsweep.lock", "search.json", "train.json",
                                               "envelope.json"};
    const std::string name = target.filename().string();
    const fs::path folder = target.parent_path();
    bool own = false, marked = false;
    for (const char* f : kOwnFiles) own = own || name == f;
    for (const char* m : kMarkers) marked = marked || fs::exists(folder / m, ec);
    if (own && marked)
      bad(what, p,
          "is " + name + " of the results folder " + quoted(folder) +
              ", which that folder's command writes; choose another path");
  }
  const fs::file_status st = fs::status(p, ec);
  if (fs::is_directory(st)) bad(what, p, "is a folder; a file is expected");
  if (fs::exists(st) && !fs::is_regular_file(st)) {  // a device or a pipe, written in place
    if (::access(p.c_str(), W_OK) != 0) bad(what, p, "cannot be written (" + reason() + ")");
    return;
  }
  const fs::path parent = parent_of(p);
  if (!fs::is_directory(parent, ec)) bad(what, p, "its folder " + quoted(parent) + " does not exist");
  if (!writable(parent)) bad(what, p, "its folder " + quoted(parent) + " is not writable (" + reason() + ")");
}

void require_output_folder(const fs::path& p, std::string_view what) {
  if (p.empty()) bad(what, p, "an empty path; a folder is expected");
  std::error_code ec;
  // A link that leads nowhere, or round in a loop, is named as such rather than left to a filesystem error.
  for (fs::path part = p; !part.empty() && part != part.parent_path(); part = part.parent_path()) {
    if (fs::symlink_status(part, ec).type() != fs::file_type::symlink) continue;
    std::error_code resolve;
    (void)fs::status(part, resolve);
    if (resolve == std::errc::too_many_symbolic_link_levels)
      bad(what, p, quoted(part) + " is a loop of symbolic links; a folder is expected");
    if (!fs::exists(part, resolve))
      bad(what, p,
          quoted(part) + " is a symbolic link to nothing (" + quoted(fs::read_symlink(part, resolve)) +
              " does not exist); a folder is expected");
  }
  fs::path existing = p;
  while (!fs::exists(existing, ec)) {
    const fs::path up = parent_of(existing);
    if (up == existing) break;
    existing = up;
  }
  if (!fs::is_directory(existing, ec))
    bad(what, p, existing == p ? "is a file; a folder is expected" : quoted(existing) + " is not a folder");
  if (!writable(existing)) bad(what, p, quoted(existing) + " is not writable (" + reason() + ")");
}

std::string read_file(const fs::path& p, std::string_view what) {
  require_input_file(p, what);
  std::ifstream in(p, std::ios::binary);
  if (!in) cannot("read", p, reason());
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputBytes)  // it grew while read
      bad(what, p,
          "holds more than " + std::to_string(kMaxInputBytes) + " bytes; accepted: at most that many");
  }
  if (in.bad()) cannot("read", p, reason());
  return text;
}

fs::path temp_path_for(const fs::path& p) {
  std::string name = ".";
  name.append(p.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
  return parent_of(p) / name;
}

bool CheckedFileBuffer::write_all(const char* s, std::size_t n) {
  while (n > 0 && error_ == 0) {
    const ssize_t w = ::write(fd_, s, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      error_ = w < 0 ? errno : EIO;
      return false;
    }
    s += w;
    n -= static_cast<std::size_t>(w);
  }
  return error_ == 0;
}

bool CheckedFileBuffer::drain() {
  const bool ok = write_all(pbase(), static_cast<std::size_t>(pptr() - pbase()));
  setp(buffer_, buffer_ + sizeof buffer_);
  return ok;
}

CheckedFileBuffer::int_type CheckedFileBuffer::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  *pptr() = traits_type::to_char_type(c);
  pbump(1);
  return c;
}

std::streamsize CheckedFileBuffer::xsputn(const char* s, std::streamsize n) {
  if (n < epptr() - pptr()) {
    std::memcpy(pptr(), s, static_cast<std::size_t>(n));
    pbump(static_cast<int>(n));
    return n;
  }
  if (!drain() || !write_all(s, static_cast<std::size_t>(n))) return 0;
  return n;
}

int CheckedFileBuffer::sync() {
  return drain() ? 0 : -1;
}

OutputFile::OutputFile(fs::path p) : path_(std::move(p)) {
  if (path_ == "-") {
    to_stdout_ = true;
    return;
  }
  std::error_code ec;
  const fs::file_status st = fs::status(path_, ec);
  const bool in_place = fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st);
  if (!in_place) temp_ = temp_path_for(path_);
  const fs::path& target = in_place ? path_ : temp_;
  fd_ = ::open(target.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) cannot("write", path_, reason());
  buffer_ = std::make_unique<CheckedFileBuffer>(fd_);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (committed_ || temp_.empty()) return;
  std::error_code ec;
  fs::remove(temp_, ec);
}

std::ostream& OutputFile::stream() {
  return to_stdout_ ? std::cout : *stream_;
}

void OutputFile::commit() {
  if (to_stdout_) {
    errno = 0;
    std::cout.flush();
    if (!std::cout) throw IoError("cannot write to stdout: " + reason());
    committed_ = true;
    return;
  }
  stream_->flush();
  const int error = buffer_->error() != 0 ? buffer_->error() : (*stream_ ? 0 : EIO);
  const int closed = ::close(fd_);
  const int close_error = closed != 0 ? errno : 0;
  fd_ = -1;
  if (error != 0 || close_error != 0) cannot("write", path_, std::strerror(error != 0 ? error : close_error));
  if (!temp_.empty()) commit_file(temp_, path_);  // fsync, rename; a device has nothing to rename
  committed_ = true;
}

void write_file(const fs::path& p, std::string_view content) {
  OutputFile out(p);
  out.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  out.commit();
}

void commit_file(const fs::path& from, const fs::path& to) {
  sync_file(from);
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(from, ec);
    cannot("write", to, why);
  }
}

}  // namespace gaitsweep::engine
