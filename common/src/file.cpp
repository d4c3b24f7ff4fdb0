#include "common/file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <random>
#include <system_error>
#include <utility>

namespace common {

namespace {

// The system's reason for errno, as a message part: "no space left on device".
std::string reason_of(int error_number) {
  std::string text = std::generic_category().message(error_number);
  if (!text.empty() && text[0] >= 'A' && text[0] <= 'Z') text[0] = static_cast<char>(text[0] - 'A' + 'a');
  return text;
}

// What a file that is not a regular file is, for messages: "a FIFO".
std::string file_type_name(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

// Closes a descriptor on scope exit.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string limit_text(std::uint64_t max_bytes) {
  std::string text = "the limit of " + std::to_string(max_bytes) + " bytes";
  if (max_bytes >= kMiB && max_bytes % kMiB == 0) text += " (" + std::to_string(max_bytes / kMiB) + " MiB)";
  return text;
}

// A fresh "NAME.XXXXXXXX.partial" for the target's file name (the name shortened to stay within NAME_MAX).
std::string temporary_name(const std::string& name) {
  thread_local std::mt19937_64 generator(std::random_device{}() ^
                                         (static_cast<std::uint64_t>(::getpid()) << 32));
  char suffix[24];
  std::snprintf(suffix, sizeof suffix, ".%08llx.partial",
                static_cast<unsigned long long>(generator() & 0xffffffffULL));
  return name.substr(0, 200) + suffix;
}

// Opens a regular file for reading; its size in size_bytes. O_NONBLOCK: opening a FIFO returns at once
// (the type check refuses it) instead of waiting for a writer; a regular file ignores the flag.
void open_regular(const std::filesystem::path& path, Descriptor& file, std::uint64_t& size_bytes) {
  file.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (file.fd < 0) {
    const int error = errno;
    const auto kind =
        error == ENOENT || error == ENOTDIR ? FileError::Kind::kNotFound : FileError::Kind::kCannotOpen;
    throw FileError(kind, path, "cannot open: " + reason_of(error));
  }
  struct stat info {};
  if (::fstat(file.fd, &info) != 0)
    throw FileError(FileError::Kind::kIo, path, "cannot stat: " + reason_of(errno));
  if (!S_ISREG(info.st_mode)) {
    throw FileError(FileError::Kind::kNotRegularFile, path,
                    "not a regular file (" + file_type_name(info.st_mode) + "): only regular files are read");
  }
  size_bytes = static_cast<std::uint64_t>(info.st_size);
}

// Reads up to sizeof buffer bytes; 0 at the end. Throws FileError on a read error.
std::size_t read_some(const std::filesystem::path& path, const Descriptor& file, char* buffer,
                      std::size_t size) {
  for (;;) {
    const ssize_t count = ::read(file.fd, buffer, size);
    if (count >= 0) return static_cast<std::size_t>(count);
    if (errno != EINTR) throw FileError(FileError::Kind::kIo, path, "read failed: " + reason_of(errno));
  }
}

}  // namespace

FileError::FileError(Kind kind, const std::filesystem::path& path, const std::string& reason)
    : std::runtime_error(path.string() + ": " + reason), kind_(kind), path_(path), reason_(reason) {}

std::string read_file(const std::filesystem::path& path, std::uint64_t max_bytes) {
  Descriptor file;
  std::uint64_t size = 0;
  open_regular(path, file, size);
  if (size > max_bytes) {
    throw FileError(FileError::Kind::kTooLarge, path,
                    std::to_string(size) + " bytes, over " + limit_text(max_bytes));
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  char buffer[65536];
  while (const std::size_t count = read_some(path, file, buffer, sizeof buffer)) {
    text.append(buffer, count);
    // A file that grows while it is read is held to the same limit.
    if (text.size() > max_bytes)
      throw FileError(FileError::Kind::kTooLarge, path, "over " + limit_text(max_bytes));
  }
  return text;
}

AtomicFile::AtomicFile(std::filesystem::path target, WriteFunction write_function)
    : target_(std::move(target)), write_(write_function != nullptr ? write_function : &::write) {
  const std::string name = target_.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw FileError(FileError::Kind::kCannotOpen, target_, "not a file name");
  std::filesystem::path folder = target_.parent_path();
  if (folder.empty()) folder = ".";

  // The folder: this user's or root's, else its owner could swap the file before the rename.
  Descriptor directory{::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
  if (directory.fd < 0) {
    const int error = errno;
    throw FileError(error == ENOENT ? FileError::Kind::kNotFound : FileError::Kind::kCannotOpen, target_,
                    "cannot open the folder " + folder.string() + ": " + reason_of(error));
  }
  struct stat info {};
  if (::fstat(directory.fd, &info) != 0)
    throw FileError(FileError::Kind::kIo, target_, "cannot stat the folder: " + reason_of(errno));
  const uid_t user = ::geteuid();
  if (info.st_uid != user && info.st_uid != 0) {
    throw FileError(FileError::Kind::kUnsafeFolder, target_,
                    "the folder " + folder.string() + " belongs to user " + std::to_string(info.st_uid) +
                        ", not to this user (" + std::to_string(user) +
                        ") or root: refusing to write there (its owner could replace the file)");
  }

  // The target: absent, or a regular file (after links), never a device or FIFO turned into a file.
  if (::fstatat(directory.fd, name.c_str(), &info, 0) == 0 && !S_ISREG(info.st_mode)) {
    throw FileError(
        FileError::Kind::kNotRegularFile, target_,
        "exists and is not a regular file (" + file_type_name(info.st_mode) + "): refusing to replace it");
  }

  // The temporary file: a new name, created exclusively, never through a link.
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    const std::string temporary = temporary_name(name);
    fd_ =
        ::openat(directory.fd, temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ >= 0) {
      temporary_ = target_.parent_path() / temporary;
    } else if (errno != EEXIST) {
      const int error = errno;
      throw FileError(FileError::Kind::kCannotOpen, target_,
                      "cannot create a temporary file in " + folder.string() + ": " + reason_of(error));
    }
  }
  if (fd_ < 0)
    throw FileError(FileError::Kind::kCannotOpen, target_,
                    "cannot create a temporary file: every name was taken");
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
}

void AtomicFile::fail(FileError::Kind kind, const std::string& reason) {
  discard();
  throw FileError(kind, target_, reason + " (nothing written: the partial file was removed)");
}

void AtomicFile::write(std::string_view bytes) {
  if (fd_ < 0) throw FileError(FileError::Kind::kIo, target_, "write after the file was closed");
  while (!bytes.empty()) {
    const ssize_t count = write_(fd_, bytes.data(), bytes.size());
    if (count < 0) {
      if (errno == EINTR) continue;
      fail(FileError::Kind::kIo, "cannot write: " + reason_of(errno));
    }
    if (count == 0) fail(FileError::Kind::kIo, "cannot write: no byte written");
    bytes.remove_prefix(static_cast<std::size_t>(count));
  }
}

void AtomicFile::commit() {
  if (fd_ < 0) throw FileError(FileError::Kind::kIo, target_, "commit after the file was closed");
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0) fail(FileError::Kind::kIo, "cannot write: " + reason_of(errno));
  // Checked again: a FIFO or device put at the target since the constructor is not replaced either.
  struct stat info {};
  if (::stat(target_.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
    fail(FileError::Kind::kNotRegularFile,
         "exists and is not a regular file (" + file_type_name(info.st_mode) + "): refusing to replace it");
  }
  if (::rename(temporary_.c_str(), target_.c_str()) != 0)
    fail(FileError::Kind::kIo, "cannot rename " + temporary_.string() + " into place: " + reason_of(errno));
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  AtomicFile file(path);
  file.write(bytes);
  file.commit();
}

void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to) {
  Descriptor source;
  std::uint64_t size = 0;
  open_regular(from, source, size);
  AtomicFile file(to);
  char buffer[65536];
  while (const std::size_t count = read_some(from, source, buffer, sizeof buffer))
    file.write(std::string_view(buffer, count));
  file.commit();
}

}  // namespace common
