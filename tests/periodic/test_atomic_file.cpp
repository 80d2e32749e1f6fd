// The output writer: symbolic links followed with the target's mode kept, FIFOs and devices
// written directly, full disks and unwritable folders reported without leaving a temporary file,
// several files written all or none, and the signal handlers' cleanup of live temporaries.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "floquet/atomic_file.hpp"
#include "floquet/errors.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using floquet::testing::TemporaryFolder;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every entry of the folder: a test passes only if no temporary file is left there.
int entry_count(const fs::path& folder) {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder))
    ++n;
  return n;
}

std::string failure_of(const fs::path& path, const std::string& content) {
  try {
    floquet::write_file_atomically(path, content);
  } catch (const floquet::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicFile, ANewFileGetsTheContentAndTheUmaskMode) {
  TemporaryFolder folder;
  const mode_t old_mask = ::umask(022);
  floquet::write_file_atomically(folder.path() / "new.txt", "hello\n");
  ::umask(old_mask);
  EXPECT_EQ(read_text(folder.path() / "new.txt"), "hello\n");
  EXPECT_EQ(fs::status(folder.path() / "new.txt").permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                fs::perms::others_read);
  EXPECT_EQ(entry_count(folder.path()), 1);
}

TEST(AtomicFile, ASymlinkStaysALinkAndItsTargetKeepsItsMode) {
  TemporaryFolder folder;
  const fs::path target = folder.path() / "target.csv", link = folder.path() / "link.csv";
  std::ofstream(target) << "old\n";
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write);  // 0600
  fs::create_symlink("target.csv", link);  // relative: resolved against the link's folder
  floquet::write_file_atomically(link, "new\n");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(read_text(target), "new\n");
  EXPECT_EQ(fs::status(target).permissions(), fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(entry_count(folder.path()), 2);
}

TEST(AtomicFile, ADanglingSymlinkCreatesItsTarget) {
  TemporaryFolder folder;
  fs::create_symlink(folder.path() / "later.txt", folder.path() / "link.txt");
  floquet::write_file_atomically(folder.path() / "link.txt", "x");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(folder.path() / "link.txt")));
  EXPECT_EQ(read_text(folder.path() / "later.txt"), "x");
}

TEST(AtomicFile, AFifoIsWrittenDirectlyAndStaysAFifo) {
  TemporaryFolder folder;
  const fs::path fifo = folder.path() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_text(fifo); });
  floquet::write_file_atomically(fifo, "through the pipe\n");
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  EXPECT_TRUE(fs::is_fifo(fs::status(fifo)));
  EXPECT_EQ(entry_count(folder.path()), 1);
}

TEST(AtomicFile, ADeviceIsWrittenDirectly) {
  floquet::write_file_atomically("/dev/null", "discarded");
  EXPECT_TRUE(fs::is_character_file(fs::status("/dev/null")));
}

TEST(AtomicFile, AFullDeviceReportsNoSpace) {
  const std::string why = failure_of("/dev/full", "does not fit");
  EXPECT_NE(why.find("/dev/full"), std::string::npos) << why;
  EXPECT_NE(why.find("No space left on device"), std::string::npos) << why;
}

TEST(AtomicFile, AFolderIsRefused) {
  TemporaryFolder folder;
  EXPECT_NE(failure_of(folder.path(), "x").find("is a folder"), std::string::npos);
}

TEST(AtomicFile, AnUnwritableFolderLeavesNothing) {
  // /proc refuses new files even to root, so this runs (and can fail) under any user.
  const std::string why = failure_of("/proc/floquet-test-output.csv", "x");
  EXPECT_NE(why.find("cannot create a file there"), std::string::npos) << why;
  EXPECT_FALSE(fs::exists("/proc/floquet-test-output.csv"));
}

TEST(AtomicFile, SeveralFilesAreWrittenAllOrNone) {
  TemporaryFolder folder;
  const fs::path first = folder.path() / "first.yaml";
  std::ofstream(first) << "before\n";
  EXPECT_THROW(floquet::write_files_atomically({{first, "after\n"}, {"/dev/full", "x"}}),
               floquet::InputError);
  EXPECT_EQ(read_text(first), "before\n");
  EXPECT_EQ(entry_count(folder.path()), 1);
  floquet::write_files_atomically({{first, "after\n"}, {folder.path() / "second.json", "{}"}});
  EXPECT_EQ(read_text(first), "after\n");
  EXPECT_EQ(read_text(folder.path() / "second.json"), "{}");
}

TEST(AtomicFile, TheSignalCleanupRemovesALiveTemporaryAndAnAbandonedOneLeavesNothing) {
  TemporaryFolder folder;
  const fs::path target = folder.path() / "run.csv";
  {
    floquet::StagedFile file(target);
    file.write("half a fi");
    EXPECT_EQ(entry_count(folder.path()), 1);  // the hidden temporary
    floquet::remove_staged_files_now();
    EXPECT_EQ(entry_count(folder.path()), 0);
  }
  {
    floquet::StagedFile file(target);
    file.write("abandoned");
  }
  EXPECT_EQ(entry_count(folder.path()), 0);
  EXPECT_FALSE(fs::exists(target));
}

}  // namespace
