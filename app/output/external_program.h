// Runs another program (gnuplot) with an argument vector: no shell ever sees
// a file name, so nothing in one is expanded or executed.
#pragma once

#include <string>
#include <vector>

namespace gsp::app {

struct ProgramOutcome {
  bool started = false;  // false: not found or not executable (`problem` says why)
  int exit_code = -1;    // the program's exit status, or 128 + the signal that ended it
  std::string problem;
};

// Runs `argv[0]` (looked up in PATH) with `argv` in `directory`, its stdin
// from /dev/null and its stdout and stderr to `log_path` (created or
// truncated), and waits for it.
ProgramOutcome runProgram(const std::vector<std::string>& argv, const std::string& directory,
                          const std::string& log_path);

}  // namespace gsp::app
