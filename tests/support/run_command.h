// A command run as a user runs it, for the CLI tests: its exit code and
// what it printed (stdout and stderr). The command is the test's own text
// (its paths and numbers): no user input reaches the shell.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace gsp::test {

struct CommandOutcome {
  int exit_code = -1;
  std::string output;
};

inline CommandOutcome runCommand(const std::string& command) {
  CommandOutcome o;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return o;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
    o.output.append(buf.data(), n);
  const int status = pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return o;
}

}  // namespace gsp::test
