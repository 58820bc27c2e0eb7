// SPDX-License-Identifier: Apache-2.0
// Outputs are whole or absent (common/util/output_file.h): a temporary beside the target, renamed
// when closed; on an error or a signal, nothing is left behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>

#include "common/util/output_file.h"
#include "tests/common/expect_error.h"
#include "tests/common/small_filesystem.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::expect_input_error;
using testing::read_file;
using testing::SmallFilesystem;
using testing::TempFolder;
using Names = std::vector<std::string>;

TEST(OutputFile, CommitLeavesTheWholeFileAndNoTemporary) {
  TempFolder dir;
  write_file(dir.path("made/a.json"), "{}\n");  // its folder is made too
  EXPECT_EQ(read_file(dir.path("made/a.json")), "{}\n");
  write_file(dir.path("made/a.json"), "[1, 2]\n");  // replaces the old file
  EXPECT_EQ(read_file(dir.path("made/a.json")), "[1, 2]\n");
  EXPECT_EQ(dir.files(), Names{"made/a.json"});
}

TEST(OutputFile, TheTemporaryIsBesideTheTargetAndGoneWithoutCommit) {
  TempFolder dir;
  write_file(dir.path("a.txt"), "old");
  {
    OutputFile file(dir.path("a.txt"));
    file.write("new, but never committed");
    const std::filesystem::path temporary(file.temporary());
    EXPECT_EQ(temporary.parent_path(), std::filesystem::path(dir.path("a.txt")).parent_path());
    EXPECT_TRUE(temporary.filename().string().starts_with(".a.txt.tmp-")) << temporary;
    EXPECT_TRUE(std::filesystem::exists(temporary));
    EXPECT_EQ(read_file(dir.path("a.txt")), "old");  // the target is untouched until the rename
  }
  EXPECT_EQ(read_file(dir.path("a.txt")), "old");
  EXPECT_EQ(dir.files(), Names{"a.txt"});
}

// A process id that no process has now: a child that has already ended.
pid_t ended_process() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

TEST(OutputFile, TemporariesOfEndedProcessesAreRemovedByTheNextWrite) {
  TempFolder dir;
  namespace fs = std::filesystem;
  const std::string dead = std::to_string(ended_process());
  const std::string mine = std::to_string(::getpid());
  const auto make = [&](const std::string& name, bool old) {
    write_file(dir.path(name + ".keep"), "x");  // written whole, then renamed to the name
    fs::rename(dir.path(name + ".keep"), dir.path(name));
    if (old)
      fs::last_write_time(dir.path(name),
                          fs::file_time_type::clock::now() - std::chrono::minutes(5));
  };
  make(".a.txt.tmp-" + dead + "-0", true);   // a SIGKILLed writer's: removed
  make(".a.txt.tmp-" + dead + "-1", false);  // just written: maybe another machine's, kept
  make(".a.txt.tmp-" + mine + "-9", true);   // this process's own: kept, and skipped

  make(".a.txt.tmp-1-0", true);             // pid 1 runs: kept
  make(".b.txt.tmp-" + dead + "-0", true);  // another target's: kept
  write_file(dir.path("a.txt"), "new");
  Names kept{".a.txt.tmp-" + dead + "-1", ".a.txt.tmp-1-0", ".a.txt.tmp-" + mine + "-9",
             ".b.txt.tmp-" + dead + "-0", "a.txt"};
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(dir.files(), kept);
}

TEST(OutputFile, ASymbolicLinkIsWrittenThrough) {
  TempFolder dir;
  namespace fs = std::filesystem;
  fs::create_directories(dir.path("real"));
  write_file(dir.path("real/a.txt"), "old");
  fs::create_symlink("real/a.txt", dir.path("link.txt"));
  write_file(dir.path("link.txt"), "new");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir.path("link.txt"))));
  EXPECT_EQ(read_file(dir.path("real/a.txt")), "new");
  // A link to a file not made yet makes that file.
  fs::create_symlink("real/b.txt", dir.path("dangling.txt"));
  write_file(dir.path("dangling.txt"), "made");
  EXPECT_EQ(read_file(dir.path("real/b.txt")), "made");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir.path("dangling.txt"))));
}

TEST(OutputFile, AFullFilesystemFailsNamingTheTargetAndLeavesNothing) {
  SmallFilesystem small;
  if (!small.mounted()) GTEST_SKIP() << small.reason();
  expect_input_error([&] { write_file(small.path("big.json"), std::string(256 * 1024, 'x')); },
                     {small.path("big.json"), std::strerror(ENOSPC)});
  EXPECT_EQ(small.folder().files(), Names{});
}

TEST(OutputPath, RefusesWhatCannotBecomeAFile) {
  TempFolder dir;
  const std::string file = dir.write("file.txt", "x");
  std::filesystem::create_directories(dir.path("folder"));
  expect_input_error([&] { check_output_path(dir.path("folder")); }, {"folder", "is a folder"});
  expect_input_error([&] { check_output_path(dir.path("folder/")); }, {"names a folder"});
  // a device: renaming onto it would replace it
  expect_input_error([&] { check_output_path("/dev/full"); },
                     {"/dev/full", "is not a regular file"});
  // a folder that is a file (this fails as root too, unlike a folder without write permission)
  expect_input_error([&] { check_output_path(file + "/sub/x.png"); },
                     {"file.txt/sub/x.png", "file.txt is not a folder"});
  expect_input_error([&] { check_output_path(""); }, {"empty"});
  const std::vector<std::string> twice = {dir.path("x.png"), dir.path("folder/../x.png")};
  expect_input_error([&] { check_output_paths(twice); }, {"x.png", "named for two outputs"});
  // Folders that do not exist yet are fine when they can be made; checking makes nothing.
  EXPECT_NO_THROW(check_output_path(dir.path("new/deeper/x.png")));
  EXPECT_NO_THROW(check_output_path(file));  // an existing file is replaced
  EXPECT_FALSE(std::filesystem::exists(dir.path("new")));
}

TEST(OutputBatch, AFailureBeforeTheCommitLeavesNoneOfTheOutputs) {
  TempFolder dir;
  const std::string file = dir.write("file.txt", "x");
  expect_input_error(
      [&] {
        OutputBatch outputs;
        outputs.add(dir.path("a.png")).write("a");
        outputs.add(dir.path("b.json")).write("b");
        outputs.add(file + "/c.json");  // its folder is a file
      },
      {"c.json"});
  EXPECT_EQ(dir.files(), Names{"file.txt"});

  OutputBatch outputs;
  outputs.add(dir.path("a.png")).write("a");
  outputs.add(dir.path("b.json")).write("b");
  EXPECT_EQ(dir.files().size(), 3u);  // two temporaries beside file.txt, no target yet
  EXPECT_FALSE(std::filesystem::exists(dir.path("a.png")));
  outputs.commit();
  EXPECT_EQ(dir.files(), (Names{"a.png", "b.json", "file.txt"}));
  EXPECT_EQ(read_file(dir.path("b.json")), "b");
}

TEST(OutputBatch, AFullFilesystemOnTheLastOutputLeavesNoneOfThem) {
  SmallFilesystem small;
  if (!small.mounted()) GTEST_SKIP() << small.reason();
  expect_input_error(
      [&] {
        OutputBatch outputs;
        outputs.add(small.path("small.png")).write("fits");
        outputs.add(small.path("big.json")).write(std::string(256 * 1024, 'x'));
        outputs.commit();
      },
      {"big.json", std::strerror(ENOSPC)});
  EXPECT_EQ(small.folder().files(), Names{});
}

TEST(OutputFile, ASignalRemovesThePendingTemporariesAndStillEndsTheProcess) {
  for (int signal : {SIGINT, SIGTERM}) {
    TempFolder dir;
    EXPECT_EXIT(
        {
          OutputBatch outputs;
          outputs.add(dir.path("a.png")).write("partial");
          outputs.add(dir.path("sub/b.json")).write("partial");
          std::raise(signal);
        },
        ::testing::KilledBySignal(signal), "");
    EXPECT_EQ(dir.files(), Names{}) << strsignal(signal);
  }
}

}  // namespace
}  // namespace rvr
