// Runs the gsp binary as a user would, but without a shell: the arguments
// reach it exactly as given (a test of shell syntax in a path must not have
// its own shell expand it), with optional stdin and stdout files, a file size
// limit and a deadline, and reports the exit code, stdout and stderr
// together, and the child's peak memory.
#pragma once

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <string>
#include <vector>

namespace gsp::test {

struct GspOutcome {
  int exit_code = -1;  // 128 + the signal when one ended it
  std::string output;  // stdout and stderr
  long max_rss_kb = 0;
};

// How the child runs; the defaults are a plain run with stdin from /dev/null.
struct GspRunOptions {
  std::string cwd;           // empty: the test's own
  long file_size_limit = 0;  // > 0: RLIMIT_FSIZE in bytes, SIGXFSZ ignored (writes fail with EFBIG)
  std::string stdin_path = "/dev/null";
  std::string stdout_path;        // empty: captured with stderr; else stdout goes there
  unsigned deadline_seconds = 0;  // > 0: SIGALRM ends a hung child (exit code 128 + SIGALRM)
};

inline GspOutcome runGsp(const std::string& exe, const std::vector<std::string>& args, const GspRunOptions& run = {}) {
  GspOutcome o;
  int out[2];
  if (::pipe(out) != 0) return o;
  std::vector<std::string> all{exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(all.size() + 1);
  for (std::string& a : all)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int in = ::open(run.stdin_path.c_str(), O_RDONLY);
    const int std_out = run.stdout_path.empty() ? out[1] : ::open(run.stdout_path.c_str(), O_WRONLY);
    if (in < 0 || std_out < 0) ::_exit(125);
    ::dup2(in, 0);
    ::dup2(std_out, 1);
    ::dup2(out[1], 2);
    ::close(out[0]);
    ::close(out[1]);
    if (!run.cwd.empty() && ::chdir(run.cwd.c_str()) != 0) ::_exit(125);
    if (run.file_size_limit > 0) {
      std::signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{static_cast<rlim_t>(run.file_size_limit), static_cast<rlim_t>(run.file_size_limit)};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(125);
    }
    if (run.deadline_seconds > 0) ::alarm(run.deadline_seconds);  // survives exec
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(out[1]);
  char buf[4096];
  ssize_t n;
  while ((n = ::read(out[0], buf, sizeof buf)) > 0)
    o.output.append(buf, static_cast<size_t>(n));
  ::close(out[0]);
  int status = 0;
  rusage usage{};
  if (pid > 0 && ::wait4(pid, &status, 0, &usage) == pid) {
    o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    o.max_rss_kb = usage.ru_maxrss;
  }
  return o;
}

}  // namespace gsp::test
