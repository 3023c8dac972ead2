#include "engine/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "engine/config_error.hpp"

namespace gaitsweep::engine {

namespace {

ConfigError a_link(const std::filesystem::path& path) {
  return ConfigError(path.string() +
                     " is a symbolic link; gaitsweep never reads or writes a folder's own files through one "
                     "(it would change the link's target): remove it, or choose another --out");
}

}  // namespace

void refuse_foreign_files(const std::filesystem::path& dir, std::initializer_list<std::string_view> names) {
  for (std::string_view n : names) {
    std::error_code ec;
    const std::filesystem::path path = dir / n;
    const std::filesystem::file_type type = std::filesystem::symlink_status(path, ec).type();
    if (type == std::filesystem::file_type::symlink) throw a_link(path);
    if (type != std::filesystem::file_type::not_found && type != std::filesystem::file_type::none &&
        type != std::filesystem::file_type::regular)
      throw ConfigError(path.string() + " is " +
                        (type == std::filesystem::file_type::fifo        ? "a FIFO"
                         : type == std::filesystem::file_type::directory ? "a folder"
                         : type == std::filesystem::file_type::socket    ? "a socket"
                                                                         : "a device") +
                        "; a folder's own files are regular files: remove it, or choose another --out");
  }
}

void refuse_other_kind(const std::filesystem::path& dir, FolderKind mine, std::string_view command) {
  struct Kind {
    FolderKind kind;
    const char* name;
    const char* markers[2];
  };
  static constexpr Kind kKinds[] = {{FolderKind::search, "search", {"search.json", "results.jsonl"}},
                                    {FolderKind::training, "training", {"train.json", "checkpoint.pt"}},
                                    {FolderKind::envelope, "envelope", {"envelope.json", "levels.jsonl"}},
                                    {FolderKind::atlas, "atlas", {"atlas-spec.json", "cells.jsonl"}}};
  for (const Kind& k : kKinds) {
    if (k.kind == mine) continue;
    for (const char* marker : k.markers) {
      std::error_code ec;
      if (std::filesystem::exists(std::filesystem::symlink_status(dir / marker, ec)))
        throw ConfigError(std::string(command) + ": " + dir.string() + " holds " +
                          (k.kind == FolderKind::envelope || k.kind == FolderKind::atlas ? "an " : "a ") +
                          k.name + " (" + (dir / marker).string() + "); choose another --out");
    }
  }
}

FolderLock::FolderLock(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / ".gaitsweep.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0 && errno == ELOOP) throw a_link(path);
  if (fd_ < 0)
    throw ConfigError(dir.string() + ": cannot create the folder lock " + path.string() + ": " +
                      std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw ConfigError(path.string() + " is not a regular file; remove it, or choose another --out");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char holder[32] = {0};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    throw ConfigError(dir.string() + " is in use by another gaitsweep (pid " +
                      (n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : std::string("unknown")) +
                      "); wait for it to finish or choose another --out");
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, pid.data(), pid.size(), 0);
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

}  // namespace gaitsweep::engine
