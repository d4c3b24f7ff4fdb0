// common/file.hpp: reading only regular files under a cap; writing whole or not at all, never over a device
// or FIFO, never through a link, never in another user's folder, and on a write error a message with the
// system's reason and no temporary file left behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "common/file.hpp"
#include "test_support/files.hpp"

namespace {

namespace fs = std::filesystem;
using common::FileError;

fs::path scratch(const std::string& name) { return shipsim_test::scratch_dir("common_" + name); }

using shipsim_test::read_file;
using shipsim_test::write_file;

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

bool is_a_fifo(const fs::path& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0 && S_ISFIFO(info.st_mode);
}

// Fails the test (SIGALRM ends the process) instead of hanging when a call blocks; the old readers and
// writers opened a FIFO and waited for the other end forever.
struct Deadline {
  explicit Deadline(unsigned seconds) { ::alarm(seconds); }
  ~Deadline() { ::alarm(0); }
};

// A FileError of the kind, whose message contains the text.
template <typename Call>
::testing::AssertionResult throws_file_error(Call call, FileError::Kind kind, const std::string& text) {
  try {
    call();
  } catch (const FileError& error) {
    if (error.kind() != kind)
      return ::testing::AssertionFailure()
             << "kind " << static_cast<int>(error.kind()) << ": " << error.what();
    if (std::string(error.what()).find(text) == std::string::npos)
      return ::testing::AssertionFailure() << "no '" << text << "' in: " << error.what();
    return ::testing::AssertionSuccess() << error.what();
  }
  return ::testing::AssertionFailure() << "no FileError";
}

// ---- Reading ----

TEST(CommonRead, ReadsARegularFileWhole) {
  const auto dir = scratch("read");
  std::string bytes(200000, 'a');
  bytes[1] = '\0';
  bytes.back() = '\n';
  write_file(dir / "in.csv", bytes);
  EXPECT_EQ(common::read_file(dir / "in.csv", common::kMiB), bytes);
  write_file(dir / "empty", "");
  EXPECT_EQ(common::read_file(dir / "empty", 0), "");
}

TEST(CommonRead, MissingFileNamesItself) {
  const auto dir = scratch("missing");
  EXPECT_TRUE(throws_file_error([&] { common::read_file(dir / "none.yaml", 1024); },
                                FileError::Kind::kNotFound,
                                (dir / "none.yaml").string() + ": cannot open: no such file or directory"));
}

TEST(CommonRead, FifoIsRefusedWithoutBlocking) {
  const auto dir = scratch("read_fifo");
  ASSERT_EQ(::mkfifo((dir / "scene.yaml").c_str(), 0600), 0);
  const Deadline deadline(20);
  EXPECT_TRUE(throws_file_error([&] { common::read_file(dir / "scene.yaml", common::kMiB); },
                                FileError::Kind::kNotRegularFile,
                                (dir / "scene.yaml").string() + ": not a regular file (a FIFO)"));
}

TEST(CommonRead, DevZeroIsRefused) {
  const Deadline deadline(20);
  EXPECT_TRUE(throws_file_error([] { common::read_file("/dev/zero", common::kMiB); },
                                FileError::Kind::kNotRegularFile,
                                "/dev/zero: not a regular file (a character device)"));
}

TEST(CommonRead, DirectoryIsRefused) {
  const auto dir = scratch("read_dir");
  EXPECT_TRUE(throws_file_error([&] { common::read_file(dir, common::kMiB); },
                                FileError::Kind::kNotRegularFile, "not a regular file (a directory)"));
}

TEST(CommonRead, OverTheCapIsRefusedNamingTheLimit) {
  const auto dir = scratch("read_cap");
  write_file(dir / "big", std::string(1025, 'x'));
  EXPECT_TRUE(throws_file_error([&] { common::read_file(dir / "big", 1024); }, FileError::Kind::kTooLarge,
                                "big: 1025 bytes, over the limit of 1024 bytes"));
  EXPECT_EQ(common::read_file(dir / "big", 1025).size(), 1025u);
  // A sparse file over a MiB cap: refused from its size, without reading it.
  { std::ofstream out(dir / "sparse", std::ios::binary); }
  fs::resize_file(dir / "sparse", 3 * common::kMiB + 1);
  EXPECT_TRUE(throws_file_error([&] { common::read_file(dir / "sparse", 3 * common::kMiB); },
                                FileError::Kind::kTooLarge, "over the limit of 3145728 bytes (3 MiB)"));
}

// ---- Writing ----

TEST(CommonWrite, WritesWholeAndLeavesOnlyTheTarget) {
  const auto dir = scratch("write");
  common::write_file_atomically(dir / "out.csv", "a,b\n1,2\n");
  EXPECT_EQ(read_file(dir / "out.csv"), "a,b\n1,2\n");
  common::write_file_atomically(dir / "out.csv", "replaced\n");
  EXPECT_EQ(read_file(dir / "out.csv"), "replaced\n");
  EXPECT_EQ(names_in(dir), std::set<std::string>{"out.csv"});
  // A bare file name writes in the current folder.
  const auto cwd = fs::current_path();
  fs::current_path(dir);
  common::write_file_atomically("here.txt", "here\n");
  fs::current_path(cwd);
  EXPECT_EQ(read_file(dir / "here.txt"), "here\n");
}

TEST(CommonWrite, ModeIsTheUmasksAsBefore) {
  // As std::ofstream created them: 0666 less the umask (a temporary made 0600 must not make outputs private).
  const auto dir = scratch("mode");
  const mode_t mask = ::umask(022);
  common::write_file_atomically(dir / "out.json", "{}\n");
  ::umask(mask);
  struct stat info {};
  ASSERT_EQ(::stat((dir / "out.json").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0644u);
}

TEST(CommonWrite, TemporaryIsNewUniqueAndBesideTheTarget) {
  const auto dir = scratch("temporary");
  common::AtomicFile first(dir / "results.csv");
  common::AtomicFile second(dir / "results.csv");
  EXPECT_NE(first.temporary_path(), second.temporary_path());
  for (const auto* file : {&first, &second}) {
    const fs::path temporary = file->temporary_path();
    EXPECT_EQ(temporary.parent_path(), dir);
    const std::string name = temporary.filename().string();
    EXPECT_EQ(name.rfind("results.csv.", 0), 0u) << name;
    EXPECT_EQ(name.size(), std::string("results.csv.12345678.partial").size()) << name;
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(temporary))) << name;
  }
  first.write("first\n");
  first.commit();
  EXPECT_EQ(read_file(dir / "results.csv"), "first\n");
}

TEST(CommonWrite, LinksAtTheOldTemporaryNamesAreNotFollowed) {
  // The copies this replaced wrote OUT/NAME.partial (or .tmp) opened following links and truncating: a link
  // planted there sent the output into (and over) the link's target.
  const auto dir = scratch("links");
  write_file(dir / "victim", "keep me\n");
  for (const char* suffix : {".partial", ".tmp"})
    fs::create_symlink(dir / "victim", dir / (std::string("out.csv") + suffix));
  common::write_file_atomically(dir / "out.csv", "output\n");
  EXPECT_EQ(read_file(dir / "victim"), "keep me\n");
  EXPECT_EQ(read_file(dir / "out.csv"), "output\n");
  EXPECT_TRUE(fs::is_symlink(dir / "out.csv.partial"));
}

TEST(CommonWrite, FifoTargetIsRefusedAndKept) {
  const auto dir = scratch("write_fifo");
  ASSERT_EQ(::mkfifo((dir / "out.csv").c_str(), 0600), 0);
  const Deadline deadline(20);
  EXPECT_TRUE(throws_file_error(
      [&] { common::write_file_atomically(dir / "out.csv", "x\n"); }, FileError::Kind::kNotRegularFile,
      "out.csv: exists and is not a regular file (a FIFO): refusing to replace it"));
  EXPECT_TRUE(is_a_fifo(dir / "out.csv"));
  EXPECT_EQ(names_in(dir), std::set<std::string>{"out.csv"});
}

TEST(CommonWrite, CharacterDeviceTargetIsRefusedAndKept) {
  // `--out /dev/null` as root replaced the device with a regular file. A private device node (the null
  // device's numbers) in a scratch folder stands for it.
  if (::geteuid() != 0)
    GTEST_SKIP() << "needs root to make a device node (mknod); the FIFO test covers the rest";
  const auto dir = scratch("write_device");
  if (::mknod((dir / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
    GTEST_SKIP() << "mknod refused here (" << std::strerror(errno) << "); the FIFO test covers the rest";
  EXPECT_TRUE(throws_file_error([&] { common::write_file_atomically(dir / "null", "x\n"); },
                                FileError::Kind::kNotRegularFile, "not a regular file (a character device)"));
  struct stat info {};
  ASSERT_EQ(::lstat((dir / "null").c_str(), &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
  EXPECT_EQ(names_in(dir), std::set<std::string>{"null"});
}

TEST(CommonWrite, LinkToADeviceIsRefused) {
  const auto dir = scratch("write_link_device");
  fs::create_symlink("/dev/null", dir / "out.txt");
  EXPECT_TRUE(throws_file_error([&] { common::write_file_atomically(dir / "out.txt", "x\n"); },
                                FileError::Kind::kNotRegularFile,
                                "(a character device): refusing to replace it"));
  EXPECT_TRUE(fs::is_symlink(dir / "out.txt"));
}

TEST(CommonWrite, DirectoryTargetIsRefused) {
  const auto dir = scratch("write_dir");
  fs::create_directories(dir / "out.csv");
  EXPECT_TRUE(throws_file_error([&] { common::write_file_atomically(dir / "out.csv", "x\n"); },
                                FileError::Kind::kNotRegularFile, "(a directory)"));
}

TEST(CommonWrite, FolderOfAnotherUserIsRefused) {
  // Its owner could replace the temporary file between the last write and the rename.
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to give a folder to another user (chown)";
  const auto dir = scratch("write_owner");
  const auto theirs = dir / "theirs";
  fs::create_directories(theirs);
  ASSERT_EQ(::chown(theirs.c_str(), 12345, 12345), 0);
  EXPECT_TRUE(throws_file_error([&] { common::write_file_atomically(theirs / "summary.json", "{}\n"); },
                                FileError::Kind::kUnsafeFolder, "belongs to user 12345"));
  EXPECT_TRUE(fs::is_empty(theirs));
  // Root's folders are trusted (the system temporary folder is root's).
  common::write_file_atomically(dir / "mine.json", "{}\n");
  EXPECT_EQ(read_file(dir / "mine.json"), "{}\n");
}

TEST(CommonWrite, MissingFolderNamesIt) {
  const auto dir = scratch("write_nofolder");
  EXPECT_TRUE(throws_file_error([&] { common::write_file_atomically(dir / "no" / "out.csv", "x"); },
                                FileError::Kind::kNotFound, "cannot open the folder"));
}

// A write(2) that takes 4 KiB and then fails as a full disk does.
ssize_t disk_full_after_4k(int fd, const void* data, std::size_t size) {
  static thread_local std::size_t written = 0;
  if (written >= 4096) {
    written = 0;
    errno = ENOSPC;
    return -1;
  }
  const std::size_t count = std::min<std::size_t>(size, 4096 - written);
  written += count;
  return ::write(fd, data, count);
}

TEST(CommonWrite, FullDiskSaysSoAndLeavesNoPartialFile) {
  // Injected ENOSPC: a real one needs a full file system (a tmpfs mount, not available to the suite). The
  // old writers left a 1 MiB .partial behind and said only "cannot write".
  const auto dir = scratch("write_full");
  write_file(dir / "timeseries.csv", "old\n");
  EXPECT_TRUE(throws_file_error(
      [&] {
        common::AtomicFile file(dir / "timeseries.csv", &disk_full_after_4k);
        file.write(std::string(common::kMiB, 'x'));
        file.commit();
      },
      FileError::Kind::kIo, "timeseries.csv: cannot write: no space left on device"));
  EXPECT_EQ(names_in(dir), std::set<std::string>{"timeseries.csv"});
  EXPECT_EQ(read_file(dir / "timeseries.csv"), "old\n");
}

TEST(CommonWrite, RealFullDiskSaysSoAndLeavesNoPartialFile) {
  const auto dir = scratch("write_tmpfs");
  const shipsim_test::FullDisk disk(dir);
  if (!disk.mounted())
    GTEST_SKIP() << "cannot mount a 64 KiB tmpfs here (needs root); the injected ENOSPC test covers it";
  write_file(dir / "timeseries.csv", "old\n");
  EXPECT_TRUE(throws_file_error(
      [&] { common::write_file_atomically(dir / "timeseries.csv", std::string(common::kMiB, 'x')); },
      FileError::Kind::kIo, "timeseries.csv: cannot write: no space left on device"));
  EXPECT_EQ(names_in(dir), std::set<std::string>{"timeseries.csv"});
  EXPECT_EQ(read_file(dir / "timeseries.csv"), "old\n");
}

TEST(CommonWrite, RealWriteErrorLeavesNoPartialFile) {
  // A real error from the kernel: a file size limit (RLIMIT_FSIZE, EFBIG) in a child process, so that the
  // limit does not reach this test process's own output.
  const auto dir = scratch("write_efbig");
  write_file(dir / "out.csv", "old\n");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
    const rlimit limit{64 * 1024, 64 * 1024};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(10);
    try {
      common::write_file_atomically(dir / "out.csv", std::string(common::kMiB, 'x'));
    } catch (const FileError& error) {
      const std::string text = error.what();
      ::_exit(error.kind() == FileError::Kind::kIo &&
                      text.find("cannot write: file too large") != std::string::npos &&
                      text.find("the partial file was removed") != std::string::npos
                  ? 0
                  : 11);
    }
    ::_exit(12);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: setrlimit failed, 11: wrong error, 12: no error";
  EXPECT_EQ(names_in(dir), std::set<std::string>{"out.csv"});
  EXPECT_EQ(read_file(dir / "out.csv"), "old\n");
}

TEST(CommonWrite, AnUncommittedFileLeavesNothing) {
  const auto dir = scratch("write_abandon");
  {
    common::AtomicFile file(dir / "frame.png");
    file.write("half");
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
