#include "external_program.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace gsp::app {

namespace {

// Exit statuses the child reports when it cannot start the program.
constexpr int kCannotSetUp = 126, kCannotExec = 127;

}  // namespace

ProgramOutcome runProgram(const std::vector<std::string>& argv, const std::string& directory,
                          const std::string& log_path) {
  ProgramOutcome outcome;
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // A pipe closed on exec tells the parent whether execvp succeeded, and errno if not.
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) {
    outcome.problem = std::string("pipe: ") + std::strerror(errno);
    return outcome;
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    outcome.problem = std::string("fork: ") + std::strerror(errno);
    ::close(report[0]);
    ::close(report[1]);
    return outcome;
  }
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec.
    int error = 0;
    const int in = ::open("/dev/null", O_RDONLY);
    const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (in < 0 || log < 0 || ::dup2(in, 0) < 0 || ::dup2(log, 1) < 0 || ::dup2(log, 2) < 0 ||
        ::chdir(directory.c_str()) != 0) {
      error = errno;
      (void)!::write(report[1], &error, sizeof error);
      ::_exit(kCannotSetUp);
    }
    ::execvp(args[0], args.data());
    error = errno;
    (void)!::write(report[1], &error, sizeof error);
    ::_exit(kCannotExec);
  }
  ::close(report[1]);
  int child_error = 0;
  ssize_t n;
  while ((n = ::read(report[0], &child_error, sizeof child_error)) < 0 && errno == EINTR) {
  }
  ::close(report[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (n == static_cast<ssize_t>(sizeof child_error)) {
    outcome.problem = argv[0] + ": " + std::strerror(child_error);
    return outcome;
  }
  outcome.started = true;
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return outcome;
}

}  // namespace gsp::app
