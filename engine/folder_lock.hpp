#pragma once
// Exclusive ownership of an output folder: a search, a training or a merge holds DIR/.gaitsweep.lock (flock)
// while it writes. The kernel releases it when the process ends, however it ends, so a kill -9 leaves no
// stale lock. A folder's own files are never opened through a symbolic link: anyone who can write into a
// shared results folder could otherwise make its owner's search overwrite or truncate the link's target.

#include <filesystem>
#include <initializer_list>
#include <string_view>

namespace gaitsweep::engine {

/// Throws ConfigError naming the first of `names` in `dir` that is not a folder's own file: a symbolic link
/// (dangling or not), or anything but a regular file (a FIFO, whose open would block for good; a device,
/// which would swallow the output; a socket; a folder). Absent names are fine.
void refuse_foreign_files(const std::filesystem::path& dir, std::initializer_list<std::string_view> names);

/// What a folder holds, by the files that mark it: a search (search.json, results.jsonl), a training
/// (train.json, checkpoint.pt), an envelope (envelope.json, levels.jsonl) or an atlas (atlas-spec.json,
/// cells.jsonl).
enum class FolderKind { search, training, envelope, atlas };
/// Throws ConfigError when `dir` holds another kind of folder, naming the file that says so; `command`
/// names who refuses ("search", "train", "merge", "envelope", "atlas").
void refuse_other_kind(const std::filesystem::path& dir, FolderKind mine, std::string_view command);

class FolderLock {
 public:
  /// Takes the lock or throws ConfigError naming the folder and the process that holds it, or the lock file
  /// when it is a symbolic link or no regular file. The lock file is never truncated before it is held.
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace gaitsweep::engine
