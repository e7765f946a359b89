// A file written under a temporary name in its own directory and renamed
// over its target only once every byte reached the disk without error, so
// a reader never sees a partial file under the final name: a full disk, a
// size limit or a crash leaves the old file (or none), never a truncated one.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace gsp::app {

// A file gsp could not write: its message names the file and the OS reason.
class OutputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "cannot write <path>: <strerror(error)>"
OutputFileError outputFileError(const std::string& path, int error);

// An interrupt (SIGINT, SIGTERM, SIGHUP, unless the program handles them)
// removes the temporaries being written before the process ends.
// A target that exists and is not a regular file (/dev/null, /dev/stdout, a
// FIFO) is written in place: renaming over it would replace the device. A
// symbolic link is followed: its target is replaced, the link kept.
class AtomicFile {
 public:
  // Creates the temporary (mode 0666 less the umask); throws OutputFileError.
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  // Removes the temporary unless commit() succeeded.
  ~AtomicFile();

  // Buffered; a failed write throws OutputFileError (and removes the temporary).
  void write(std::string_view text);
  // Flushes, syncs, closes and renames over the target; throws OutputFileError.
  void commit();

  const std::string& path() const { return path_; }

 private:
  void flush_buffer();
  [[noreturn]] void fail(int error);

  std::string path_, target_, temporary_;  // temporary_ empty: written in place
  std::string buffer_;
  int fd_ = -1;
  bool committed_ = false;
};

// The whole of `text` written atomically to `path`.
void writeFileAtomically(const std::string& path, std::string_view text);

}  // namespace gsp::app
