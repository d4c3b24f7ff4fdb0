#pragma once
// Whole files in and out, for every input and output of the project.
//
// Reading (read_file): regular files only, up to a size cap the caller states, so that a FIFO cannot block
// a reader and /dev/zero cannot grow memory without bound.
//
// Writing (AtomicFile, write_file_atomically): an output is whole or absent. The bytes go to a temporary
// file created exclusively beside the target (O_CREAT | O_EXCL | O_NOFOLLOW: never through a link, never
// over an existing file; a unique name "NAME.XXXXXXXX.partial"), which is renamed over the target once every
// byte is written. Refused before anything is written:
//   - a target that exists and is not a regular file (a character device such as /dev/null, a FIFO, a
//     directory, or a link to one): it is never replaced by a regular file;
//   - a folder owned by a user other than this process's effective user or root, who could swap the
//     temporary file between the last write and the rename.
// On any error the temporary file is removed and the message names the file and the system's reason
// (ENOSPC: "no space left on device").

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace common {

inline constexpr std::uint64_t kMiB = 1024 * 1024;

// An input or output that failed; what() is "PATH: REASON".
class FileError : public std::runtime_error {
 public:
  enum class Kind {
    kNotFound,        // the file (or its folder) does not exist
    kCannotOpen,      // it exists and open failed (permissions, ...)
    kNotRegularFile,  // a FIFO, device, socket or directory where a regular file is needed
    kTooLarge,        // larger than the caller's cap
    kUnsafeFolder,    // an output folder owned by another user
    kIo,              // a read, write, close or rename failed
  };
  FileError(Kind kind, const std::filesystem::path& path, const std::string& reason);
  Kind kind() const { return kind_; }
  const std::filesystem::path& path() const { return path_; }
  // what() without the leading "PATH: ", for messages that name the file elsewhere.
  const std::string& reason() const { return reason_; }

 private:
  Kind kind_;
  std::filesystem::path path_;
  std::string reason_;
};

// The whole content of the regular file at path. Throws FileError naming the path when it cannot be
// opened, is not a regular file (refused without blocking on a FIFO), is longer than max_bytes
// ("N bytes, over the limit of M bytes (K MiB)") or a read fails.
std::string read_file(const std::filesystem::path& path, std::uint64_t max_bytes);

// write(2)'s signature: AtomicFile writes through it, so that a test can inject a failing write.
using WriteFunction = ssize_t (*)(int fd, const void* data, std::size_t size);

// One output written whole or not at all (see the header comment). Not copyable; the destructor removes
// the temporary file unless commit() succeeded.
class AtomicFile {
 public:
  // Checks the folder and the target and creates the temporary file. Throws FileError naming the target.
  explicit AtomicFile(std::filesystem::path target, WriteFunction write_function = nullptr);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Appends bytes. Throws FileError naming the target and the reason; the temporary file is then removed.
  void write(std::string_view bytes);
  // Closes the temporary file and renames it over the target (checked again: still not a non-regular file).
  // Throws FileError as write(); the temporary file is then removed and the target untouched.
  void commit();

  // The temporary file (for a writer that needs a path, e.g. an external program): it exists, is empty
  // until written and is this process's own.
  const std::filesystem::path& temporary_path() const { return temporary_; }
  const std::filesystem::path& target() const { return target_; }

 private:
  void discard() noexcept;
  [[noreturn]] void fail(FileError::Kind kind, const std::string& reason);

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  WriteFunction write_;
  int fd_ = -1;
  bool committed_ = false;
};

// Writes bytes to path through an AtomicFile. Throws FileError naming the path.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);
// Copies the regular file from (any size, streamed) to the path to through an AtomicFile. Throws FileError
// naming the file that failed (from not a regular file: refused without blocking, as read_file).
void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace common
