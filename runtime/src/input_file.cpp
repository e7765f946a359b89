#include "gsp/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace gsp {

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Closes the descriptor on every path out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string byteSizeText(std::size_t bytes) {
  if (bytes % (std::size_t(1) << 30) == 0) return std::to_string(bytes >> 30) + " GiB";
  if (bytes % (std::size_t(1) << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

std::optional<std::string> readInputFile(const std::string& path, std::size_t max_bytes, std::string& problem) {
  // The OS would take the path only up to the NUL: another file than named.
  if (path.find('\0') != std::string::npos) {
    problem = "the path holds a NUL byte";
    return std::nullopt;
  }
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
  // The kind is taken from the open descriptor, so it is the file read.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) {
    problem = std::strerror(errno);
    return std::nullopt;
  }
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) {
    problem = std::strerror(errno);
    return std::nullopt;
  }
  if (!S_ISREG(info.st_mode)) {
    problem = std::string("is ") + kind_of(info.st_mode) + ", not a regular file";
    return std::nullopt;
  }
  if (static_cast<std::size_t>(info.st_size) > max_bytes) {
    problem = "is " + std::to_string(info.st_size) + " bytes, more than the limit of " + byteSizeText(max_bytes);
    return std::nullopt;
  }
  std::string text(static_cast<std::size_t>(info.st_size), '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::read(file.fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      problem = std::string("read error: ") + std::strerror(errno);
      return std::nullopt;
    }
    if (n == 0) break;  // shrank while read: what is there
    done += static_cast<std::size_t>(n);
  }
  text.resize(done);
  return text;
}

std::optional<std::string> readBoundedStream(std::istream& in, std::size_t max_bytes, std::string& problem) {
  std::string text;
  char buffer[65536];
  while (in) {
    in.read(buffer, sizeof buffer);
    const auto n = static_cast<std::size_t>(in.gcount());
    if (text.size() + n > max_bytes) {
      problem = "more than the limit of " + byteSizeText(max_bytes);
      return std::nullopt;
    }
    text.append(buffer, n);
  }
  if (in.bad()) {
    problem = "read error";
    return std::nullopt;
  }
  return text;
}

}  // namespace gsp
