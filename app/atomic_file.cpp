#include "atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace gsp::app {

namespace {

constexpr size_t kBufferBytes = 1 << 16;

// The temporary beside the target: a hidden name, so a listing of the run
// directory during the run does not show it as one of the outputs.
std::string temporary_template(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t name = slash == std::string::npos ? 0 : slash + 1;
  return path.substr(0, name) + "." + path.substr(name) + ".tmp-XXXXXX";
}

// The mode a plain open() would give: 0666 less the umask (mkstemp gives 0600).
mode_t default_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

OutputFileError outputFileError(const std::string& path, int error) {
  return OutputFileError("cannot write " + path + ": " + std::strerror(error));
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), target_(path_) {
  struct stat st;
  if (::stat(path_.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode)) {
      fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
      if (fd_ < 0) throw outputFileError(path_, errno);
      buffer_.reserve(kBufferBytes);
      return;
    }
    if (char* resolved = ::realpath(path_.c_str(), nullptr)) {
      target_ = resolved;
      std::free(resolved);
    }
  }
  std::string name = temporary_template(target_);
  std::vector<char> writable(name.begin(), name.end());
  writable.push_back('\0');
  fd_ = ::mkostemp(writable.data(), O_CLOEXEC);
  if (fd_ < 0) throw outputFileError(path_, errno);
  temporary_ = writable.data();
  if (::fchmod(fd_, default_file_mode()) != 0) fail(errno);
  buffer_.reserve(kBufferBytes);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
}

void AtomicFile::write(std::string_view text) {
  if (buffer_.size() + text.size() > kBufferBytes) flush_buffer();
  if (text.size() > kBufferBytes) {
    buffer_.assign(text);
    flush_buffer();
  } else {
    buffer_.append(text);
  }
}

void AtomicFile::flush_buffer() {
  const char* p = buffer_.data();
  size_t left = buffer_.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(errno);
    p += n;
    left -= static_cast<size_t>(n);
  }
  buffer_.clear();
}

void AtomicFile::commit() {
  flush_buffer();
  // fsync: a rename that outlives a crash must not name a file whose data did not.
  const bool in_place = temporary_.empty();
  if (!in_place && ::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) fail(errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(errno);
  if (!in_place && ::rename(temporary_.c_str(), target_.c_str()) != 0) fail(errno);
  committed_ = true;
}

void AtomicFile::fail(int error) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
  throw outputFileError(path_, error);
}

void writeFileAtomically(const std::string& path, std::string_view text) {
  AtomicFile file(path);
  file.write(text);
  file.commit();
}

}  // namespace gsp::app
