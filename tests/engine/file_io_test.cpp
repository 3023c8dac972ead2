// Checked files: the location checks (exit 2 material), checked writes (exit 1 material) and the
// temporary-file-and-rename that leaves no half-written output.

#include "engine/file_io.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/config_error.hpp"
#include "test_support.hpp"

namespace {
namespace fs = std::filesystem;
using gaitsweep::engine::ConfigError;
using gaitsweep::engine::IoError;
using gaitsweep::engine::OutputFile;
using gaitsweep::testing::slurp;

fs::path dir() {
  const fs::path d = gaitsweep::testing::scratch_dir("file_io");
  return d;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

bool has_temp_files(const fs::path& d) {
  for (const auto& e : fs::directory_iterator(d))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

TEST(FileIo, AWriteReplacesTheFileWholeAndLeavesNoTemporary) {
  const fs::path d = dir() / "replace";
  fs::create_directories(d);
  gaitsweep::engine::write_file(d / "out.txt", "first\n");
  gaitsweep::engine::write_file(d / "out.txt", "second, longer\n");
  EXPECT_EQ(slurp(d / "out.txt"), "second, longer\n");
  EXPECT_FALSE(has_temp_files(d));
}

TEST(FileIo, AnAbandonedWriteLeavesTheOldFileUntouched) {
  const fs::path d = dir() / "abandon";
  fs::create_directories(d);
  gaitsweep::engine::write_file(d / "out.csv", "old\n");
  {
    OutputFile f(d / "out.csv");
    f.stream() << "half of a new fi";
    // no commit: an exception between the first write and the commit ends here
  }
  EXPECT_EQ(slurp(d / "out.csv"), "old\n");
  EXPECT_FALSE(has_temp_files(d));
}

TEST(FileIo, AFullDeviceIsAnErrorNamingThePathAndTheCause) {
  OutputFile f("/dev/full");
  for (int i = 0; i < 100000; ++i) f.stream() << "0123456789";  // a megabyte, more than any buffer
  const std::string m = message_of([&] { f.commit(); });
  EXPECT_NE(m.find("cannot write '/dev/full': No space left on device"), std::string::npos) << m;
  EXPECT_THROW(gaitsweep::engine::write_file("/dev/full", "x"), IoError);
}

TEST(FileIo, LocationsAreCheckedWithTheOptionNamed) {
  const fs::path d = dir() / "locations";
  fs::create_directories(d / "sub");
  gaitsweep::engine::write_file(d / "file", "x");
  using gaitsweep::engine::require_input_file;
  using gaitsweep::engine::require_output_file;
  using gaitsweep::engine::require_output_folder;
  EXPECT_NO_THROW(require_input_file(d / "file", "--spec"));
  EXPECT_NE(message_of([&] { require_input_file(d / "sub", "--spec"); }).find("--spec = '"),
            std::string::npos);
  EXPECT_NE(message_of([&] { require_input_file(d / "sub", "--spec"); }).find("is a folder"),
            std::string::npos);
  EXPECT_NE(message_of([&] { require_input_file(d / "nope", "--spec"); }).find("no such file"),
            std::string::npos);
  EXPECT_THROW(require_input_file(d / "sub", "--spec"), ConfigError);

  EXPECT_NO_THROW(require_output_file(d / "new.json", "--json"));
  EXPECT_NO_THROW(require_output_file(d / "file", "--json"));
  EXPECT_NO_THROW(require_output_file("-", "--json"));
  EXPECT_NO_THROW(require_output_file("/dev/null", "--json"));
  EXPECT_THROW(require_output_file(d / "sub", "--json"), ConfigError);
  EXPECT_NE(message_of([&] { require_output_file(d / "no" / "x.json", "--json"); }).find("does not exist"),
            std::string::npos);

  EXPECT_NO_THROW(require_output_folder(d / "sub", "--out"));
  EXPECT_NO_THROW(require_output_folder(d / "new" / "deeper", "--out"));
  EXPECT_NE(message_of([&] { require_output_folder(d / "file", "--out"); }).find("is a file"),
            std::string::npos);
  EXPECT_NE(message_of([&] { require_output_folder(d / "file" / "x", "--out"); }).find("is not a folder"),
            std::string::npos);
  if (::geteuid() != 0) {  // root may write into any folder, whatever its mode
    fs::create_directories(d / "locked");
    fs::permissions(d / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_NE(message_of([&] { require_output_folder(d / "locked" / "x", "--out"); }).find("is not writable"),
              std::string::npos);
    fs::permissions(d / "locked", fs::perms::owner_all);
  }
}

TEST(FileIo, ReadFileReturnsTheBytes) {
  const fs::path d = dir() / "read";
  fs::create_directories(d);
  const std::string bytes("a\0b\nc", 5);
  gaitsweep::engine::write_file(d / "bin", bytes);
  EXPECT_EQ(gaitsweep::engine::read_file(d / "bin", "--x"), bytes);
  EXPECT_THROW((void)gaitsweep::engine::read_file(d, "--x"), ConfigError);
}

// An output option never names a results folder's own file, links followed: `run --json SEARCH/results.jsonl`
// once emptied a running search's log, `eval --trace TRAINING/checkpoint.pt` destroyed the policy. The same
// name outside a results folder is an ordinary output.
TEST(FileIo, AnOutputOptionNeverWritesAFoldersOwnFile) {
  using gaitsweep::engine::require_output_file;
  const fs::path d = dir() / "own_files";
  fs::remove_all(d);
  fs::create_directories(d / "search");
  gaitsweep::engine::write_file(d / "search" / "search.json", "{}");
  const std::string m = message_of([&] { require_output_file(d / "search" / "results.jsonl", "--json"); });
  EXPECT_NE(m.find("is results.jsonl of the results folder"), std::string::npos) << m;
  fs::create_symlink(d / "search" / "checkpoint.pt", d / "link.pt");
  EXPECT_NE(message_of([&] { require_output_file(d / "link.pt", "--trace"); }).find("is checkpoint.pt of"),
            std::string::npos);
  EXPECT_EQ(message_of([&] { require_output_file(d / "search" / "my_run.json", "--json"); }), "");
  EXPECT_EQ(message_of([&] { require_output_file(d / "results.jsonl", "--json"); }), "");  // no folder there
}

// What cannot be read whole is refused before it is opened: a FIFO (a read would block for good), a device
// (/dev/zero never ends), a file past the size cap (a 1 GiB sparse file once took 2 GB of memory), each
// naming the option and what is accepted.
TEST(FileIo, InputsAreRegularFilesOfBoundedSize) {
  using gaitsweep::engine::read_file;
  const fs::path d = dir() / "inputs";
  fs::remove_all(d);
  fs::create_directories(d);
  const fs::path fifo = d / "spec.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(
      message_of([&] { (void)read_file(fifo, "--spec"); }).find("is a FIFO; a regular file is expected"),
      std::string::npos);
  EXPECT_NE(message_of([&] {
              (void)read_file("/dev/zero", "--schedule");
            }).find("--schedule = '/dev/zero': is a device; a regular file is expected"),
            std::string::npos)
      << message_of([&] { (void)read_file("/dev/zero", "--schedule"); });
  const fs::path big = d / "big.json";
  { std::ofstream(big) << "{}"; }
  fs::resize_file(big, gaitsweep::engine::kMaxInputBytes + 1);  // sparse: no disk used
  const std::string m = message_of([&] { (void)read_file(big, "--params"); });
  EXPECT_NE(m.find("holds 67108865 bytes; accepted: at most 67108864 bytes"), std::string::npos) << m;
  EXPECT_THROW((void)read_file(big, "--params"), ConfigError);
  fs::resize_file(big, gaitsweep::engine::kMaxInputBytes);  // at the cap: read
  EXPECT_EQ(read_file(big, "--params").size(), gaitsweep::engine::kMaxInputBytes);
  // A checkpoint may be larger, up to its own cap.
  EXPECT_NO_THROW(gaitsweep::engine::require_input_file(big, "--model", gaitsweep::engine::kMaxModelBytes));
  fs::remove(big);
}

}  // namespace
