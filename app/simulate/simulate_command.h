// gsp simulate: the paper's scenario end to end (the main job).
#pragma once

namespace CLI {
class App;
}

namespace gsp::app {

void addSimulateCommand(CLI::App& app);

}  // namespace gsp::app
