#include "atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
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

// The temporaries being written, for an interrupt (Ctrl-C, a kill) to
// remove: no hidden partial file outlives the process. Slots hold the
// AtomicFile's own string, registered only while it exists.
constexpr int kLiveSlots = 16;
std::atomic<const char*> live_temporaries[kLiveSlots];

extern "C" void remove_temporaries_and_die(int signal) {
  for (auto& slot : live_temporaries)
    if (const char* path = slot.load()) ::unlink(path);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

// Installs the handler for the signals that end a run, unless the program
// already handles (or ignores) them itself.
void install_interrupt_cleanup() {
  static const bool installed = [] {
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction current {};
      if (::sigaction(signal, nullptr, &current) == 0 && current.sa_handler == SIG_DFL) {
        struct sigaction cleanup {};
        cleanup.sa_handler = remove_temporaries_and_die;
        sigemptyset(&cleanup.sa_mask);
        ::sigaction(signal, &cleanup, nullptr);
      }
    }
    return true;
  }();
  (void)installed;
}

void register_temporary(const char* path) {
  install_interrupt_cleanup();
  for (auto& slot : live_temporaries) {
    const char* empty = nullptr;
    if (slot.compare_exchange_strong(empty, path)) return;
  }
  // All slots taken: this temporary is still removed on every error, only not on an interrupt.
}

void unregister_temporary(const char* path) {
  for (auto& slot : live_temporaries) {
    const char* mine = path;
    if (slot.compare_exchange_strong(mine, nullptr)) return;
  }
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
  register_temporary(temporary_.c_str());
  if (::fchmod(fd_, default_file_mode()) != 0) fail(errno);
  buffer_.reserve(kBufferBytes);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
  if (!temporary_.empty()) unregister_temporary(temporary_.c_str());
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
  if (!in_place) unregister_temporary(temporary_.c_str());
}

void AtomicFile::fail(int error) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) {
    ::unlink(temporary_.c_str());
    unregister_temporary(temporary_.c_str());
  }
  temporary_.clear();
  throw outputFileError(path_, error);
}

void writeFileAtomically(const std::string& path, std::string_view text) {
  AtomicFile file(path);
  file.write(text);
  file.commit();
}

}  // namespace gsp::app
