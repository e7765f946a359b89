// Runs the gsp binary as a user would, but without a shell: the arguments
// reach it exactly as given (a test of shell syntax in a path must not have
// its own shell expand it), with an optional file size limit, and reports
// the exit code, stdout and stderr together, and the child's peak memory.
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

// `file_size_limit` > 0: RLIMIT_FSIZE in bytes, with SIGXFSZ ignored so a
// write past it fails with EFBIG rather than killing the process.
inline GspOutcome runGsp(const std::string& exe, const std::vector<std::string>& args, const std::string& cwd = "",
                         long file_size_limit = 0) {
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
    ::dup2(out[1], 1);
    ::dup2(out[1], 2);
    ::close(out[0]);
    ::close(out[1]);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(125);
    if (file_size_limit > 0) {
      std::signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{static_cast<rlim_t>(file_size_limit), static_cast<rlim_t>(file_size_limit)};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(125);
    }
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
