// A results folder cannot be turned against its owner: a lock or a log that is a symbolic link is refused by
// name, and the link's target is left exactly as it was (issue: a search truncated a linked lock's target and
// appended its runs to a linked log's target, cutting that file's last line as "torn").

#include "engine/folder_lock.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "engine/config_error.hpp"
#include "engine/records/results_log.hpp"
#include "test_support.hpp"

namespace gaitsweep::engine {
namespace {
namespace fs = std::filesystem;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

TEST(FolderLock, ALinkedLockIsRefusedAndItsTargetKept) {
  const fs::path d = testing::scratch_dir("lock_link");
  const fs::path victim = d / "victim.txt";
  write(victim, "the owner's data\nlast line without newline");
  fs::create_directories(d / "out");
  fs::create_symlink(victim, d / "out" / ".gaitsweep.lock");
  EXPECT_NE(message_of([&] { FolderLock lock(d / "out"); }).find(".gaitsweep.lock is a symbolic link"),
            std::string::npos);
  EXPECT_EQ(testing::slurp(victim), "the owner's data\nlast line without newline");
}

TEST(FolderLock, ADanglingLinkCreatesNothing) {
  const fs::path d = testing::scratch_dir("lock_dangling");
  fs::create_directories(d / "out");
  fs::create_symlink(d / "elsewhere.txt", d / "out" / ".gaitsweep.lock");
  EXPECT_NE(message_of([&] { FolderLock lock(d / "out"); }).find("is a symbolic link"), std::string::npos);
  EXPECT_FALSE(fs::exists(d / "elsewhere.txt"));
  EXPECT_NE(message_of([&] {
              refuse_foreign_files(d / "out", {"search.json", ".gaitsweep.lock"});
            }).find(".gaitsweep.lock"),
            std::string::npos);
}

// A FIFO planted as a folder's file once hung a search for good (its open blocks until a reader comes), and a
// device swallowed the output: anything but a regular file among a folder's names is refused, named.
TEST(FolderLock, AFifoADeviceOrAFolderAmongAFoldersFilesIsRefused) {
  const fs::path d = testing::scratch_dir("lock_fifo");
  fs::remove_all(d / "out");
  fs::create_directories(d / "out");
  ASSERT_EQ(::mkfifo((d / "out" / "results.jsonl").c_str(), 0600), 0);
  EXPECT_NE(message_of([&] {
              refuse_foreign_files(d / "out", {"search.json", "results.jsonl"});
            }).find("results.jsonl is a FIFO; a folder's own files are regular files"),
            std::string::npos);
  fs::remove(d / "out" / "results.jsonl");
  fs::create_directories(d / "out" / "summary.json");
  EXPECT_NE(
      message_of([&] { refuse_foreign_files(d / "out", {"summary.json"}); }).find("summary.json is a folder"),
      std::string::npos);
  fs::remove(d / "out" / "summary.json");
  write(d / "out" / "search.json", "{}");
  EXPECT_EQ(message_of([&] {
              refuse_foreign_files(d / "out", {"search.json", "results.jsonl"});
            }),
            "(no ConfigError)");
}

// Each kind of folder names its kind, and every command refuses the others': an envelope folder was taken as
// a search's or a training's --out, and the envelope then refused its own folder.
TEST(FolderLock, EveryKindOfFolderRefusesTheOthers) {
  const fs::path d = testing::scratch_dir("lock_kinds");
  fs::remove_all(d / "envelope");
  fs::create_directories(d / "envelope");
  write(d / "envelope" / "levels.jsonl", "");
  EXPECT_NE(message_of([&] {
              refuse_other_kind(d / "envelope", FolderKind::search, "search");
            }).find("search: " + (d / "envelope").string() + " holds an envelope ("),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              refuse_other_kind(d / "envelope", FolderKind::training, "train");
            }).find("holds an envelope"),
            std::string::npos);
  EXPECT_EQ(message_of([&] { refuse_other_kind(d / "envelope", FolderKind::envelope, "envelope"); }),
            "(no ConfigError)");
  write(d / "envelope" / "train.json", "{}");
  EXPECT_NE(message_of([&] {
              refuse_other_kind(d / "envelope", FolderKind::envelope, "envelope");
            }).find("envelope: " + (d / "envelope").string() + " holds a training ("),
            std::string::npos);
}

TEST(FolderLock, AHeldLockKeepsItsHoldersPid) {
  const fs::path d = testing::scratch_dir("lock_held");
  FolderLock first(d);
  const std::string pid = testing::slurp(d / ".gaitsweep.lock");
  EXPECT_EQ(pid, std::to_string(::getpid()));
  EXPECT_NE(message_of([&] { FolderLock second(d); }).find("(pid " + pid + ")"), std::string::npos);
  EXPECT_EQ(testing::slurp(d / ".gaitsweep.lock"), pid);  // the refused second taker truncated nothing
}

TEST(ResultsLog, ALinkedLogIsRefusedAndItsTargetKept) {
  const fs::path d = testing::scratch_dir("log_link");
  const fs::path victim = d / "victim.jsonl";
  write(victim, "{\"a\": 1}\n{\"b\": 2}");  // a last line without newline looks torn
  fs::create_symlink(victim, d / "results.jsonl");
  EXPECT_NE(message_of([&] { ResultsLog log(d / "results.jsonl"); }).find("results.jsonl is a symbolic link"),
            std::string::npos);
  EXPECT_EQ(testing::slurp(victim), "{\"a\": 1}\n{\"b\": 2}");
}

}  // namespace
}  // namespace gaitsweep::engine
