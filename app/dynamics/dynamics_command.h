// gsp dynamics: one evaluation of a stage's (or the dual stage's) dynamics
// at a state read as JSON.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace gsp::app {

struct CommandResult {
  int exit_code = 0;  // 0 ok, 2 bad input, 3 outside the workspace or numerical failure
  std::string out, err;
};

// The request text in, the printed result out (JSON when `json`).
CommandResult runDynamics(const std::string& request, bool json);

void addDynamicsCommand(CLI::App& app);

}  // namespace gsp::app
