// gsp robot check: what a robot file (or a shipped robot) holds that no real
// machine has, stated once, rather than as a warning at every run.
#pragma once

namespace CLI {
class App;
}

namespace gsp::app {

void addRobotCommand(CLI::App& app);

}  // namespace gsp::app
