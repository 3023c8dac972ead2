#pragma once
// Exclusive ownership of an output folder: a search or a merge holds DIR/.gaitsweep.lock (flock) while it
// writes. The kernel releases it when the process ends, however it ends, so a kill -9 leaves no stale lock.

#include <filesystem>

namespace gaitsweep::engine {

class FolderLock {
 public:
  /// Takes the lock or throws ConfigError naming the folder and the process that holds it.
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace gaitsweep::engine
